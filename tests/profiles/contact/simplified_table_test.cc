// Tests for contact/simplified_table: the table of the simplified contact
// geometry (§1.3.1.1.3.3) holds its closed forms and reads back as a table.
#include "flange/contact/simplified_table.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace flange::contact {
namespace {

TEST(SimplifiedTable, HoldsTheLinearGeometryAndTheFlangeRamp) {
  SimplifiedGeometry g;
  g.lambda = 0.15;
  g.epsilon = 10.0;
  g.flange_clearance_m = 0.005;
  const ContactTableData t = BuildSimplifiedTable(g);
  const double e0 = 0.75, beta0 = std::atan(0.15), tan_f = std::tan(g.flange_angle_rad);
  for (const ContactTableSide& s : t.side) {
    ASSERT_EQ(s.dalpha_rad.size(), 1u);
    for (std::size_t i = 0; i < s.dy_m.size(); ++i) {
      const double y = s.scr_scw_m - s.dy_m[i];  // toward the rail's outside
      // r = r0 + lambda y, beta = beta0 + epsilon y / e0, h = lambda y
      EXPECT_NEAR(s.tread.field[kRollingRadius][i], 0.46 + 0.15 * y, 1e-15);
      EXPECT_NEAR(s.tread.field[kAngle][i], beta0 + 10.0 * y / e0, 1e-15);
      EXPECT_NEAR(s.tread.field[kWheelHeight][i], 0.15 * y, 1e-15);
      // the flange ramp meets the tread at y* and climbs at tan(beta*)
      EXPECT_NEAR(s.flange.field[kWheelHeight][i], 0.15 * 0.005 + tan_f * (y - 0.005), 1e-15);
      // beyond y* the flange touches first (its gap 0), before it the tread
      if (std::abs(y - 0.005) > 1e-9) {
        EXPECT_EQ(s.flange.field[kGap][i] == 0.0, y > 0.005) << y;
        EXPECT_EQ(s.tread.field[kGap][i] == 0.0, y < 0.005) << y;
      }
      EXPECT_NEAR(s.flange.field[kAngle][i], g.flange_angle_rad, 1e-15);
    }
    EXPECT_NEAR(s.scr_scw_m - s.dy_star_m[0], 0.005, 1e-15);
    EXPECT_EQ(s.has_two_point[0], 1.0);
    // the drawn wheel's flange tip is the wheel-lift reference
    double lowest = 0.0;
    for (double z : s.wheel.z_mm) lowest = std::min(lowest, z);
    EXPECT_NEAR(lowest, -28.0, 1e-12);
  }
  // it is a table like any other: written, read back the same
  const auto file =
      std::filesystem::temp_directory_path() / ("flange_simplified_" + std::to_string(::getpid()) + ".h5");
  WriteContactTable(file, t);
  const ContactTableData back = ReadContactTable(file);
  EXPECT_EQ(back.side[1].tread.field[kRollingRadius], t.side[1].tread.field[kRollingRadius]);
  std::filesystem::remove(file);
}

TEST(SimplifiedTable, RefusesImpossibleGeometry) {
  SimplifiedGeometry g;
  g.lambda = 0.0;
  EXPECT_THROW(BuildSimplifiedTable(g), std::invalid_argument);
  g.lambda = 0.05;
  g.flange_clearance_m = 0.02;  // beyond the range
  EXPECT_THROW(BuildSimplifiedTable(g), std::invalid_argument);
}

}  // namespace
}  // namespace flange::contact
