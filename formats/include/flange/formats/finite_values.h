// What every writer checks before its rename: no NaN and no infinity goes
// into a file flange writes, so that no tool finds one left by another.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace flange {

// Throws InputError naming `file`, `what` (a dataset, column or field) and
// the first offending value's position among n. `gaps`: NaN stands for "not
// available" there and is let through (infinities never are). `limit`: the
// largest magnitude the file's type holds (float32: 3.4e38).
void RequireFinite(const double* v, std::size_t n, const std::string& file, const std::string& what, bool gaps = false,
                   double limit = std::numeric_limits<double>::max());
inline void RequireFinite(const std::vector<double>& v, const std::string& file, const std::string& what) {
  RequireFinite(v.data(), v.size(), file, what);
}

}  // namespace flange
