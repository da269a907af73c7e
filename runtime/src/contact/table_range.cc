#include "flange/runtime/contact/table_range.h"

namespace flange::runtime {

bool BeyondTable(const ContactTable& table, double offset_left, double offset_right) {
  return ExitOf(table, offset_left, offset_right).exit != TableExit::kInside;
}

TableExitAt ExitOf(const ContactTable& table, double offset_left, double offset_right) {
  const ContactTableData& d = table.data();
  // the table's dy falls as a wheel moves toward its flange (the two-point
  // shift lies at the low end)
  const double dy[2] = {d.side[0].scr_scw_m - offset_left, d.side[1].scr_scw_m + offset_right};
  for (int k = 0; k < 2; ++k) {
    const std::vector<double>& range = d.side[static_cast<std::size_t>(k)].dy_m;
    if (dy[k] < range.front()) return {TableExit::kFlangeSide, k, dy[k], range.front()};
  }
  for (int k = 0; k < 2; ++k) {
    const std::vector<double>& range = d.side[static_cast<std::size_t>(k)].dy_m;
    if (dy[k] > range.back()) return {TableExit::kFieldSide, k, dy[k], range.back()};
  }
  return {};
}

}  // namespace flange::runtime
