// A scan's summary (flange scan): HDF5 "scan-summary" version 1 and the
// same table as CSV. One entry per case, in case order:
//   /case [n]                    case numbers (1..)
//   /parameters/<key> [n]        numbers, or strings where a value is not one
//   /status [n] strings, /ok [n] the run's status; 1 completed or settled
//   /quantities/<name> [n]       with units and attribute worst (largest or
//                                smallest: which end is the worst case)
//   /notes [n], /results [n]     strings: why values are missing; the case's results file
// Root attributes: scan (the scan file's text), scenario, cases, and
// parameters, quantities (their names in the summary's order, one per line).
// The CSV: case, the parameters, status, ok, the quantities as "name (units)",
// notes, results; numbers as the shortest text that reads back as the same
// double (empty for NaN), so that two summaries are equal exactly when
// their numbers are.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace flange {

inline constexpr const char* kScanSummaryKind = "scan-summary";
inline constexpr int kScanSummaryVersion = 1;

struct ScanSummaryParameter {
  std::string key;
  bool numeric = true;
  std::vector<double> numbers;    // per case (numeric)
  std::vector<std::string> text;  // per case, as given
};

struct ScanSummaryQuantity {
  std::string name, units;
  bool smallest_worst = false;
  std::vector<double> values;  // per case, NaN: not available
};

struct ScanSummaryData {
  std::vector<int> cases;
  std::vector<ScanSummaryParameter> parameters;
  std::vector<std::string> status, notes, results;
  std::vector<int> ok;
  std::vector<ScanSummaryQuantity> quantities;
  std::string scan, scenario;
};

void WriteScanSummaryFile(const std::filesystem::path& path, const ScanSummaryData& d);
std::string ScanSummaryCsv(const ScanSummaryData& d);
// Throws InputError naming the dataset or attribute at fault.
ScanSummaryData ReadScanSummaryFile(const std::filesystem::path& path);

}  // namespace flange
