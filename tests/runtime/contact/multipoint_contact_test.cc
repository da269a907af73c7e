// Tests for runtime/multipoint_contact (§1.3.2): from tables with
// multi-point data, a wheel loaded by Q over its rail finds its patches
// where the profiles interpenetrate: one on S1002/60E1's tread, the tread
// and the gauge corner in two-point contact, and two separate patches on
// a rail head with two crowns, their vertical forces summing to Q; between
// grid entries the lookup blends.
#include "flange/runtime/contact/multipoint_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "flange/contact/multipoint.h"
#include "flange/contact/table.h"
#include "flange/runtime/contact/hertz.h"
#include "profiles/contact/fixtures.h"
#include "runtime/runtime_table.h"

namespace flange::runtime {
namespace {

constexpr double kLoad = 60e3;  // N, vertical

// The wheel height at which the patches' vertical forces carry `load`
// (bisection: they grow as the wheel sinks), and the patches there.
int Loaded(const MultipointLookup& look, double load, std::array<MultipointPatch, 8>* patches, double* height) {
  double top = -1e300;
  for (int i = 0; i < look.count; ++i) top = std::max(top, look.point[static_cast<std::size_t>(i)][kWheelHeight]);
  double hi = top, lo = top - 2e-3;  // hi: no force, lo: far too much
  int n = 0;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    n = MultipointNormal(look, mid, {}, {}, *patches);
    double sum = 0.0;
    for (int k = 0; k < n; ++k)
      sum += (*patches)[static_cast<std::size_t>(k)].normal_force *
             std::cos((*patches)[static_cast<std::size_t>(k)].angle);
    (sum > load ? lo : hi) = mid;
  }
  *height = 0.5 * (lo + hi);
  return MultipointNormal(look, *height, {}, {}, *patches);
}

double Vertical(const std::array<MultipointPatch, 8>& p, int n) {
  double sum = 0.0;
  for (int k = 0; k < n; ++k)
    sum += p[static_cast<std::size_t>(k)].normal_force * std::cos(p[static_cast<std::size_t>(k)].angle);
  return sum;
}

// A table of multi-point data alone for the pair on both sides: offsets
// -1, 0, 1 mm, no roll.
ContactTable MultipointOnly(const contact::SideSetup& s) {
  const contact::NearestPoints np(s, {});
  ContactTableData t;
  t.r0_m = 0.46;
  for (ContactTableSide& side : t.side) {
    side.dy_m = {-1e-3, 0.0, 1e-3};
    side.dalpha_rad = {0.0};
    contact::MultipointOptions o;
    o.points = 3;
    contact::InitMultipoint(o, 1, 3, &side.multipoint);
    for (std::size_t i = 0; i < 3; ++i)
      contact::StoreMultipoint(np, o, 460.0, i, side.dy_m[i] * 1e3, 0.0, np.Minima(side.dy_m[i] * 1e3, 0.0),
                               &side.multipoint);
  }
  return ContactTable(t);
}

const ContactTable& S1002Table() { return testing::S1002On60E1MultipointRuntimeTable(); }

TEST(MultipointContact, AFlatWheelOnTheCrownIsTheMethodsHertzianPatch) {
  // A cylinder over 60E1's 300 mm crown: a Hertzian gap (B/A = 1.53) while
  // the patch stays on the arc. Through the table, the lookup and the
  // normal problem the patch is the one kik_piotrowski_test holds on the
  // analytic gap: at k_delta 0.55 the area 6.6 to 7.5 % above Hertz's at
  // the same force, the approach within 4 %.
  const ContactTable table =
      MultipointOnly({contact::testing::Cylinder(), contact::testing::Standard("60e1"), 0.0, 0.0});
  MultipointLookup look;
  ASSERT_TRUE(LookupMultipoint(table, WheelSide::kLeft, 0.0, 0.0, &look));
  std::array<MultipointPatch, 8> p;
  double height;
  const int n = Loaded(look, kLoad, &p, &height);
  ASSERT_EQ(n, 1);
  EXPECT_NEAR(Vertical(p, n) / kLoad, 1.0, 1e-6);
  const MultipointCandidate& c = look.point[static_cast<std::size_t>(p[0].point)];
  const double A = 0.5 * c[kCurvatureRolling], B = 0.5 * (c[kCurvatureWheel] + c[kCurvatureRail]);
  EXPECT_NEAR(B / A, 1.53, 0.02);
  const HertzPatch h = Hertz(A, B, p[0].normal_force);
  EXPECT_NEAR(p[0].approach / h.penetration, 1.0, 0.04);
  EXPECT_GT(p[0].patch.area / h.area(), 1.06);
  EXPECT_LT(p[0].patch.area / h.area(), 1.09);
  EXPECT_FALSE(p[0].patch.clipped);
}

TEST(MultipointContact, OnS1002sTreadOnePatch) {
  // Centred, S1002 touches 60E1 near the crown: one patch, carrying the
  // load, inside the tabulated separation. The gap is not Hertzian (the
  // tread's and the head's curvatures change across the 19 mm patch):
  // against Hertz from the point's curvatures the patch is 19 % larger and
  // the approach 12 % less (measured; the docs give it).
  const ContactTableSide& side = S1002Table().data().side[0];
  MultipointLookup look;
  ASSERT_TRUE(LookupMultipoint(S1002Table(), WheelSide::kLeft, side.scr_scw_m, 0.0, &look));
  std::array<MultipointPatch, 8> p;
  double height;
  const int n = Loaded(look, kLoad, &p, &height);
  ASSERT_EQ(n, 1);
  EXPECT_NEAR(Vertical(p, n) / kLoad, 1.0, 1e-6);
  EXPECT_LT(std::abs(p[0].angle), 0.1);
  EXPECT_FALSE(p[0].patch.clipped);
}

TEST(MultipointContact, InTwoPointContactTheTreadAndTheGaugeCorner) {
  const ContactTableSide& side = S1002Table().data().side[0];
  MultipointLookup look;
  ASSERT_TRUE(LookupMultipoint(S1002Table(), WheelSide::kLeft, side.dy_star_m[side.dalpha_rad.size() / 2] - 0.2e-3, 0.0,
                               &look));
  std::array<MultipointPatch, 8> p;
  double height;
  const int n = Loaded(look, kLoad, &p, &height);
  ASSERT_EQ(n, 2);
  EXPECT_NEAR(Vertical(p, n) / kLoad, 1.0, 1e-6);
  EXPECT_LT(p[0].angle, 0.2);   // the tread, from the field side
  EXPECT_GT(p[1].angle, 0.25);  // the gauge corner
  EXPECT_GT(p[0].normal_force, 0.0);
  EXPECT_GT(p[1].normal_force, 0.0);
}

TEST(MultipointContact, BetweenEntriesTheLookupBlends) {
  const ContactTableSide& side = S1002Table().data().side[0];
  const double y0 = side.dy_m[40], y1 = side.dy_m[41];
  MultipointLookup a, b, mid;
  LookupMultipoint(S1002Table(), WheelSide::kLeft, y0, 0.0, &a);
  LookupMultipoint(S1002Table(), WheelSide::kLeft, y1, 0.0, &b);
  LookupMultipoint(S1002Table(), WheelSide::kLeft, 0.25 * y0 + 0.75 * y1, 0.0, &mid);
  ASSERT_EQ(a.count, b.count);
  ASSERT_TRUE(mid.blended);
  for (int p = 0; p < a.count; ++p) {
    const std::size_t q = static_cast<std::size_t>(p);
    EXPECT_NEAR(mid.point[q][kWheelHeight], 0.25 * a.point[q][kWheelHeight] + 0.75 * b.point[q][kWheelHeight], 1e-15);
    EXPECT_NEAR(mid.point[q].separation[30], 0.25 * a.point[q].separation[30] + 0.75 * b.point[q].separation[30],
                1e-15);
  }
}

// A rail head with two crowns 20 mm apart, each a 300 mm arc (as a
// parabola), the right one (+y) 20 um lower, and a cylindrical wheel over it.
ContactTable TwoCrowns() {
  ProfileData d;
  d.name = "two crowns";
  d.kind = ProfileKind::kRail;
  for (int i = -140; i <= 140; ++i) {
    const double y = 0.25 * i;
    d.y_mm.push_back(y);
    d.z_mm.push_back(std::max(-(y + 10.0) * (y + 10.0) / 600.0, -(y - 10.0) * (y - 10.0) / 600.0 - 0.02));
  }
  return MultipointOnly({contact::testing::Cylinder(), std::make_shared<Profile>(d), 0.0, 0.0});
}

TEST(MultipointContact, ARailWithTwoCrownsCarriesTheWheelOnTwoPatches) {
  // Both crowns touch, 20 mm apart, the higher carrying more; the vertical
  // forces sum to the load; each patch is the single crown's Hertz-like
  // patch at its own approach (the regions apart), so the higher crown's
  // force over the lower's is (delta_1 / delta_2)^(3/2).
  const ContactTable t = TwoCrowns();
  MultipointLookup look;
  ASSERT_TRUE(LookupMultipoint(t, WheelSide::kLeft, 0.0, 0.0, &look));
  ASSERT_EQ(look.count, 2);
  std::array<MultipointPatch, 8> p;
  double height;
  const int n = Loaded(look, kLoad, &p, &height);
  ASSERT_EQ(n, 2);
  EXPECT_NEAR(Vertical(p, n) / kLoad, 1.0, 1e-6);
  EXPECT_NEAR(look.point[0][kYRail], -10e-3, 0.05e-3);
  EXPECT_NEAR(look.point[1][kYRail], 10e-3, 0.05e-3);
  EXPECT_NEAR(p[0].approach - p[1].approach, 20e-6, 0.5e-6);
  EXPECT_NEAR(p[0].normal_force / p[1].normal_force, std::pow(p[0].approach / p[1].approach, 1.5), 0.01);
  // two separate patches on the rail
  EXPECT_LT(look.point[0][kYRail] + p[0].patch.y_hi, look.point[1][kYRail] + p[1].patch.y_lo);
}

}  // namespace
}  // namespace flange::runtime
