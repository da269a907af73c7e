// Sensor points (§1.1.2, §1.4.3.1): a point fixed in a body, whose motion
// the results give as engineers measure it: displacement and acceleration
// relative to the track frame, and what a three-axis accelerometer there
// reads along the body's own axes (specific force, the 1 g it reads at
// rest subtracted, so a level body at rest reads zero). Small body angles
// as in the rest of the model (R = I + [theta]x).
#pragma once
#include <string>

#include <Eigen/Core>

#include "flange/runtime/track/track_geometry.h"

namespace flange::runtime {

struct SensorDef {
  std::string name;
  int body = 0;
  Eigen::Vector3d point{0, 0, 0};  // in the vehicle frame: x ahead, y left, z above rail top (m)
};

// A body's motion relative to its track frame: displacement, angles
// (roll, pitch, yaw), their rates and accelerations (SI).
struct BodyMotion {
  Eigen::Vector3d d{0, 0, 0}, theta{0, 0, 0}, v{0, 0, 0}, omega{0, 0, 0}, a{0, 0, 0}, alpha{0, 0, 0};
};

// The track frame at the sensor: speed (m/s), its acceleration along the
// track (m/s^2), gravity (m/s^2) and the track there (curvature, cant,
// grade, vertical curvature).
struct FrameMotion {
  double speed = 0, acceleration = 0, gravity = 9.81;
  TrackPoint track;
};

struct SensorReading {
  Eigen::Vector3d displacement{0, 0, 0};   // relative to the track frame (m)
  Eigen::Vector3d acceleration{0, 0, 0};   // relative to the track frame (m/s^2)
  Eigen::Vector3d accelerometer{0, 0, 0};  // body axes, specific force minus (0, 0, g) (m/s^2)
};

// r: the point relative to the body's centre of gravity (m, body axes).
SensorReading ReadSensor(const BodyMotion& b, const Eigen::Vector3d& r, const FrameMotion& f);

}  // namespace flange::runtime
