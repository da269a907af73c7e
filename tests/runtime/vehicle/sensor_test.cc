// Tests for runtime/sensor: rigid-body point kinematics and the
// accelerometer's specific force in closed forms.
#include "flange/runtime/vehicle/sensor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange::runtime {
namespace {

TEST(Sensor, PointOnAYawingBodyHasTangentialAndCentripetalAcceleration) {
  // yaw rate w and yaw acceleration alpha, the point L ahead of the CG:
  // a = (-w^2 L, alpha L, 0) exactly; displacement yaw x r = (0, yaw L, 0)
  BodyMotion b;
  b.theta = {0.0, 0.0, 0.01};
  b.omega = {0.0, 0.0, 0.3};
  b.alpha = {0.0, 0.0, 2.0};
  const SensorReading r = ReadSensor(b, {9.5, 0.0, 0.0}, FrameMotion{});
  EXPECT_NEAR(r.acceleration.x(), -0.09 * 9.5, 1e-12);
  EXPECT_NEAR(r.acceleration.y(), 2.0 * 9.5, 1e-12);
  EXPECT_NEAR(r.acceleration.z(), 0.0, 1e-12);
  EXPECT_NEAR(r.displacement.y(), 0.095, 1e-12);
  // at the CG the sensor is the body itself
  b.a = {0.1, -0.2, 0.3};
  const SensorReading c = ReadSensor(b, Eigen::Vector3d::Zero(), FrameMotion{});
  EXPECT_NEAR((c.acceleration - b.a).norm(), 0.0, 1e-15);
}

TEST(Sensor, LevelBodyAtRestOnCantReadsNothingAndBalanceSpeedCancelsTheLateral) {
  // at rest on a 100 mm cant (phi = 0.0667) with the body rolled back to
  // level: the reading is zero to the neglected order, g phi^3/3 and g phi^2/2
  const double phi = 0.1 / 1.5, g = 9.81;
  BodyMotion b;
  b.theta = {-phi, 0.0, 0.0};
  FrameMotion f;
  f.track.roll = phi;
  const SensorReading rest = ReadSensor(b, {0.0, 0.0, 1.0}, f);
  EXPECT_NEAR(rest.accelerometer.y(), 0.0, g * phi * phi * phi);
  EXPECT_NEAR(rest.accelerometer.z(), 0.0, g * phi * phi);
  // a left curve of R 600 m canted for it (right rail up, phi < 0) at its
  // balance speed v^2 = g tan|phi| R: no lateral reading in the track
  // plane, and the vertical g (1/cos phi - 1) exactly
  f.track.roll = -phi;
  f.track.curvature = 1.0 / 600.0;
  f.speed = std::sqrt(g * std::tan(phi) * 600.0);
  const SensorReading balanced = ReadSensor(BodyMotion{}, {0.0, 0.0, 1.0}, f);
  EXPECT_NEAR(balanced.accelerometer.y(), 0.0, 1e-12);
  EXPECT_NEAR(balanced.accelerometer.z(), g * (1.0 / std::cos(phi) - 1.0), 1e-12);
  // 20 % faster: the uncompensated part (1.44 - 1) g sin phi... along the track plane
  f.speed *= 1.2;
  const SensorReading fast = ReadSensor(BodyMotion{}, {0.0, 0.0, 1.0}, f);
  EXPECT_NEAR(fast.accelerometer.y(), f.speed * f.speed / 600.0 * std::cos(phi) - g * std::sin(phi), 1e-12);
  EXPECT_NEAR(fast.accelerometer.y(), 0.44 * g * std::sin(phi), 1e-9);
  // braking at 1 m/s^2 reads along x
  f.acceleration = -1.0;
  EXPECT_NEAR(ReadSensor(BodyMotion{}, {0.0, 0.0, 0.0}, f).accelerometer.x(), -1.0, 1e-12);
}

TEST(Sensor, GradeAndVerticalCurveReadAsGravityAlongAndCentripetalNormal) {
  // at rest on a 40 per mille up-grade, pitched with the frame: the
  // accelerometer reads g sin(atan 0.04) ahead and g (cos - 1) vertically
  const double g = 9.81, alpha = std::atan(0.04);
  FrameMotion f;
  f.track.grade = 0.04;
  const SensorReading rest = ReadSensor(BodyMotion{}, {0.0, 0.0, 1.0}, f);
  EXPECT_NEAR(rest.accelerometer.x(), g * std::sin(alpha), 1e-12);
  EXPECT_NEAR(rest.accelerometer.z(), g * (std::cos(alpha) - 1.0), 1e-12);
  // through the bottom of a hollow of R 2000 m at 40 m/s: v^2 / R upward
  f.track.grade = 0.0;
  f.track.vertical_curvature = 1.0 / 2000.0;
  f.speed = 40.0;
  EXPECT_NEAR(ReadSensor(BodyMotion{}, {0.0, 0.0, 1.0}, f).accelerometer.z(), 1600.0 / 2000.0, 1e-12);
}

}  // namespace
}  // namespace flange::runtime
