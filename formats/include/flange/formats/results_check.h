// Schema check of a results file (results_schema.h, docs/formats.md):
// the file a run wrote must be readable without flange, so every dataset
// carries non-empty `units` and `description` attributes, holds only
// finite numbers, and every time series has one value per output time.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace flange {

struct ResultsCheck {
  std::size_t datasets = 0;           // checked
  std::size_t samples = 0;            // output times
  bool complete = true;               // false: the run was interrupted (its `complete` attribute is 0)
  std::vector<std::string> problems;  // one line each: dataset and what is wrong
  bool ok() const { return problems.empty(); }
};

// Throws InputError when the file is not a readable results file.
ResultsCheck CheckResultsFile(const std::filesystem::path& path);
// "file: ok, N datasets x M output times[, incomplete: interrupted]" or one
// line per problem.
std::string FormatResultsCheck(const std::filesystem::path& path, const ResultsCheck& r);

}  // namespace flange
