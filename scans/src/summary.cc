#include "flange/scans/summary.h"

#include <charconv>
#include <cmath>

#include "flange/formats/atomic_file.h"
#include "flange/formats/h5file.h"

namespace flange::scans {
namespace {

std::string Shortest(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "" : (v > 0 ? "inf" : "-inf");
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

const CaseRecord& RecordOf(const std::map<int, CaseRecord>& records, const ScanCase& c, const CaseRecord& none) {
  const auto it = records.find(c.id);
  return it == records.end() ? none : it->second;
}

// Each quantity's units: those of the first case that has them.
std::vector<std::string> Units(const ScanDefinition& d, const std::map<int, CaseRecord>& records) {
  std::vector<std::string> units(d.quantities.size());
  for (std::size_t k = 0; k < units.size(); ++k)
    for (const auto& [id, r] : records)
      if (k < r.units.size() && !r.units[k].empty()) {
        units[k] = r.units[k];
        break;
      }
  return units;
}

CaseRecord NotRun(const ScanDefinition& d) {
  CaseRecord r;
  r.status = "not run";
  r.values.assign(d.quantities.size(), std::nan(""));
  r.units.assign(d.quantities.size(), "");
  return r;
}

}  // namespace

std::string SummaryCsv(const ScanDefinition& d, const std::vector<ScanCase>& cases,
                       const std::map<int, CaseRecord>& records) {
  const std::vector<std::string> units = Units(d, records);
  const CaseRecord none = NotRun(d);
  std::string csv = "case";
  for (const Parameter& p : d.parameters) csv += "," + CsvField(p.key);
  csv += ",status,ok";
  for (std::size_t k = 0; k < d.quantities.size(); ++k)
    csv += "," + CsvField(d.quantities[k].name + (units[k].empty() || units[k] == "1" ? "" : " (" + units[k] + ")"));
  csv += ",notes,results\n";
  for (const ScanCase& c : cases) {
    const CaseRecord& r = RecordOf(records, c, none);
    csv += std::to_string(c.id);
    for (std::size_t i = 0; i < d.parameters.size(); ++i)
      csv += "," + CsvField(d.parameters[i].values[c.level[i]].text);
    csv += "," + CsvField(r.status) + "," + (r.ok ? "1" : "0");
    for (std::size_t k = 0; k < d.quantities.size(); ++k)
      csv += "," + Shortest(k < r.values.size() ? r.values[k] : std::nan(""));
    csv += "," + CsvField(r.notes) + "," + CsvField(r.results) + "\n";
  }
  return csv;
}

void WriteSummary(const ScanDefinition& d, const std::vector<ScanCase>& cases, const std::map<int, CaseRecord>& records,
                  const std::filesystem::path& folder) {
  const std::vector<std::string> units = Units(d, records);
  const CaseRecord none = NotRun(d);
  {
    h5::Writer w(folder / "summary.h5", kScanSummaryKind, kScanSummaryVersion);
    const std::size_t n = cases.size();
    std::vector<double> ids, ok;
    std::vector<std::string> status, notes, results;
    for (const ScanCase& c : cases) {
      const CaseRecord& r = RecordOf(records, c, none);
      ids.push_back(c.id);
      ok.push_back(r.ok ? 1.0 : 0.0);
      status.push_back(r.status);
      notes.push_back(r.notes);
      results.push_back(r.results);
    }
    w.WriteDataset("/case", ids, "1", "case number (1..), the full factorial with the first parameter slowest");
    for (std::size_t i = 0; i < d.parameters.size(); ++i) {
      const Parameter& p = d.parameters[i];
      bool numeric = true;
      for (const Value& v : p.values) numeric = numeric && v.number.has_value();
      const std::string path = "/parameters/" + p.key;
      const std::string what = "the value of " + p.key + " in each case";
      if (numeric) {
        std::vector<double> v;
        for (const ScanCase& c : cases) v.push_back(*p.values[c.level[i]].number);
        w.WriteDataset(path, v, "", what);
      } else {
        std::vector<std::string> v;
        for (const ScanCase& c : cases) v.push_back(p.values[c.level[i]].text);
        w.WriteStrings(path, v, what);
      }
    }
    w.WriteStrings("/status", status, "the run's status: completed, settled, why it stopped, or failed: why");
    w.WriteDataset("/ok", ok, "1", "1: completed or settled");
    for (std::size_t k = 0; k < d.quantities.size(); ++k) {
      std::vector<double> v(n);
      for (std::size_t j = 0; j < n; ++j) {
        const CaseRecord& r = RecordOf(records, cases[j], none);
        v[j] = k < r.values.size() ? r.values[k] : std::nan("");
      }
      w.WriteDataset("/quantities/" + d.quantities[k].name, v, units[k], "per case (NaN: not available, see /notes)");
    }
    w.WriteStrings("/notes", notes, "why quantities of the case are not available");
    w.WriteStrings("/results", results, "the case's results file, relative to the scan folder");
    w.SetAttribute("/", "scan", d.text);
    w.SetAttribute("/", "scenario", d.scenario.string());
    w.SetAttribute("/", "cases", static_cast<long long>(n));
    w.Commit();
  }
  WriteTextAtomically(folder / "summary.csv", SummaryCsv(d, cases, records));
}

}  // namespace flange::scans
