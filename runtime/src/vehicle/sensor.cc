#include "flange/runtime/vehicle/sensor.h"

#include <Eigen/Geometry>

namespace flange::runtime {

SensorReading ReadSensor(const BodyMotion& b, const Eigen::Vector3d& r, const FrameMotion& f) {
  SensorReading s;
  s.displacement = b.d + b.theta.cross(r);
  // rigid-body point acceleration: a + alpha x r + omega x (omega x r)
  s.acceleration = b.a + b.alpha.cross(r) + b.omega.cross(b.omega.cross(r));
  // specific force in the track frame: the frame's own acceleration minus
  // gravity, resolved on the track's axes, plus the point's relative one
  const FrameSpecificForce frame = SpecificForce(f.track, f.speed, f.acceleration, f.gravity);
  const Eigen::Vector3d specific = s.acceleration + Eigen::Vector3d(frame.x, frame.y, frame.z);
  // to the body's axes: R^T f = f - theta x f (first order)
  s.accelerometer = specific - b.theta.cross(specific) - Eigen::Vector3d(0.0, 0.0, f.gravity);
  return s;
}

}  // namespace flange::runtime
