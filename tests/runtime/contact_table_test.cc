// Tests for runtime/contact_table: bilinear lookup, jump handling, clamping.
#include "flange/runtime/contact_table.h"

#include <gtest/gtest.h>

namespace flange::runtime {
namespace {

// A 3 x 2 table whose fields are linear in (dy, dalpha) except for a jump
// of the rail point between dy = 1 and 2 mm.
ContactTableData LinearTable() {
  ContactTableData t;
  t.r0_m = 0.46;
  for (ContactTableSide& s : t.side) {
    s.dy_m = {0.0, 1e-3, 2e-3};
    s.dalpha_rad = {-0.01, 0.01};
    s.dy_star_m = {0.0, 0.0};
    s.has_two_point = {0.0, 0.0};
    for (ContactSlot* slot : {&s.tread, &s.flange}) {
      for (auto& f : slot->field) f.assign(6, 0.0);
      slot->valid.assign(6, slot == &s.tread ? 1.0 : 0.0);
      for (std::size_t j = 0; j < 2; ++j)
        for (std::size_t i = 0; i < 3; ++i) {
          const std::size_t k = j * 3 + i;
          slot->field[kWheelHeight][k] = 1e-3 * static_cast<double>(i) + 0.1 * s.dalpha_rad[j];
          slot->field[kYRail][k] = i < 2 ? 1e-4 * static_cast<double>(i) : 0.02;  // jump of 20 mm
        }
    }
  }
  return t;
}

TEST(ContactTableLookup, InterpolatesLinearFieldsExactly) {
  const ContactTable t(LinearTable());
  const ContactLookup l = t.Lookup(WheelSide::kLeft, 0.4e-3, 0.005);
  ASSERT_TRUE(l.tread.valid);
  EXPECT_NEAR(l.tread[kWheelHeight], 0.4e-3 + 0.1 * 0.005, 1e-15);
  EXPECT_FALSE(l.clamped);
  EXPECT_FALSE(l.flange.valid);
}

TEST(ContactTableLookup, JumpInsideACellTakesTheNearestEntry) {
  const ContactTable t(LinearTable(), 2e-3);  // a 20 mm jump is beyond a 2 mm limit
  EXPECT_DOUBLE_EQ(t.Lookup(WheelSide::kRight, 1.2e-3, 0.0).tread[kYRail], 1e-4);
  EXPECT_DOUBLE_EQ(t.Lookup(WheelSide::kRight, 1.8e-3, 0.0).tread[kYRail], 0.02);
}

TEST(ContactTableLookup, ByDefaultAJumpIsBlended) {
  // the cell runs from entry 1 (1e-4) to entry 2 (0.02) over dy 1..2 mm
  const ContactTable t(LinearTable());
  EXPECT_NEAR(t.Lookup(WheelSide::kRight, 1.25e-3, 0.0).tread[kYRail], 0.75 * 1e-4 + 0.25 * 0.02, 1e-15);
}

TEST(ContactTableLookup, OutsideTheGridIsClampedAndFlagged) {
  const ContactTable t(LinearTable());
  const ContactLookup l = t.Lookup(WheelSide::kLeft, 5e-3, 0.0);
  EXPECT_TRUE(l.clamped);
  EXPECT_NEAR(l.tread[kWheelHeight], 2e-3, 1e-15);
  double dy_star = 0.0;
  EXPECT_FALSE(t.CriticalOffset(WheelSide::kLeft, 0.0, &dy_star));
}

}  // namespace
}  // namespace flange::runtime
