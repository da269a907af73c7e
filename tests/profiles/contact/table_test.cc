// Tests for contact/table: the prebuilt table against direct computation,
// its two-point data against the pair analysis, and its error cases.
#include "flange/contact/table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "fixtures.h"
#include "flange/contact/pair.h"
#include "flange/runtime/contact/contact_table.h"

namespace flange::contact {
namespace {

using testing::Standard;
using testing::Symmetric;

class S1002Table : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setup_ = new WheelsetSetup(Symmetric(Standard("s1002"), Standard("60e1"), std::atan(1.0 / 40.0)));
    table_ = new ContactTableData(BuildContactTable(*setup_, {}, {}));
  }
  static void TearDownTestSuite() {
    delete table_;
    delete setup_;
  }
  static WheelsetSetup* setup_;
  static ContactTableData* table_;
};
WheelsetSetup* S1002Table::setup_ = nullptr;
ContactTableData* S1002Table::table_ = nullptr;

TEST_F(S1002Table, CriticalOffsetMatchesThePairAnalysis) {
  // At dalpha = 0 the table's dy* is the level wheelset's flange clearance
  // measured from the central position.
  const WheelsetGeometry g(*setup_, {});
  const FlangeContact f = FindFlangeContact(g, Side::kLeft, 10.0, 0.1, /*wheelset_roll=*/false);
  ASSERT_TRUE(f.found);
  const ContactTableSide& left = table_->side[0];
  const std::size_t mid = left.dalpha_rad.size() / 2;
  ASSERT_EQ(left.dalpha_rad[mid], 0.0);
  ASSERT_EQ(left.has_two_point[mid], 1.0);
  EXPECT_NEAR(setup_->left.scr_scw_mm - left.dy_star_m[mid] * 1e3, f.clearance_mm, 1e-4);
  // lifting the flange side (dalpha > 0) delays flange contact: dy* falls
  for (std::size_t j = 1; j < left.dalpha_rad.size(); ++j) EXPECT_LT(left.dy_star_m[j], left.dy_star_m[j - 1]);
}

TEST_F(S1002Table, EveryValueIsFiniteAndBothSidesAgree) {
  for (const ContactTableSide& s : table_->side)
    for (const ContactSlot* slot : {&s.tread, &s.flange})
      for (const auto& f : slot->field)
        for (double v : f) ASSERT_TRUE(std::isfinite(v));
  // the same profiles on both sides give the same table
  EXPECT_EQ(table_->side[0].tread.field[kYRail], table_->side[1].tread.field[kYRail]);
}

TEST_F(S1002Table, InterpolationAgreesWithDirectComputation) {
  // Off-grid points drawn at random; compared wherever the four corners of
  // the cell hold the same continuous candidate (no contact jump inside the
  // cell: those resolve to the nearest entry by design). Measured with the
  // default grid (0.1 mm x 0.0025 rad): wheel height 0.6 um, rolling radius
  // 11 um, angle 0.8 mrad, rail position 0.26 mm (where the contact runs
  // fast across the crown; 0.51 mm with this seed). Tolerances are about
  // twice those, 0.6 mm for the rail position.
  const runtime::ContactTable lookup(*table_);
  const NearestPoints np(setup_->left, {});
  const ContactTableSide& s = table_->side[0];
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int compared = 0;
  for (int k = 0; k < 1500; ++k) {
    const double dy = s.dy_m.front() + (s.dy_m.back() - s.dy_m.front()) * u(rng);
    const double da = s.dalpha_rad.front() + (s.dalpha_rad.back() - s.dalpha_rad.front()) * u(rng);
    const std::size_t ny = s.dy_m.size();
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(s.dy_m.begin(), s.dy_m.end(), dy) - s.dy_m.begin()) - 1;
    const std::size_t j = static_cast<std::size_t>(std::upper_bound(s.dalpha_rad.begin(), s.dalpha_rad.end(), da) -
                                                   s.dalpha_rad.begin()) -
                          1;
    const std::size_t corner[4] = {j * ny + i, j * ny + i + 1, (j + 1) * ny + i, (j + 1) * ny + i + 1};
    double lo = 1e9, hi = -1e9;
    bool valid = true;
    for (std::size_t c : corner) {
      valid = valid && s.tread.valid[c] > 0.5;
      lo = std::min(lo, s.tread.field[kYRail][c]);
      hi = std::max(hi, s.tread.field[kYRail][c]);
    }
    if (!valid || hi - lo > 2e-3) continue;
    const runtime::ContactLookup got = lookup.Lookup(runtime::WheelSide::kLeft, dy, da);
    ASSERT_TRUE(got.tread.valid);
    // the direct candidate on the same branch
    const std::vector<ContactPoint> m = np.Minima(dy * 1e3, da);
    const ContactPoint* best = &m.front();
    for (const ContactPoint& c : m)
      if (std::abs(c.y_rail - got.tread[kYRail] * 1e3) < std::abs(best->y_rail - got.tread[kYRail] * 1e3)) best = &c;
    EXPECT_NEAR(got.tread[kWheelHeight], -best->delta_z * 1e-3, 1.5e-6);
    EXPECT_NEAR(got.tread[kRollingRadius], (setup_->r0_m * 1e3 - best->z_wheel) * 1e-3, 25e-6);
    EXPECT_NEAR(got.tread[kAngle], best->angle, 2e-3);
    EXPECT_NEAR(got.tread[kYRail], best->y_rail * 1e-3, 0.6e-3);
    ++compared;
  }
  EXPECT_GT(compared, 700);  // most of the table is jump-free tread contact
}

TEST_F(S1002Table, WritesAndReadsBack) {
  const auto path = std::filesystem::temp_directory_path() / ("flange_table_" + std::to_string(::getpid()) + ".h5");
  WriteContactTable(path, *table_);
  const ContactTableData back = ReadContactTable(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.side[1].flange.field[kGap], table_->side[1].flange.field[kGap]);
  EXPECT_EQ(back.side[0].dy_star_m, table_->side[0].dy_star_m);
  EXPECT_EQ(back.side[0].wheel.y_mm, setup_->left.wheel->data().y_mm);
  EXPECT_DOUBLE_EQ(back.r0_m, 0.46);
}

TEST(ContactTable, GridBeyondTheProfilesIsAnError) {
  const WheelsetSetup s = Symmetric(Standard("s1002"), Standard("60e1"), 0.025);
  TableGrid g;
  g.dy_min_mm = -25.0;  // the flange tip would pass over the rail head
  g.dalpha_count = 1;
  try {
    BuildContactTable(s, {}, g);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("left side, dy ="), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("flange tip"), std::string::npos) << e.what();
  }
  g = TableGrid{};
  g.dalpha_count = 4;  // even: dalpha = 0 would not be a grid line
  EXPECT_THROW(BuildContactTable(s, {}, g), std::invalid_argument);
}

}  // namespace
}  // namespace flange::contact
