// Tests for contact/penetration: interpenetration regions of §1.3.2 against
// the closed form of a flat wheel pressed into the 300 mm crown.
#include "flange/contact/penetration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"
#include "flange/contact/table.h"

namespace flange::contact {
namespace {

using testing::Cylinder;
using testing::Standard;

TEST(Penetration, FlatWheelIntoTheCrownGivesOneChordRegion) {
  // A flat wheel sunk h below the crown top cuts the R = 300 arc over the
  // chord y = +-sqrt(2 R h - h^2); deepest point and normal solution at the
  // crown centre, both depths h. The rail polyline (0.25 mm step) bends
  // only at its points, so the chord ends carry a sampling error of order
  // step^2 / (8 R) in z, i.e. ~1e-4 mm in y here.
  SideSetup s{Cylinder(), Standard("60e1"), 0.0, 0.0};
  const NearestPoints np(s, {});
  const double h = 0.1, R = 300.0;
  const std::vector<PenetrationRegion> r = PenetrationRegions(np, 0.0, 0.0, -h);
  ASSERT_EQ(r.size(), 1u);
  const double half = std::sqrt(2.0 * R * h - h * h);
  EXPECT_NEAR(r[0].y_begin_mm, -half, 2e-3);
  EXPECT_NEAR(r[0].y_end_mm, half, 2e-3);
  EXPECT_NEAR(r[0].depth_mm, h, 1e-6);
  EXPECT_NEAR(r[0].deepest.y_rail, 0.0, 1e-3);
  ASSERT_TRUE(r[0].normal_converged);
  EXPECT_NEAR(r[0].y_rail_normal_mm, 0.0, 1e-3);
  EXPECT_NEAR(r[0].normal_depth_mm, h, 1e-6);
}

TEST(Penetration, NoRegionWhenTheWheelIsAbove) {
  SideSetup s{Cylinder(), Standard("60e1"), 0.0, 0.0};
  EXPECT_TRUE(PenetrationRegions(NearestPoints(s, {}), 0.0, 0.0, 0.05).empty());
}

TEST(Penetration, TwoPointPositionPressedDownGivesTreadAndFlangeRegions) {
  // S1002 on 60E1 at its critical offset: tread and gauge corner touch at the
  // same height, so lowering the wheel 5 um opens two separate regions (between them the
  // gap is only a few hundredths of a millimetre).
  SideSetup s{Standard("s1002"), Standard("60e1"), std::atan(1.0 / 40.0), 0.0};
  const NearestPoints np(s, {});
  TableGrid g;
  g.dalpha_count = 1;
  WheelsetSetup w;
  w.left = w.right = s;
  const ContactTableData t = BuildContactTable(w, {}, g);
  const double dy_star = t.side[0].dy_star_m[0] * 1e3;
  const ContactPoint tread = np.Nearest(dy_star + 1e-3, 0.0);
  const std::vector<PenetrationRegion> r = PenetrationRegions(np, dy_star, 0.0, -tread.delta_z - 0.005);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_LT(r[0].deepest.angle, 0.2);   // running surface
  EXPECT_GT(r[1].deepest.angle, 0.25);  // gauge corner / flange root
  for (const PenetrationRegion& q : r) {
    EXPECT_NEAR(q.depth_mm, 0.005, 2e-4);
    EXPECT_TRUE(q.normal_converged);
    // along the normal the interpenetration is the vertical one times cos(beta)
    EXPECT_NEAR(q.normal_depth_mm, q.depth_mm * std::cos(q.deepest.angle), 2e-4);
  }
}

}  // namespace
}  // namespace flange::contact
