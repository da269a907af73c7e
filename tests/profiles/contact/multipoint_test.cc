// Tests for contact/multipoint: the normal separation against the closed
// form of a flat wheel over the 300 mm crown and against the curvatures at
// the point; the potential points of S1002 on 60E1 (one on the tread, the
// tread and the gauge corner in two-point contact, numbered from the field
// side, the same points as the two-point table's); and the table written
// and read back.
#include "flange/contact/multipoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "fixtures.h"
#include "flange/contact/table.h"

namespace flange::contact {
namespace {

using testing::Cylinder;
using testing::Pair;
using testing::Standard;

std::vector<double> Offsets(double half, double step) {
  std::vector<double> s;
  for (double v = -half; v <= half + 1e-9; v += step) s.push_back(v);
  return s;
}

TEST(Multipoint, AFlatWheelOverTheCrownIsTheCirclesSagitta) {
  // Along the crown's normal (vertical at its top) the flat wheel and the
  // R = 300 mm arc part by R - sqrt(R^2 - s^2). The arc reaches past
  // +-10 mm on 60E1; the rail spline's fit to the polyline (0.25 mm step)
  // holds the sagitta to about 0.3 um (measured).
  SideSetup side{Cylinder(), Standard("60e1"), 0.0, 0.0};
  const NearestPoints np(side, {});
  const ContactPoint c = np.Nearest(0.0, 0.0);
  ASSERT_NEAR(c.y_rail, 0.0, 1e-3);
  const std::vector<double> s = Offsets(8.0, 0.5);
  const std::vector<double> h = NormalSeparation(np, c, 0.0, 0.0, s);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double exact = 300.0 - std::sqrt(300.0 * 300.0 - s[i] * s[i]);
    EXPECT_NEAR(h[i] * 1e3, exact, 5e-4) << s[i];
  }
}

TEST(Multipoint, NearEachPointTheSeparationIsItsCurvatures) {
  // h(s) = (k_rail + k_wheel) s^2 / 2 + c3 s^3 + O(s^4) along the common
  // normal; the mean of h(-s) and h(s) drops the cubic term (it alone
  // moves h(+-0.5 mm) by 4 % on the tread). At the tread and, in two-point
  // contact, at the gauge corner too, within 2 % at s = 0.25 mm: the
  // quartic term of 60E1's R 13 mm corner (3 % at 0.5 mm, measured); and
  // the point touches, h(0) = 0, to the minimum's polish.
  const WheelsetSetup w = Pair("s1002", "60e1", std::atan(1.0 / 40.0));
  const NearestPoints np(w.left, {});
  TableGrid g;
  g.dalpha_count = 1;
  const ContactTableData t = BuildContactTable(w, {}, g);
  const double dy_star = t.side[0].dy_star_m[0] * 1e3;
  int touching = 0;
  for (double dy : {w.left.scr_scw_mm, dy_star}) {
    for (const ContactPoint& c : np.Minima(dy, 0.0)) {
      const double touch = (c.delta_z - np.Nearest(dy, 0.0).delta_z) * 1e-3;
      if (touch > 1e-6) continue;  // a minimum that does not touch here
      ++touching;
      const std::vector<double> h = NormalSeparation(np, c, dy, 0.0, {-0.25, 0.0, 0.25});
      const double k = (c.curvature_rail + c.curvature_wheel) * 1e3;  // 1/m
      EXPECT_NEAR(h[1], 0.0, 2e-8) << dy << " " << c.y_rail;
      EXPECT_NEAR(0.5 * (h[0] + h[2]) / (0.5 * k * 0.0625e-6), 1.0, 0.02) << dy << " " << c.y_rail;
    }
  }
  EXPECT_EQ(touching, 3);  // the tread centred; the tread and the gauge corner at dy*
}

TEST(Multipoint, TheTablesPointsAreTheTwoPointTablesFromTheFieldSide) {
  TableGrid g;
  g.dalpha_count = 3;
  g.dalpha_max_rad = 0.01;
  g.multipoint.points = 3;
  const ContactTableData t = BuildContactTable(Pair("s1002", "60e1", std::atan(1.0 / 40.0)), {}, g);
  const ContactTableSide& s = t.side[0];
  const ContactMultipoint& m = s.multipoint;
  ASSERT_EQ(m.points, 3);
  const std::size_t ny = s.dy_m.size(), k = 3, ns = m.s_m.size();
  EXPECT_EQ(ns, 81u);  // +-20 mm every 0.5 mm
  bool saw_two = false;
  for (std::size_t i = 0; i < ny; ++i) {
    const std::size_t e = 1 * ny + i;  // dalpha = 0
    ASSERT_GE(m.count[e], 1.0);
    // the lowest point is the two-point table's tread or flange, whichever touches
    const bool flange_touches = s.flange.valid[e] > 0.5 && s.flange.field[kGap][e] < 1e-9;
    const ContactSlot& slot = flange_touches ? s.flange : s.tread;
    bool found = false;
    for (std::size_t p = 0; p < static_cast<std::size_t>(m.count[e]); ++p) {
      if (p > 0) {
        EXPECT_GT(m.field[kYRail][e * k + p], m.field[kYRail][e * k + p - 1]);  // from the field side
      }
      found = found || (std::abs(m.field[kYRail][e * k + p] - slot.field[kYRail][e]) < 1e-9 &&
                        std::abs(m.field[kWheelHeight][e * k + p] - slot.field[kWheelHeight][e]) < 1e-12);
    }
    EXPECT_TRUE(found) << s.dy_m[i];
    // in two-point contact both the tread and the flange are potential points
    if (std::abs(s.dy_m[i] - s.dy_star_m[1]) < 0.05e-3) {
      saw_two = true;
      EXPECT_GE(m.count[e], 2.0);
      EXPECT_LT(m.field[kAngle][e * k], 0.2);
      EXPECT_GT(m.field[kAngle][e * k + static_cast<std::size_t>(m.count[e]) - 1], 0.25);
    }
  }
  EXPECT_TRUE(saw_two);
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "flange_multipoint_test.h5";
  WriteContactTable(path, t);
  const ContactTableData back = ReadContactTable(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.side[1].multipoint.points, 3);
  EXPECT_EQ(back.side[1].multipoint.separation, t.side[1].multipoint.separation);
  EXPECT_EQ(back.side[0].multipoint.field[kAngle], m.field[kAngle]);
  EXPECT_EQ(back.side[0].multipoint.count, m.count);
}

TEST(Multipoint, RejectsBadOptions) {
  MultipointOptions o;
  o.points = 9;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  o.points = 2;
  o.step_mm = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("step"), std::string::npos);
  o.step_mm = 0.05;  // 481 offsets over +-12 mm
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("offsets"), std::string::npos);
}

}  // namespace
}  // namespace flange::contact
