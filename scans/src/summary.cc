#include "flange/scans/summary.h"

#include <cmath>

#include "flange/formats/atomic_file.h"

namespace flange::scans {

ScanSummaryData Summarise(const ScanDefinition& d, const std::vector<ScanCase>& cases,
                          const std::map<int, CaseRecord>& records) {
  ScanSummaryData s;
  s.scan = d.text;
  s.scenario = d.scenario.string();
  for (const Parameter& p : d.parameters) {
    ScanSummaryParameter sp;
    sp.key = p.key;
    for (const Value& v : p.values) sp.numeric = sp.numeric && v.number.has_value();
    s.parameters.push_back(sp);
  }
  for (const Quantity& q : d.quantities) {
    ScanSummaryQuantity sq;
    sq.name = q.name;
    // the worst end: the largest, but for minima, the smallest safety factor
    // and the shortest run (one that stopped early)
    sq.smallest_worst =
        q.kind == Quantity::Kind::kFunctional ? q.smallest : q.run == "min_safety_factor" || q.run == "simulated";
    // the units of the first case that has them
    for (const auto& [id, r] : records) {
      const std::size_t k = s.quantities.size();
      if (k < r.units.size() && !r.units[k].empty()) {
        sq.units = r.units[k];
        break;
      }
    }
    s.quantities.push_back(sq);
  }
  for (const ScanCase& c : cases) {
    const auto it = records.find(c.id);
    const CaseRecord* r = it == records.end() ? nullptr : &it->second;
    s.cases.push_back(c.id);
    for (std::size_t i = 0; i < d.parameters.size(); ++i) {
      const Value& v = d.parameters[i].values[c.level[i]];
      s.parameters[i].text.push_back(v.text);
      if (s.parameters[i].numeric) s.parameters[i].numbers.push_back(*v.number);
    }
    s.status.push_back(r ? r->status : "not run");
    s.ok.push_back(r && r->ok ? 1 : 0);
    s.notes.push_back(r ? r->notes : "");
    s.results.push_back(r ? r->results : "");
    for (std::size_t k = 0; k < d.quantities.size(); ++k)
      s.quantities[k].values.push_back(r && k < r->values.size() ? r->values[k] : std::nan(""));
  }
  return s;
}

void WriteSummary(const ScanDefinition& d, const std::vector<ScanCase>& cases, const std::map<int, CaseRecord>& records,
                  const std::filesystem::path& folder) {
  const ScanSummaryData s = Summarise(d, cases, records);
  WriteScanSummaryFile(folder / "summary.h5", s);
  WriteTextAtomically(folder / "summary.csv", ScanSummaryCsv(s));
}

}  // namespace flange::scans
