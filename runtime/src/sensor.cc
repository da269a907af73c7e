#include "flange/runtime/sensor.h"

#include <cmath>

#include <Eigen/Geometry>

namespace flange::runtime {

SensorReading ReadSensor(const BodyMotion& b, const Eigen::Vector3d& r, const FrameMotion& f) {
  SensorReading s;
  s.displacement = b.d + b.theta.cross(r);
  // rigid-body point acceleration: a + alpha x r + omega x (omega x r)
  s.acceleration = b.a + b.alpha.cross(r) + b.omega.cross(b.omega.cross(r));
  // specific force in the canted track frame: the frame's own acceleration
  // (along the track, and v^2 kappa toward the curve's centre in the
  // horizontal) minus gravity, both resolved on the track's axes
  const double c = std::cos(f.cant), sn = std::sin(f.cant), centripetal = f.speed * f.speed * f.curvature;
  const Eigen::Vector3d specific = s.acceleration + Eigen::Vector3d(f.acceleration, centripetal * c + f.gravity * sn,
                                                                    -centripetal * sn + f.gravity * c);
  // to the body's axes: R^T f = f - theta x f (first order)
  s.accelerometer = specific - b.theta.cross(specific) - Eigen::Vector3d(0.0, 0.0, f.gravity);
  return s;
}

}  // namespace flange::runtime
