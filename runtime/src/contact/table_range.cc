#include "flange/runtime/contact/table_range.h"

namespace flange::runtime {

bool BeyondTable(const ContactTable& table, double offset_left, double offset_right) {
  const ContactTableData& d = table.data();
  const double dyl = d.side[0].scr_scw_m - offset_left, dyr = d.side[1].scr_scw_m + offset_right;
  return dyl < d.side[0].dy_m.front() || dyl > d.side[0].dy_m.back() || dyr < d.side[1].dy_m.front() ||
         dyr > d.side[1].dy_m.back();
}

}  // namespace flange::runtime
