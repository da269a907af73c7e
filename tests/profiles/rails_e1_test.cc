// Tests for profiles/standard/rails_e1: radii and widths of the 60E1 and
// 54E1 heads, and 60E1 against the real UIC60 of the Manchester contact
// benchmark (CONTACT repository, SIMPACK .prr, canted 1:40).
#include <gtest/gtest.h>

#include <cmath>

#include "../test_paths.h"
#include "flange/profiles/import.h"
#include "flange/profiles/profile.h"
#include "flange/profiles/standard.h"

namespace flange {
namespace {

TEST(RailsE1, RadiiOfTheHeadSections) {
  // the spline through 0.25 mm samples reproduces arc curvature to 1 %
  constexpr double kRel = 0.01;
  const Profile r(MakeStandardProfile("60e1"));
  EXPECT_NEAR(-1.0 / r.Curvature(0.0), 300.0, 300.0 * kRel);
  EXPECT_NEAR(-1.0 / r.Curvature(18.0), 80.0, 80.0 * kRel);
  EXPECT_NEAR(-1.0 / r.Curvature(-18.0), 80.0, 80.0 * kRel);
  EXPECT_NEAR(-1.0 / r.Curvature(31.0), 13.0, 13.0 * kRel);
  EXPECT_NEAR(r.Z(0.0), 0.0, 1e-9);
}

TEST(RailsE1, HeadWidthAtTheGaugePoint) {
  // the 1:20 flank line passes the nominal half width 14 mm below the crown
  // (the R13 arc ends 0.3 mm lower, so the line is checked, not the arc)
  for (const auto& [name, half] : {std::pair{"60e1", 36.0}, std::pair{"54e1", 35.0}}) {
    const PiecewiseProfile p = StandardDefinition(name);
    const Section& flank = p.sections().back();
    ASSERT_EQ(flank.label, "flank+");
    EXPECT_NEAR(flank.Evaluate(half).f, -14.0, 1e-9) << name;
    EXPECT_NEAR(flank.Evaluate(half).df, -20.0, 1e-9) << name;
  }
}

TEST(RailsE1, Rail60E1MatchesManchesterBenchmarkUic60) {
  // The benchmark's UIC60 is given canted 1:40; rotating it back by 1:40 and
  // aligning it to SCR gives the bare head. The two are independent
  // descriptions of the same rail. Measured: the crowns agree to 1e-4 mm
  // for |y| <= 10; beyond, the benchmark's R80 meets the crown with a slope
  // 0.0047 steeper than tangent, so the difference grows to 0.075 mm at
  // y = +-26 (R80/R13) and falls again on the corner. Tolerances: 2e-3 mm
  // on the crown, 0.08 mm on the head (EN 13674-1 allows +-0.6 mm).
  ImportOptions o;
  o.rotate_rad = std::atan(1.0 / 40.0);
  const Profile ref(ImportProfile(testing::ContactRepo() + "MBench_UIC60_v3.prr", o));
  const Profile e1(MakeStandardProfile("60e1"));
  for (double y = -10.0; y <= 10.0; y += 0.05) EXPECT_NEAR(ref.Z(y), e1.Z(y), 2e-3) << y;
  double worst_head = 0, worst_flank = 0;
  for (double y = -36.9; y <= 36.9; y += 0.05) {
    const double dz = std::abs(ref.Z(y) - e1.Z(y));
    double& worst = std::abs(y) <= 34.0 ? worst_head : worst_flank;
    worst = std::max(worst, dz);
  }
  EXPECT_LT(worst_head, 0.08);
  EXPECT_LT(worst_flank, 0.1 * 20);  // flank slope 20: 0.1 mm across is 2 mm in z
  RecordProperty("max_dz_head_mm", std::to_string(worst_head));
}

}  // namespace
}  // namespace flange
