// A scan's summary from its cases' records: the "scan-summary" HDF5 file
// and its CSV (formats/scan_summary_file.h), one row per case in case
// order; cases without a record have status "not run".
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "flange/formats/scan_summary_file.h"
#include "flange/scans/case_record.h"
#include "flange/scans/scan_cases.h"

namespace flange::scans {

ScanSummaryData Summarise(const ScanDefinition& d, const std::vector<ScanCase>& cases,
                          const std::map<int, CaseRecord>& records);

// Writes <folder>/summary.h5 and summary.csv (each beside, then renamed).
void WriteSummary(const ScanDefinition& d, const std::vector<ScanCase>& cases, const std::map<int, CaseRecord>& records,
                  const std::filesystem::path& folder);

}  // namespace flange::scans
