// Tests for runtime/track_geometry: the ideal track under the vehicle and
// the relations between the track frames at two arc lengths.
#include "flange/runtime/track/track_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange::runtime {
namespace {

TEST(TrackGeometry, TangentByDefault) {
  const TrackGeometry t;
  EXPECT_TRUE(t.tangent());
  const FrameOffset o = t.Relative(0.0, 10.0);
  EXPECT_EQ(o.yaw, 0.0);
  EXPECT_EQ(o.lateral, 0.0);
}

TEST(TrackGeometry, ConstantCurveTurnsByArcOverRadius) {
  // on a circle of radius R the tangent turns by dx / R and the chord's
  // end lies dx^2 / (2 R) inside (first order, the frames' small angles)
  const TrackGeometry t("circle", {0.0, 1000.0}, {1.0 / 1200.0, 1.0 / 1200.0}, {-0.1, -0.1});
  for (double dx : {-9.5, 1.28, 9.5}) {
    const FrameOffset o = t.Relative(500.0, 500.0 + dx);
    EXPECT_NEAR(o.yaw, dx / 1200.0, 1e-15) << dx;
    EXPECT_NEAR(o.lateral, dx * dx / 2400.0, 1e-15) << dx;
    EXPECT_EQ(o.roll, 0.0);
    EXPECT_EQ(o.yaw_rate, 0.0);
    EXPECT_NEAR(o.lateral_rate, 0.0, 1e-15);
  }
}

TEST(TrackGeometry, ClothoidVersineIsTheCubicOfItsCurvatureRate) {
  // curvature k = c s from 0: heading c s^2 / 2, offset of the line from the
  // tangent at s = 0 is c s^3 / 6 (exact for Simpson's rule)
  const double c = 1.0 / (1200.0 * 100.0);
  const TrackGeometry t("clothoid", {0.0, 100.0}, {0.0, 100.0 * c}, {0.0, -0.1});
  const FrameOffset o = t.Relative(20.0, 30.0);
  // int_20^30 c u du and int_20^30 (30 - u) c u du
  EXPECT_NEAR(o.yaw, c * (900.0 - 400.0) / 2.0, 1e-15);
  EXPECT_NEAR(o.lateral, c * (30.0 * (900.0 - 400.0) / 2.0 - (27000.0 - 8000.0) / 3.0), 1e-15);
  EXPECT_NEAR(o.yaw_rate, 10.0 * c, 1e-15);
  EXPECT_NEAR(o.roll, -0.01, 1e-15);
  // the rate of the versine moving both points: d/ds int = yaw - dx k(s_a)
  EXPECT_NEAR(o.lateral_rate, o.yaw - 10.0 * 20.0 * c, 1e-15);
}

TEST(TrackGeometry, InlineCurveHasItsSections) {
  SimpleCurve c;
  c.lead_in = 50;
  c.transition = 80;
  c.length = 300;
  c.radius = 1200;
  c.cant = 0.15;
  const TrackGeometry t = TrackGeometry::FromCurve(c);
  const double phi = -std::asin(0.15 / 1.5);  // left curve: right rail raised
  EXPECT_EQ(t.At(25.0).curvature, 0.0);
  EXPECT_NEAR(t.At(90.0).curvature, 0.5 / 1200.0, 1e-15);
  EXPECT_NEAR(t.At(90.0).curvature_rate, 1.0 / (1200.0 * 80.0), 1e-15);
  EXPECT_NEAR(t.At(90.0).roll, 0.5 * phi, 1e-15);
  EXPECT_NEAR(t.At(200.0).curvature, 1.0 / 1200.0, 1e-15);
  EXPECT_NEAR(t.At(200.0).roll, phi, 1e-15);
  EXPECT_EQ(t.At(200.0).roll_rate, 0.0);
  EXPECT_NEAR(t.At(430.0 + 40.0).curvature, 0.5 / 1200.0, 1e-15);
  EXPECT_NEAR(t.end(), 50.0 + 80.0 + 300.0 + 80.0 + 100.0, 1e-9);
  c.right = true;
  EXPECT_NEAR(TrackGeometry::FromCurve(c).At(200.0).curvature, -1.0 / 1200.0, 1e-15);
  EXPECT_NEAR(TrackGeometry::FromCurve(c).At(200.0).roll, -phi, 1e-15);
  c.radius = -5;
  EXPECT_THROW(TrackGeometry::FromCurve(c), std::invalid_argument);
}

TEST(TrackGeometry, InlineGradeRisesOverItsArc) {
  // level for a = 40 m, the grade rising linearly to g = 0.125 over the
  // arc of T = 50 m (radius T / g = 400 m), then constant for 500 m
  SimpleGrade in{.lead_in = 40.0, .transition = 50.0, .grade = 0.125, .length = 500.0};
  const TrackGeometry t = TrackGeometry::FromGrade(in);
  EXPECT_FALSE(t.tangent());
  EXPECT_EQ(t.At(20.0).grade, 0.0);
  EXPECT_NEAR(t.At(65.0).grade, 0.125 * 25.0 / 50.0, 1e-15);
  EXPECT_NEAR(t.At(300.0).grade, 0.125, 1e-15);
  EXPECT_NEAR(t.end(), 590.0, 1e-5);
  // the vertical curvature in the middle of the arc: g / T
  EXPECT_NEAR(t.At(65.0).vertical_curvature, 0.125 / 50.0, 1e-12);
  in.grade = 1.5;
  EXPECT_THROW((void)TrackGeometry::FromGrade(in), std::invalid_argument);
}

TEST(TrackGeometry, FileCantIsTheRailElevationDifference) {
  TrackFileData f;
  f.rail_distance_m = 1.5;
  f.s = {0.0, 10.0};
  f.curvature = {0.0, -1.0 / 500.0};
  f.cant_left = {0.0, 0.12};
  f.cant_right = {0.0, 0.0};
  const TrackGeometry t = TrackGeometry::FromFile(f);
  EXPECT_NEAR(t.At(10.0).roll, std::asin(0.08), 1e-15);
  EXPECT_NEAR(t.At(5.0).curvature, -0.5 / 500.0, 1e-15);
  // beyond the ends: the end values, no rates
  EXPECT_NEAR(t.At(20.0).curvature, -1.0 / 500.0, 1e-15);
  EXPECT_EQ(t.At(20.0).curvature_rate, 0.0);
  EXPECT_THROW(TrackGeometry("bad", {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}), std::invalid_argument);
}

TEST(TrackGeometry, GradeAndVerticalCurveGiveHeightAndPitchExactly) {
  // 40 m of 10 per mille, a hollow of R_v 2000 m (grade rising 1/2000 per
  // metre to +30 per mille over 80 m), then 30 per mille: the height over a
  // frame's tangent is kv dx^2 / 2 inside the vertical curve, the pitch
  // -kv dx (the frame's nose rises), and on a constant grade both are zero
  const TrackGeometry t("hollow", TrackSamples{{0.0, 40.0, 120.0, 300.0},
                                               {0.0, 0.0, 0.0, 0.0},
                                               {0.0, 0.0, 0.0, 0.0},
                                               {},
                                               {-0.01, -0.01, 0.03, 0.03},
                                               {},
                                               {}});
  EXPECT_FALSE(t.tangent());
  const double kv = 0.04 / 80.0;
  EXPECT_DOUBLE_EQ(t.At(20.0).grade, -0.01);
  EXPECT_NEAR(t.At(80.0).grade, 0.01, 1e-15);
  EXPECT_NEAR(t.At(80.0).vertical_curvature, kv, 1e-15);
  EXPECT_EQ(t.At(80.0).vertical_curvature_rate, 0.0);
  // the curvature centred on the samples: half at the curve's ends
  EXPECT_NEAR(t.At(40.0).vertical_curvature, 0.5 * kv, 1e-15);
  for (double dx : {-9.5, 1.28, 9.5}) {
    const FrameOffset o = t.Relative(80.0, 80.0 + dx);
    EXPECT_NEAR(o.vertical, 0.5 * kv * dx * dx, 1e-15) << dx;
    EXPECT_NEAR(o.pitch, -kv * dx, 1e-15) << dx;
    EXPECT_NEAR(o.vertical_rate, 0.0, 1e-15) << dx;
    EXPECT_EQ(o.yaw, 0.0);
    const FrameOffset flat = t.Relative(200.0, 200.0 + dx);
    EXPECT_NEAR(flat.vertical, 0.0, 1e-15);
    EXPECT_NEAR(flat.pitch, 0.0, 1e-15);
  }
  // from the constant grade into the curve: height kv (s_b - 40)^2 / 2
  const FrameOffset entry = t.Relative(35.0, 45.0);
  EXPECT_NEAR(entry.vertical, 0.5 * kv * 25.0, 1e-15);
  EXPECT_NEAR(entry.pitch, -5.0 * kv, 1e-15);
  EXPECT_NEAR(entry.pitch_rate, -kv, 1e-15);
  EXPECT_NEAR(entry.vertical_rate, 5.0 * kv, 1e-15);  // d/ds of kv (s_b - 40)^2 / 2
}

TEST(TrackGeometry, SpecificForceCarriesGravityAlongTheGradeAndVerticalCentripetal) {
  // a body following the frame on a 40 per mille up-grade feels g sin(alpha)
  // backwards, and over a hollow v^2 / R_v more load
  TrackPoint p;
  p.grade = 0.04;
  const double alpha = std::atan(0.04);
  FrameSpecificForce f = SpecificForce(p, 0.0, 0.0, 9.81);
  EXPECT_NEAR(f.x, 9.81 * std::sin(alpha), 1e-14);
  EXPECT_NEAR(f.z, 9.81 * std::cos(alpha), 1e-14);
  p.grade = 0.0;
  p.vertical_curvature = 1.0 / 2000.0;
  f = SpecificForce(p, 40.0, 0.5, 9.81);
  EXPECT_NEAR(f.z, 9.81 + 0.8, 1e-15);
  EXPECT_NEAR(f.x, 0.5, 1e-15);
  EXPECT_EQ(f.y, 0.0);
}

TEST(TrackGeometry, AKinkTurnsTheFrameByItsAngle) {
  // a switch's heading jump of 6 mrad at s = 50 on straight track: frames
  // on either side differ by the angle, the later origin lies 6 mrad times
  // its distance past the kink off the earlier tangent (the pulse is
  // symmetric about the kink), and a frame inside the pulse's 0.5 m sees
  // the peak curvature 2 angle / length
  const double delta = 0.006;
  const TrackGeometry t("switch", TrackSamples{{0.0, 100.0}, {0.0, 0.0}, {0.0, 0.0}, {}, {}, {50.0}, {delta}});
  EXPECT_FALSE(t.tangent());
  const FrameOffset o = t.Relative(45.0, 57.0);
  EXPECT_NEAR(o.yaw, delta, 1e-15);
  EXPECT_NEAR(o.lateral, delta * 7.0, 1e-15);
  EXPECT_NEAR(t.At(50.0).curvature, 2.0 * delta / kKinkLength, 1e-12);
  EXPECT_NEAR(t.At(50.1).curvature_rate, -2.0 * delta / (0.5 * kKinkLength * kKinkLength), 1e-9);
  EXPECT_EQ(t.At(49.0).curvature, 0.0);
  EXPECT_EQ(t.Relative(10.0, 40.0).yaw, 0.0);
  // a track file's kinks act
  TrackFileData f;
  f.s = {0.0, 100.0};
  f.curvature = f.cant_left = f.cant_right = f.widening = f.grade = {0.0, 0.0};
  f.kink_s = {50.0};
  f.kink_angle = {-delta};
  EXPECT_NEAR(TrackGeometry::FromFile(f).Relative(40.0, 60.0).yaw, -delta, 1e-15);
  f.kink_s = {150.0};
  EXPECT_THROW(TrackGeometry::FromFile(f), std::invalid_argument);
}

TEST(TrackGeometry, OffsetsStayExactFarAlongALongTrack) {
  // 20 km of R 600 m: the versine at km 19.5 is dx^2 / (2 R) to a
  // picometre (the integrals from the track's start are kept in long
  // double, whose 1e-19 of int int k = 3e5 m is 3e-14 m; in double it
  // would be 7e-11 m, a finite-difference Jacobian's step 1e-7 m would see
  // 0.1 % noise on the versine's rate)
  const TrackGeometry t("long", {0.0, 20000.0}, {1.0 / 600.0, 1.0 / 600.0}, {0.0, 0.0});
  const FrameOffset o = t.Relative(19500.0, 19509.5);
  EXPECT_NEAR(o.lateral, 9.5 * 9.5 / 1200.0, 1e-12);
  EXPECT_NEAR(o.yaw, 9.5 / 600.0, 1e-14);
}

}  // namespace
}  // namespace flange::runtime
