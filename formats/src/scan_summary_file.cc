#include "flange/formats/scan_summary_file.h"

#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/text_fields.h"

namespace flange {
namespace {

// NaN (not available) as an empty field
std::string Shortest(double v) { return std::isnan(v) ? "" : ShortestNumber(v); }

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string Joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& e : v) s += (s.empty() ? "" : "\n") + e;
  return s;
}

std::vector<std::string> Lines(const std::string& s) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (!s.empty() && from <= s.size()) {
    const std::size_t nl = s.find('\n', from);
    out.push_back(s.substr(from, nl == std::string::npos ? std::string::npos : nl - from));
    if (nl == std::string::npos) break;
    from = nl + 1;
  }
  return out;
}

}  // namespace

void WriteScanSummaryFile(const std::filesystem::path& path, const ScanSummaryData& d) {
  h5::Writer w(path, kScanSummaryKind, kScanSummaryVersion);
  std::vector<double> ids(d.cases.begin(), d.cases.end()), ok(d.ok.begin(), d.ok.end());
  w.WriteDataset("/case", ids, "1", "case number (1..), the full factorial with the first parameter slowest");
  std::vector<std::string> keys, names;
  for (const ScanSummaryParameter& p : d.parameters) {
    keys.push_back(p.key);
    const std::string what = "the value of " + p.key + " in each case";
    if (p.numeric) w.WriteDataset("/parameters/" + p.key, p.numbers, "", what);
    else w.WriteStrings("/parameters/" + p.key, p.text, what);
  }
  w.WriteStrings("/status", d.status, "the run's status: completed, settled, why it stopped, or failed: why");
  w.WriteDataset("/ok", ok, "1", "1: completed or settled");
  for (const ScanSummaryQuantity& q : d.quantities) {
    names.push_back(q.name);
    const std::string path_q = "/quantities/" + q.name;
    w.WriteDatasetWithGaps(path_q, q.values, q.units, "per case (NaN: not available, see /notes)");
    w.SetAttribute(path_q, "worst", q.smallest_worst ? "smallest" : "largest");
  }
  w.WriteStrings("/notes", d.notes, "why quantities of the case are not available");
  w.WriteStrings("/results", d.results, "the case's results file, relative to the scan folder");
  w.SetAttribute("/", "scan", d.scan);
  w.SetAttribute("/", "scenario", d.scenario);
  w.SetAttribute("/", "cases", static_cast<long long>(d.cases.size()));
  w.SetAttribute("/", "parameters", Joined(keys));
  w.SetAttribute("/", "quantities", Joined(names));
  w.Commit();
}

std::string ScanSummaryCsv(const ScanSummaryData& d) {
  std::string csv = "case";
  for (const ScanSummaryParameter& p : d.parameters) csv += "," + CsvField(p.key);
  csv += ",status,ok";
  for (const ScanSummaryQuantity& q : d.quantities)
    csv += "," + CsvField(q.name + (q.units.empty() || q.units == "1" ? "" : " (" + q.units + ")"));
  csv += ",notes,results\n";
  for (std::size_t j = 0; j < d.cases.size(); ++j) {
    csv += std::to_string(d.cases[j]);
    for (const ScanSummaryParameter& p : d.parameters) csv += "," + CsvField(p.text[j]);
    csv += "," + CsvField(d.status[j]) + "," + std::to_string(d.ok[j]);
    for (const ScanSummaryQuantity& q : d.quantities) csv += "," + Shortest(q.values[j]);
    csv += "," + CsvField(d.notes[j]) + "," + CsvField(d.results[j]) + "\n";
  }
  return csv;
}

ScanSummaryData ReadScanSummaryFile(const std::filesystem::path& path) {
  const h5::Reader r(path, kScanSummaryKind, kScanSummaryVersion);
  ScanSummaryData d;
  const std::vector<double> ids = r.ReadVector("/case", 1);
  const std::size_t n = ids.size();
  for (const double v : ids) d.cases.push_back(static_cast<int>(v));
  d.status = r.ReadStrings("/status", n);
  d.notes = r.ReadStrings("/notes", n);
  d.results = r.ReadStrings("/results", n);
  for (const double v : r.ReadVector("/ok", n, n)) d.ok.push_back(v != 0.0);
  d.scan = r.ReadStringAttribute("/", "scan");
  d.scenario = r.ReadStringAttribute("/", "scenario");
  for (const std::string& key : Lines(r.ReadStringAttribute("/", "parameters"))) {
    ScanSummaryParameter p;
    p.key = key;
    const std::string at = "/parameters/" + key;
    if (!r.HasObject(at)) throw InputError(path.string(), "dataset " + at, "missing (the root's parameters name it)");
    try {
      p.numbers = r.ReadDataset(at).values;
    } catch (const InputError&) {
      p.numeric = false;
    }
    if (p.numeric) {
      if (p.numbers.size() != n) throw InputError(path.string(), "dataset " + at, "expected one value per case");
      for (const double v : p.numbers) p.text.push_back(Shortest(v));
    } else {
      p.text = r.ReadStrings(at, n);
    }
    d.parameters.push_back(p);
  }
  for (const std::string& name : Lines(r.ReadStringAttribute("/", "quantities"))) {
    ScanSummaryQuantity q;
    q.name = name;
    const std::string at = "/quantities/" + name;
    if (!r.HasObject(at)) throw InputError(path.string(), "dataset " + at, "missing (the root's quantities name it)");
    const h5::Dataset ds = r.ReadDataset(at);
    if (ds.values.size() != n) throw InputError(path.string(), "dataset " + at, "expected one value per case");
    q.values = ds.values;
    q.units = ds.units;
    q.smallest_worst = r.HasAttribute(at, "worst") && r.ReadStringAttribute(at, "worst") == "smallest";
    d.quantities.push_back(q);
  }
  return d;
}

}  // namespace flange
