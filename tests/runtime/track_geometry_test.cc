// Tests for runtime/track_geometry: the ideal track under the vehicle and
// the relations between the track frames at two arc lengths.
#include "flange/runtime/track_geometry.h"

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

}  // namespace
}  // namespace flange::runtime
