// Tests for tracks/geometry and tracks/switch_geometry: closed forms of
// clothoids, circles, the manual's S-curve and the R65 1/11 switch.
#include "flange/tracks/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange::tracks {
namespace {

// Gauss-Legendre integration of clothoids and exact arcs: positions agree
// with closed forms to ~1e-9 m over a few hundred metres.
constexpr double kPositionTol = 1e-7;  // m
constexpr double kAngleTol = 1e-10;    // rad

CurveSection Curve(bool right, double p1, double s, double p2, double r, double h) {
  CurveSection c;
  c.right = right;
  c.entry = p1;
  c.steady = s;
  c.exit = p2;
  c.radius = r;
  c.cant = h;
  return c;
}

std::size_t At(const TrackGeometry& g, double s) {
  return static_cast<std::size_t>(std::lround(s / (g.s[1] - g.s[0])));
}

TEST(TrackGeometry, ClothoidCurvatureIsLinearAndHeadingIsItsIntegral) {
  TrackLayout l;
  l.horizontal = {TangentSection{10.0, {}}, Curve(true, 70.0, 150.0, 60.0, 300.0, 0.09), TangentSection{20.0, {}}};
  const TrackGeometry g = BuildTrack(l);
  for (double u = 0.0; u <= 70.0; u += 7.25) {
    const std::size_t i = At(g, 10.0 + u);
    EXPECT_NEAR(g.curvature[i], -u / (70.0 * 300.0), 1e-12) << u;
    EXPECT_NEAR(g.heading[i], -u * u / (2.0 * 70.0 * 300.0), kAngleTol) << u;
  }
  // the whole curve turns by (p1/2 + s + p2/2) / R
  EXPECT_NEAR(g.heading.back(), -(35.0 + 150.0 + 30.0) / 300.0, kAngleTol);
  // heading is the integral of curvature along the whole track (trapezoid
  // rule on 0.25 m samples of a piecewise linear curvature is exact except
  // in the four samples holding a kink: error <= h^2 |dk| / 8)
  double psi = 0.0;
  for (std::size_t i = 1; i < g.s.size(); ++i)
    psi += 0.5 * (g.curvature[i] + g.curvature[i - 1]) * (g.s[i] - g.s[i - 1]);
  EXPECT_NEAR(psi, g.heading.back(), 1e-6);
}

TEST(TrackGeometry, CircleEndsWhereTheClosedFormSays) {
  TrackLayout l;
  l.step = 0.5;
  l.horizontal = {Curve(false, 0.0, 300.0, 0.0, 500.0, 0.0)};
  const TrackGeometry g = BuildTrack(l);
  const double psi = 300.0 / 500.0;
  EXPECT_NEAR(g.heading.back(), psi, kAngleTol);
  EXPECT_NEAR(g.x.back(), 500.0 * std::sin(psi), kPositionTol);
  EXPECT_NEAR(g.y.back(), 500.0 * (1.0 - std::cos(psi)), kPositionTol);
  EXPECT_NEAR(g.min_radius(), 500.0, 1e-9);
}

TEST(TrackGeometry, ManualSCurveIsContinuous) {
  // §1.2.1.2: L0=10, p11=70, s1=150, R1=300, p12=60, h1=0.09, L=10,
  // p21=50, s2=140, R2=330, p22=70, h2=0.1
  SCurveParameters p{10, 70, 150, 300, 0.09, 60, 10, 50, 140, 330, 0.1, 70, 20, Transition::kClothoid};
  TrackLayout l;
  l.horizontal = SCurve(p);
  const TrackGeometry g = BuildTrack(l);
  EXPECT_NEAR(g.length(), 10 + 280 + 10 + 260 + 20, 1e-9);
  EXPECT_NEAR(g.heading.back(), -(35.0 + 150.0 + 30.0) / 300.0 + (25.0 + 140.0 + 35.0) / 330.0, kAngleTol);
  // continuity at every joint: no jump larger than what the step allows
  const double h = g.s[1] - g.s[0];
  for (std::size_t i = 1; i < g.s.size(); ++i) {
    const double ds = g.s[i] - g.s[i - 1];
    const double chord = std::hypot(g.x[i] - g.x[i - 1], g.y[i] - g.y[i - 1]);
    ASSERT_LE(chord, ds + 1e-12);
    ASSERT_GE(chord, ds * (1.0 - 1e-6));
    ASSERT_LE(std::abs(g.heading[i] - g.heading[i - 1]), ds / 300.0 + 1e-12);
    ASSERT_LE(std::abs(g.curvature[i] - g.curvature[i - 1]), h / (50.0 * 300.0) + 1e-12);  // steepest ramp
    ASSERT_LE(std::abs(g.cant_left[i] - g.cant_left[i - 1]), h * 0.09 / 60.0 + 1e-12);
  }
  // outer rails: left in the right curve, right in the left curve
  EXPECT_NEAR(g.cant_left[At(g, 10 + 70 + 75)], 0.09, 1e-12);
  EXPECT_NEAR(g.cant_right[At(g, 10 + 70 + 75)], 0.0, 1e-12);
  EXPECT_NEAR(g.cant_right[At(g, 300 + 50 + 70)], 0.1, 1e-12);
  EXPECT_NEAR(g.cant_left[At(g, 10 + 35)], 0.045, 1e-12);  // halfway up the ramp
  // automatic widening: 10 mm for R in [300, 350]
  EXPECT_NEAR(g.widening[At(g, 10 + 70 + 75)], 0.010, 1e-12);
  EXPECT_NEAR(g.curves[0].balance_speed, std::sqrt(9.81 * 300.0 * std::tan(std::asin(0.09 / 1.5))), 1e-9);
}

TEST(TrackGeometry, CubicParabolaTransitions) {
  TrackLayout l;
  CurveSection c = Curve(true, 80.0, 100.0, 80.0, 600.0, 0.1);
  c.transition = Transition::kCubicParabola;
  l.horizontal = {TangentSection{20.0, {}}, c, TangentSection{20.0, {}}};
  const TrackGeometry g = BuildTrack(l);
  // y = x^3 / (6 R X): the end of the entry lies at x = X, y = X^2 / (6 R)
  // (measured from the start of the curve), heading -atan(X / (2 R))
  const double X = 80.0;
  const double arc = g.curves[0].end - g.curves[0].start;
  EXPECT_GT(arc, 100.0 + 2.0 * X);  // the parabola is longer than its projection
  for (std::size_t i = 1; i < g.s.size(); ++i) {
    ASSERT_LE(std::abs(g.heading[i] - g.heading[i - 1]), (g.s[i] - g.s[i - 1]) / 600.0 + 1e-9);
    ASSERT_LE(std::hypot(g.x[i] - g.x[i - 1], g.y[i] - g.y[i - 1]), g.s[i] - g.s[i - 1] + 1e-9);
  }
  // find the sample nearest the end of the entry parabola by its x
  std::size_t k = 0;
  while (g.x[k] < 20.0 + X) ++k;
  const double t = (20.0 + X - g.x[k - 1]) / (g.x[k] - g.x[k - 1]);
  EXPECT_NEAR(g.y[k - 1] + t * (g.y[k] - g.y[k - 1]), -X * X / (6.0 * 600.0), 1e-5);
  // too long for a cubic parabola
  c.entry = 400.0;
  l.horizontal = {c};
  EXPECT_THROW(BuildTrack(l), std::invalid_argument);
}

TEST(TrackGeometry, CantSmoothingRemovesTheKinks) {
  TrackLayout l;
  CurveSection c = Curve(true, 60.0, 100.0, 60.0, 800.0, 0.12);
  c.smoothing = 20.0;
  l.horizontal = {TangentSection{30.0, {}}, c, TangentSection{30.0, {}}};
  const TrackGeometry g = BuildTrack(l);
  const double h = g.s[1] - g.s[0];
  // slope changes by at most h * (0.12 / 60) / 20 per step, no jump
  for (std::size_t i = 2; i < g.s.size(); ++i) {
    const double s1 = (g.cant_left[i] - g.cant_left[i - 1]) / h, s0 = (g.cant_left[i - 1] - g.cant_left[i - 2]) / h;
    ASSERT_LE(std::abs(s1 - s0), h * (0.12 / 60.0) / 20.0 + 1e-9) << g.s[i];
  }
  EXPECT_NEAR(g.cant_left[At(g, 30 + 60 + 50)], 0.12, 1e-12);  // the steady value is kept
  EXPECT_NEAR(g.cant_left[At(g, 30 + 30)], 0.06, 1e-12);       // and the mid-ramp value
}

TEST(TrackGeometry, VerticalProfileWithSmoothingArc) {
  TrackLayout l;
  l.horizontal = {TangentSection{1000.0, {}}};
  l.vertical = {SlopeSection{500.0, 0.005, 0.0}, SlopeSection{500.0, -0.003, 5000.0}};
  const TrackGeometry g = BuildTrack(l);
  EXPECT_NEAR(g.z.back(), 2.5 - 1.5, 1e-12);
  EXPECT_NEAR(g.z[At(g, 100.0)], 0.5, 1e-12);
  // the arc of radius 5000 m spans 5000 * 0.008 = 40 m and keeps the grade continuous
  EXPECT_NEAR(g.grade[At(g, 500.0)], 0.001, 1e-9);
  EXPECT_NEAR(g.grade[At(g, 480.0)], 0.005, 1e-9);
  EXPECT_NEAR(g.grade[At(g, 520.0)], -0.003, 1e-9);
  // curvature of the arc: d(grade)/ds = 1 / 5000
  EXPECT_NEAR((g.grade[At(g, 505.0)] - g.grade[At(g, 495.0)]) / 10.0, -1.0 / 5000.0, 1e-9);
}

TEST(Switch, R65OneInElevenMatchesFigure1142) {
  // Figure 1.142: theoretical length 28.048 m, tangent before the frog 3285 mm.
  const SwitchDerived d = DeriveSwitch(R65Switch1in11());
  EXPECT_NEAR(d.theoretical_length, 28.048, 5e-4);
  EXPECT_NEAR(d.k, 3.285, 5e-4);
  // full length = q + L_t + m by construction (the figure omits m; see R65Switch1in11)
  EXPECT_NEAR(d.full_length, 34.862, 5e-4);
}

TEST(Switch, DivergingRouteTurnsByTheSwitchAngle) {
  for (bool facing : {true, false})
    for (bool left : {true, false}) {
      SwitchSection s;
      s.parameters = R65Switch1in11();
      s.facing = facing;
      s.left = left;
      TrackLayout l;
      l.step = 0.1;
      l.horizontal = {TangentSection{5.0, {}}, s, TangentSection{5.0, {}}};
      const TrackGeometry g = BuildTrack(l);
      // facing left turns left; trailing runs the route backwards
      const double sign = (left ? 1.0 : -1.0) * (facing ? 1.0 : -1.0);
      EXPECT_NEAR(g.heading.back(), sign * s.parameters.alpha, 1e-9) << facing << left;
      ASSERT_EQ(g.kink_s.size(), 1u);
      EXPECT_NEAR(g.kink_angle[0], sign * s.parameters.beta_n, 1e-15);
      // the route is measured along its curves (34.913 m), a little longer
      // than the switch's length projected on the main line (34.862 m)
      const double route = g.sections[1].length;
      EXPECT_NEAR(
          route,
          2.769 + 300.0 * (s.parameters.alpha - s.parameters.beta_n) + DeriveSwitch(s.parameters).k + s.parameters.m,
          1e-9);
      EXPECT_NEAR(g.kink_s[0], facing ? 5.0 + 2.769 : 5.0 + route - 2.769, 1e-9);
    }
}

TEST(Switch, CurvedFrogTailTurnsFurther) {
  // with R1 the frog tail m is an arc: the route turns by alpha + m / R1
  SwitchSection s;
  s.parameters = R65Switch1in11();
  s.parameters.r1 = 500.0;
  s.left = true;
  TrackLayout l;
  l.horizontal = {s};
  const TrackGeometry g = BuildTrack(l);
  EXPECT_NEAR(g.heading.back(), s.parameters.alpha + s.parameters.m / 500.0, 1e-9);
}

TEST(TrackGeometry, BadInputIsRejected) {
  TrackLayout l;
  l.horizontal = {Curve(true, 10, 10, 10, -300, 0)};
  EXPECT_THROW(BuildTrack(l), std::invalid_argument);
  l.horizontal = {TangentSection{-1.0, {}}};
  EXPECT_THROW(BuildTrack(l), std::invalid_argument);
  SwitchSection s;
  s.parameters = R65Switch1in11();
  s.parameters.r = 3000.0;  // would deviate more than the gauge before the frog angle (k < 0)
  l.horizontal = {s};
  EXPECT_THROW(BuildTrack(l), std::invalid_argument);
  l.horizontal = {};
  EXPECT_THROW(BuildTrack(l), std::invalid_argument);
  CurveSection c = Curve(true, 20, 100, 20, 500, 0.1);
  c.smoothing = 30.0;  // longer than the transitions
  l.horizontal = {c};
  EXPECT_THROW(BuildTrack(l), std::invalid_argument);
}

TEST(TrackGeometry, AutomaticWideningRule) {
  EXPECT_EQ(AutomaticWidening(250.0), 0.015);
  EXPECT_EQ(AutomaticWidening(300.0), 0.010);
  EXPECT_EQ(AutomaticWidening(350.0), 0.010);
  EXPECT_EQ(AutomaticWidening(351.0), 0.0);
}

}  // namespace
}  // namespace flange::tracks
