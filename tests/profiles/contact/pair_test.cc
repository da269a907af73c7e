// Tests for contact/pair and contact/two_point: a rigid wheelset on its
// rails (§1.3.1.1.3, §1.4.1.1.3) against closed forms and the behaviour of
// S1002 on 60E1 described in the manual.
#include "flange/contact/pair.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"
#include "flange/profiles/import.h"
#include "test_paths.h"

namespace flange::contact {
namespace {

using testing::Cylinder;
using testing::Standard;
using testing::Symmetric;

std::size_t IndexOf(const PairResult& r, double y) {
  for (std::size_t i = 0; i < r.y_mm.size(); ++i)
    if (std::abs(r.y_mm[i] - y) < 1e-9) return i;
  ADD_FAILURE() << "no y = " << y;
  return 0;
}

TEST(Pair, LevelConeGivesTwiceItsConicityOnAnyRail) {
  // r_l = r0 + lambda y, r_r = r0 - lambda y  =>  dr = 2 lambda y (§1.3.1.1.3.1)
  PairOptions o;
  o.wheelset_roll = false;
  for (const char* rail : {"60e1", "54e1"}) {
    const PairResult r = AnalysePair(Symmetric(Standard("cone20"), Standard(rail), std::atan(0.05)), {}, o);
    for (double y = -4.0; y <= 4.0; y += 0.5)
      EXPECT_NEAR(r.dr_mm[IndexOf(r, y)], 2.0 * 0.05 * y, 1e-6) << rail << " y=" << y;
    for (double a : {2.0, 3.0, 4.0}) EXPECT_NEAR(EquivalentConicity(r.Rrd(), a).tan_gamma_e, 0.05, 1e-4) << a;
    EXPECT_NEAR(r.simplified.lambda, 0.05, 1e-4);
    EXPECT_NEAR(r.simplified.epsilon, 0.0, 1e-6);  // the cone touches the crown top: beta stays 1:20
    EXPECT_NEAR(r.simplified.beta0, std::atan(0.05), 1e-5);
  }
}

TEST(Pair, RollingConeSeesTheCrownRadius) {
  // With the wheelset rolled onto both rails (roll ~ 2 lambda y / L), each
  // contact moves across the crown by R_r * roll, which adds to the wheel
  // shift: dr = 2 lambda y (1 + 2 lambda R_r / L) to first order.
  const PairResult r = AnalysePair(Symmetric(Standard("cone20"), Standard("60e1"), std::atan(0.05)), {});
  const double expected = 0.05 * (1.0 + 2.0 * 0.05 * 300.0 / 1500.0);
  EXPECT_NEAR(EquivalentConicity(r.Rrd(), 3.0).tan_gamma_e, expected, 2e-4);
  EXPECT_NEAR(r.roll_rad[IndexOf(r, 3.0)], 2.0 * 0.05 * 3.0 / 1500.0, 2e-6);
}

TEST(Pair, CylinderHasNoConicity) {
  const PairResult r = AnalysePair(Symmetric(Cylinder(), Standard("60e1"), 0.025), {});
  for (double dr : r.dr_mm) EXPECT_NEAR(dr, 0.0, 1e-9);
  EXPECT_EQ(EquivalentConicity(r.Rrd(), 3.0).tan_gamma_e, 0.0);
  EXPECT_FALSE(r.two_point());  // no flange
}

// S1002 on 60E1 at 1:40, gauge 1435, back-to-back 1360, r0 0.46 m.
class S1002On60E1 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    result_ = new PairResult(AnalysePair(Symmetric(Standard("s1002"), Standard("60e1"), std::atan(1.0 / 40.0)), {}));
  }
  static void TearDownTestSuite() { delete result_; }
  static PairResult* result_;
};
PairResult* S1002On60E1::result_ = nullptr;

TEST_F(S1002On60E1, JumpsToTheFlangeRootOnTheSideItMovesTo) {
  const PairResult& r = *result_;
  ASSERT_TRUE(r.flange[0].found);
  ASSERT_TRUE(r.flange[1].found);
  // Symmetric pair: both sides reach two-point contact at the same shift.
  EXPECT_NEAR(r.flange[0].clearance_mm, r.flange[1].clearance_mm, 1e-6);
  // The clearance from the geometry: (S - B2B - 2 Sd) / 2 = (1435 - 1360 -
  // 65) / 2 = 5 mm at the Sd level; the two-point contact comes a little
  // later because the gauge corner meets the flange root below it. The value
  // pinned here (5.276 mm) is what the refined criterion gives.
  EXPECT_NEAR(r.flange[0].clearance_mm, 5.276, 0.01);
  // The jump goes from the running surface (y_r ~ 15 mm, angle ~ 0.13 rad)
  // onto the gauge corner (y_r ~ 26.6 mm, R13) at about 0.3 rad: the "flange
  // root" contact; tread and flange points are equally low there.
  EXPECT_NEAR(r.flange[0].tread.y_rail, 15.3, 0.2);
  EXPECT_NEAR(r.flange[0].flange.y_rail, 26.65, 0.1);
  EXPECT_NEAR(r.flange[0].flange.angle, 0.307, 0.003);
  EXPECT_NEAR(r.flange[0].tread.delta_z, r.flange[0].flange.delta_z, 1e-6);
  EXPECT_NEAR(r.flange[0].flange.curvature_rail, 1.0 / 13.0, 2e-3);  // the 60E1 R13 gauge corner
  // Moving left, the left wheel reaches its flange; the right one stays on its tread.
  const std::size_t i7 = IndexOf(r, 7.0), m7 = IndexOf(r, -7.0);
  EXPECT_EQ(r.side[0].flange_contact[i7], 1);
  EXPECT_EQ(r.side[1].flange_contact[i7], 0);
  EXPECT_EQ(r.side[1].flange_contact[m7], 1);
  // At 7 mm the contact is on the flange flank, whose angle in S1002 is 70 deg.
  EXPECT_NEAR(r.side[0].angle[i7], 70.0 * M_PI / 180.0, 0.005);
  EXPECT_LT(r.side[1].angle[i7], 0.02);
}

TEST_F(S1002On60E1, CurvesAreAntisymmetric) {
  const PairResult& r = *result_;
  for (std::size_t i = 0; i < r.y_mm.size(); ++i) {
    const std::size_t j = r.y_mm.size() - 1 - i;
    EXPECT_NEAR(r.dr_mm[i], -r.dr_mm[j], 1e-6);
    EXPECT_NEAR(r.side[0].angle[i], r.side[1].angle[j], 1e-6);
    EXPECT_NEAR(r.roll_rad[i], -r.roll_rad[j], 1e-9);
  }
}

TEST_F(S1002On60E1, ContactJumpsAcrossTheCrownNearTheCentre) {
  // The well-known S1002/UIC60 1:40 behaviour: at a fraction of a millimetre
  // the contact leaves the crown centre for y_r ~ 10 mm, which is why the
  // conicity is high at small amplitudes and falls with amplitude.
  const PairResult& r = *result_;
  EXPECT_LT(std::abs(r.side[0].y_rail[IndexOf(r, 0.0)]), 1.0);
  EXPECT_GT(r.side[0].y_rail[IndexOf(r, 0.5)], 9.0);
  const RrdCurve c = r.Rrd();
  const double t2 = EquivalentConicity(c, 2.0).tan_gamma_e, t4 = EquivalentConicity(c, 4.0).tan_gamma_e;
  EXPECT_GT(t2, t4);
  EXPECT_NEAR(EquivalentConicity(c, 3.0).tan_gamma_e, 0.169, 0.002);
}

TEST_F(S1002On60E1, ManchesterBenchmarkWheelFileGivesTheSamePair) {
  // The independent SIMPACK file of the Manchester benchmark S1002 must give
  // the same contact geometry as our generated S1002 (they agree to 5 um).
  ImportOptions o;
  auto wheel = std::make_shared<Profile>(ImportProfile(flange::testing::ContactRepo() + "MBench_S1002_v3.prw", o));
  const PairResult m = AnalysePair(Symmetric(wheel, Standard("60e1"), std::atan(1.0 / 40.0)), {});
  EXPECT_NEAR(m.flange[0].clearance_mm, result_->flange[0].clearance_mm, 0.01);
  EXPECT_NEAR(EquivalentConicity(m.Rrd(), 3.0).tan_gamma_e, EquivalentConicity(result_->Rrd(), 3.0).tan_gamma_e, 1e-3);
}

TEST(Pair, ManualJumpCriteriaMissTheGaugeCornerJump) {
  // With the manual's example values (20 mm, 0.5) the 11 mm jump onto the
  // gauge corner at 0.3 rad does not count as two-point contact; this is why
  // flange's defaults are 5 mm and 0.25 (setup.h).
  ContactCriteria manual;
  manual.eta_y_mm = 20.0;
  manual.eta_n = 0.5;
  const WheelsetGeometry g(Symmetric(Standard("s1002"), Standard("60e1"), std::atan(1.0 / 40.0)), manual);
  EXPECT_FALSE(FindFlangeContact(g, Side::kLeft, 10.0, 0.1).found);
}

TEST(Pair, BadOptionsAreRejected) {
  PairOptions o;
  o.step_mm = -1.0;
  EXPECT_THROW(AnalysePair(Symmetric(Standard("s1002"), Standard("60e1"), 0.025), {}, o), std::invalid_argument);
  WheelsetSetup s = Symmetric(Standard("s1002"), Standard("60e1"), 0.025);
  s.left.wheel = Standard("60e1");  // a rail as the wheel
  EXPECT_THROW(AnalysePair(s, {}), std::invalid_argument);
}

}  // namespace
}  // namespace flange::contact
