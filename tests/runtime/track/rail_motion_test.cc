// Tests for runtime/rail_motion: rails moved by expressions (the manual's
// slump, §1.4.1.2.2; a shaker's sine) and by point lists, against their
// closed forms, and the refusals.
#include "flange/runtime/track/rail_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flange::runtime {
namespace {

constexpr double kPi = std::numbers::pi;

std::string ErrorOf(const std::array<std::string, 4>& e) {
  try {
    (void)RailMotion::FromExpressions(e);
  } catch (const std::invalid_argument& x) {
    return x.what();
  }
  return "";
}

TEST(RailMotion, TheManualsSlumpAndItsSlopeMatchTheirClosedForms) {
  // §1.4.1.2.2: h = -H/2 (1 - cos(pi (x - x0) / L)) on [x0, x0 + L], here
  // H = 12 mm, L = 8 m, x0 = 20 m on the left rail. The value is muparser's
  // own arithmetic (1e-15 m asked); the slope is a five-point difference of
  // step 1e-4 m, truncation H/2 (pi/L)^5 h^4 / 30 ~ 1e-20, rounding
  // ~1e-16 m / 1e-4 m: 1e-10 asked.
  const double H = 0.012, L = 8.0, x0 = 20.0;
  const RailMotion m =
      RailMotion::FromExpressions({"(s > 20 && s < 28) ? -0.006 * (1 - cos(pi * (s - 20) / 8)) : 0", "", "", ""});
  EXPECT_FALSE(m.empty());
  EXPECT_FALSE(m.over_time());
  for (double s : {19.0, 20.5, 22.0, 24.0, 26.3, 27.9, 29.0}) {
    RailOffsets r;
    m.AddTo(3.0, s, 1, &r);
    const bool in = s > x0 && s < x0 + L;
    const double h = in ? -0.5 * H * (1.0 - std::cos(kPi * (s - x0) / L)) : 0.0;
    const double dh = in ? -0.5 * kPi * H / L * std::sin(kPi * (s - x0) / L) : 0.0;
    EXPECT_NEAR(r.z[0], h, 1e-15) << s;
    EXPECT_NEAR(r.z_slope[0], dh, 1e-10) << s;
    EXPECT_EQ(r.z_rate[0], 0.0);
    EXPECT_EQ(r.z[1], 0.0);
    EXPECT_EQ(r.y[0], 0.0);
  }
}

TEST(RailMotion, AShakersSineHasItsRateAndAddsToTheIrregularities) {
  // z = A sin(2 pi f t) on both rails, lateral A/2 cos on the right: rate
  // A 2 pi f cos(2 pi f t) by a five-point difference of step 1e-5 s
  // (truncation A w^5 h^4 / 30 ~ 1e-14 m/s at 7 Hz; 1e-9 m/s asked)
  const double A = 0.002, f = 7.0, w = 2.0 * kPi * f;
  const RailMotion m = RailMotion::FromExpressions(
      {"0.002 * sin(2 * pi * 7 * t)", "0.002 * sin(2 * pi * 7 * t)", "", "0.001 * cos(2 * pi * 7 * t) * wheelset"});
  EXPECT_TRUE(m.over_time());
  for (double t : {0.0, 0.013, 0.25, 1.7}) {
    RailOffsets r;
    r.z[0] = 0.004;  // an irregularity already there
    m.AddTo(t, 55.0, 2, &r);
    EXPECT_NEAR(r.z[0], 0.004 + A * std::sin(w * t), 1e-15);
    EXPECT_NEAR(r.z[1], A * std::sin(w * t), 1e-15);
    EXPECT_NEAR(r.z_rate[0], A * w * std::cos(w * t), 1e-9);
    EXPECT_NEAR(r.y[1], 2.0 * 0.5 * A * std::cos(w * t), 1e-15);  // wheelset 2
    EXPECT_NEAR(r.y_rate[1], -2.0 * 0.5 * A * w * std::sin(w * t), 1e-9);
    EXPECT_EQ(r.z_slope[0], 0.0);  // not a function of s
  }
}

TEST(RailMotion, CopiesEvaluateOnTheirOwn) {
  // each copy compiles its own expressions, bound to its own variables:
  // the original gone, the copy still answers
  auto original = std::make_unique<RailMotion>(RailMotion::FromExpressions({"", "t + s", "", ""}));
  const RailMotion copy = *original;
  RailMotion assigned;
  assigned = *original;
  original.reset();
  RailOffsets a, b;
  copy.AddTo(1.5, 2.0, 1, &a);
  assigned.AddTo(0.5, 1.0, 1, &b);
  EXPECT_DOUBLE_EQ(a.z[1], 3.5);
  EXPECT_DOUBLE_EQ(b.z[1], 1.5);
  EXPECT_NEAR(a.z_slope[1], 1.0, 1e-9);
  EXPECT_NEAR(a.z_rate[1], 1.0, 1e-9);
}

TEST(RailMotion, APointListIsExactForAQuadraticInsideAndHeldBeyond) {
  // the three-point slopes are exact for a parabola, so the cubic Hermite
  // pieces between interior points reproduce it (1e-15 m); at the ends the
  // slope is 0 and beyond them the end value holds
  const std::vector<double> x = {0.0, 0.5, 1.25, 2.0, 3.0, 3.5};
  std::vector<double> z;
  for (double v : x) z.push_back(0.001 * (v * v - 2.0 * v));
  const RailMotion m = RailMotion::FromPoints(true, x, {std::vector<double>{}, z, {}, {}});
  EXPECT_TRUE(m.over_time());
  for (double t : {0.6, 1.0, 1.6, 2.4, 2.99}) {
    RailOffsets r;
    m.AddTo(t, 100.0, 3, &r);
    EXPECT_NEAR(r.z[1], 0.001 * (t * t - 2.0 * t), 1e-15) << t;
    EXPECT_NEAR(r.z_rate[1], 0.001 * (2.0 * t - 2.0), 1e-14) << t;
    EXPECT_EQ(r.z[0], 0.0);
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    RailOffsets r;
    m.AddTo(x[i], 0.0, 1, &r);
    EXPECT_NEAR(r.z[1], z[i], 1e-18);  // through every point
  }
  RailOffsets before, after;
  m.AddTo(-1.0, 0.0, 1, &before);
  m.AddTo(9.0, 0.0, 1, &after);
  EXPECT_EQ(before.z[1], z.front());
  EXPECT_EQ(after.z[1], z.back());
  EXPECT_EQ(after.z_rate[1], 0.0);
  // over position: the slope goes to d/ds
  const RailMotion p = RailMotion::FromPoints(false, x, {z, {}, {}, {}});
  RailOffsets r;
  p.AddTo(0.0, 1.6, 1, &r);
  EXPECT_FALSE(p.over_time());
  EXPECT_NEAR(r.z_slope[0], 0.001 * (2.0 * 1.6 - 2.0), 1e-14);
  EXPECT_EQ(r.z_rate[0], 0.0);
}

TEST(RailMotion, BadInputIsRefusedSayingWhat) {
  EXPECT_NE(ErrorOf({"", "", "sin(t", ""}).find("left_y = 'sin(t'"), std::string::npos);
  EXPECT_NE(ErrorOf({"", "", "", "speed * t"}).find("right_y"), std::string::npos);  // unknown variable
  EXPECT_NE(ErrorOf({"1 / s", "", "", ""}).find("not finite"), std::string::npos);
  EXPECT_TRUE(RailMotion::FromExpressions({"", "", "", ""}).empty());
  auto points_error = [](std::vector<double> x, std::array<std::vector<double>, 4> v) -> std::string {
    try {
      (void)RailMotion::FromPoints(true, std::move(x), std::move(v));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(points_error({0.0}, {{{1.0}, {}, {}, {}}}).find("at least 2"), std::string::npos);
  EXPECT_NE(points_error({0.0, 1.0, 1.0}, {{{0, 0, 0}, {}, {}, {}}}).find("point 3"), std::string::npos);
  EXPECT_NE(points_error({0.0, 1.0}, {{{}, {0.0}, {}, {}}}).find("right_z has 1 values for 2 points"),
            std::string::npos);
}

}  // namespace
}  // namespace flange::runtime
