// The S1002 / 60E1 1:40 contact table of the contact fixtures as the
// runtime reads it, built once per test program.
#pragma once
#include "flange/runtime/contact/contact_table.h"
#include "profiles/contact/fixtures.h"

namespace flange::testing {

inline const runtime::ContactTable& S1002On60E1RuntimeTable() {
  static const runtime::ContactTable t(contact::testing::S1002On60E1Table());
  return t;
}

}  // namespace flange::testing
