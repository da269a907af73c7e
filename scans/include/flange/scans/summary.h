// A scan's summary: one row per case with its parameter values, status and
// quantities, as HDF5 ("scan-summary" version 1, docs/formats.md) and CSV
// (same columns; "name (units)" headers; numbers as the shortest text that
// reads back exactly, so that two summaries are equal exactly when their
// numbers are):
//   /case [n]                       the case numbers (1..)
//   /parameters/<key> [n]           numbers, or strings where a value is not one
//   /status [n] strings, /ok [n]    the run's status; 1 completed or settled
//   /quantities/<name> [n]          with units (NaN: not available, see /notes)
//   /notes [n], /results [n]        strings: why values are missing; the case's results file
// root attributes: scan (the scan file's text), scenario, cases.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "flange/scans/case_record.h"
#include "flange/scans/scan_cases.h"

namespace flange::scans {

inline constexpr const char* kScanSummaryKind = "scan-summary";
inline constexpr int kScanSummaryVersion = 1;

// The CSV text (cases missing from `records` have status "not run").
std::string SummaryCsv(const ScanDefinition& d, const std::vector<ScanCase>& cases,
                       const std::map<int, CaseRecord>& records);

// Writes <folder>/summary.h5 and summary.csv (each beside, then renamed).
void WriteSummary(const ScanDefinition& d, const std::vector<ScanCase>& cases, const std::map<int, CaseRecord>& records,
                  const std::filesystem::path& folder);

}  // namespace flange::scans
