// Derailment as the runs judge it: a wheel's offset over its rail (the
// wheelset's lateral position less that rail's displacement and deflection,
// m, + left) beyond the contact table's range. (Against the ideal centre
// line instead, a wheelset riding displaced rails would stop where nothing
// happens.)
#pragma once
#include "flange/runtime/contact/contact_table.h"

namespace flange::runtime {

bool BeyondTable(const ContactTable& table, double offset_left, double offset_right);

}  // namespace flange::runtime
