// Internal to the contact room: the cell of a contact table's grid that
// holds a value (contact_table.cc, multipoint_contact.cc).
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace flange::runtime::contact_detail {

// cell index and fraction of x on an increasing grid, clamped
inline std::size_t Cell(const std::vector<double>& g, double x, double* t, bool* clamped) {
  if (g.size() == 1) {
    *t = 0.0;
    return 0;
  }
  if (x <= g.front() || x >= g.back()) {
    if (x < g.front() || x > g.back()) *clamped = true;
    const bool lo = x <= g.front();
    *t = lo ? 0.0 : 1.0;
    return lo ? 0 : g.size() - 2;
  }
  // g[i] <= x < g[i + 1], from the index of a uniform grid (exact for one),
  // walked to the right cell otherwise
  const std::size_t n = g.size();
  std::size_t i =
      std::min(static_cast<std::size_t>((x - g.front()) / (g.back() - g.front()) * static_cast<double>(n - 1)), n - 2);
  while (i > 0 && g[i] > x) --i;
  while (i + 2 < n && g[i + 1] <= x) ++i;
  *t = (x - g[i]) / (g[i + 1] - g[i]);
  return i;
}

}  // namespace flange::runtime::contact_detail
