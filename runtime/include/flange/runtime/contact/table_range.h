// Derailment as the runs judge it: a wheel's offset over its rail (the
// wheelset's lateral position less that rail's displacement and deflection,
// m, + left) beyond the contact table's range. (Against the ideal centre
// line instead, a wheelset riding displaced rails would stop where nothing
// happens.)
#pragma once
#include "flange/runtime/contact/contact_table.h"

namespace flange::runtime {

bool BeyondTable(const ContactTable& table, double offset_left, double offset_right);

// Where a wheelset leaves its table, if it does: none; a wheel past the
// table toward its flange (it has climbed: a derailment); or a wheel past
// it on the field side, the other wheel's flange in contact, which only
// says the table is too narrow for the track (a widened gauge, large
// lateral irregularities).
enum class TableExit { kInside, kFlangeSide, kFieldSide };
struct TableExitAt {
  TableExit exit = TableExit::kInside;
  int side = 0;         // the wheel: 0 left, 1 right
  double table_dy = 0;  // that wheel's table coordinate dy (m)
  double reach = 0;     // the table's end on that side (m)
};
TableExitAt ExitOf(const ContactTable& table, double offset_left, double offset_right);

}  // namespace flange::runtime
