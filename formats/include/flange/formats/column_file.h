// Plain numeric column files without a header (e.g. the two-column speed
// profiles and in-train force files of §1.4.2): fields split on spaces,
// tabs, commas or semicolons; lines starting with '#' and blank lines are
// skipped.
#pragma once
#include <filesystem>
#include <vector>

namespace flange {

// columns[k] holds column k. Throws InputError naming the file and line on
// a row without exactly `count` finite numbers, on fewer than `min_rows`
// rows, or when column 0 does not increase strictly.
std::vector<std::vector<double>> ReadColumnFile(const std::filesystem::path& file, std::size_t count,
                                                std::size_t min_rows = 2);

}  // namespace flange
