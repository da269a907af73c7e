// Tests for runtime/contact_table: bilinear lookup, jump handling, clamping,
// the caller's cache of a cell.
#include "flange/runtime/contact/contact_table.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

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

// a lookup through a cache equals one without, bit for bit: fields, validity
// and the clamped flag
void ExpectSame(const ContactLookup& a, const ContactLookup& b, const std::string& at) {
  EXPECT_EQ(a.clamped, b.clamped) << at;
  for (const auto& [x, y] : {std::pair{&a.tread, &b.tread}, std::pair{&a.flange, &b.flange}}) {
    EXPECT_EQ(x->valid, y->valid) << at;
    for (std::size_t f = 0; f < kContactFieldCount; ++f) EXPECT_EQ(x->value[f], y->value[f]) << at << " field " << f;
  }
}

TEST(ContactTableLookup, ACachedCellGivesTheSameBitsAsAFreshLookup) {
  // the rail's trials move dy by micrometres within a cell, and now and then
  // across one, onto the grid's points, past its ends, or change side or
  // dalpha (in a jump with the nearest entry taken and blended across)
  ContactTableData data = LinearTable();
  data.side[0].flange.valid = {1.0, 0.0, 1.0, 1.0, 1.0, 0.0};  // flange entries missing here and there
  for (const double limit : {kBlendAcrossJumps, 2e-3}) {
    const ContactTable t(data, limit);
    ContactTable::Cache cache;
    const double dys[] = {0.4e-3, 0.41e-3, 0.999e-3, 1e-3,   1.0001e-3, 1.5e-3,
                          0.0,    -1e-6,   2e-3,     2.5e-3, 1.99e-3,   0.2e-3};
    auto check = [&](WheelSide side, double dy, double dalpha) {
      ExpectSame(t.Lookup(side, dy, dalpha, &cache), t.Lookup(side, dy, dalpha),
                 "dy " + std::to_string(dy) + " dalpha " + std::to_string(dalpha));
    };
    for (const WheelSide side : {WheelSide::kLeft, WheelSide::kRight})
      for (const double dalpha : {0.005, 0.005, -0.02, 0.0})
        for (const double dy : dys) check(side, dy, dalpha);
    // the two wheels one after the other at the same place
    for (const double dy : dys)
      for (const WheelSide side : {WheelSide::kLeft, WheelSide::kRight}) check(side, dy, 0.005);
  }
}

}  // namespace
}  // namespace flange::runtime
