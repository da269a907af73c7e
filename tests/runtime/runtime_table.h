// The S1002 / 60E1 1:40 contact table of the contact fixtures as the
// runtime reads it, built once per test program.
#pragma once
#include <cmath>

#include "flange/contact/table.h"
#include "flange/runtime/contact/contact_table.h"
#include "profiles/contact/fixtures.h"

namespace flange::testing {

inline const runtime::ContactTable& S1002On60E1RuntimeTable() {
  static const runtime::ContactTable t(contact::testing::S1002On60E1Table());
  return t;
}

// The same table with multi-point data (--multipoint 3), built once per
// test program.
inline const runtime::ContactTable& S1002On60E1MultipointRuntimeTable() {
  static const runtime::ContactTable t = [] {
    contact::TableGrid g;
    g.dalpha_count = 11;
    g.dalpha_max_rad = 0.01;
    g.multipoint.points = 3;
    return runtime::ContactTable(
        contact::BuildContactTable(contact::testing::Pair("s1002", "60e1", std::atan(1.0 / 40.0)), {}, g));
  }();
  return t;
}

}  // namespace flange::testing
