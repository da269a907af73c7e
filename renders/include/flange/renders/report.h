// `flange report`: a folder with the standard figures of a results file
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

}  // namespace flange::renders
