// `flange report`: a folder with the standard figures of a results file (or of a scan)
// (wheel forces, derailment criteria, flangeway, car body accelerations,
// the contact and patch at the largest Y/Q) and an index page in Markdown
// and HTML with the run's key numbers.
#pragma once
#include <string>

namespace flange::renders {

// Writes the report into `folder` (built beside it and renamed into place:
// a failed report leaves nothing; a previous report there is replaced);
// table: the run's contact table (empty: the one the results name).
// Returns the line the command prints. Throws InputError.
std::string WriteReport(const std::string& results, const std::string& folder, const std::string& table);

// The report of a scan (its folder, or its summary.h5): the summary table,
// each quantity against the first numeric parameter, and each quantity's
// worst case with a run report of its own (case_NNNN/) linked from the
// index. The same folder rules as WriteReport.
std::string WriteScanReport(const std::string& scan, const std::string& folder);

}  // namespace flange::renders
