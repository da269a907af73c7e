// A test model for single force elements: a wheelset at rest (every model
// has one) and a free block body beside it, to which the tests add the
// elements under test and the loads on the block.
#pragma once
#include <Eigen/Core>

#include "flange/runtime/vehicle/vehicle_model.h"

namespace flange::testing {

inline constexpr int kBlock = 1;  // the block's body index

// the block of `mass` (kg) with its CG at (5, 0, 1) m (run it at rest:
// runtime::RunConditions::AtSpeed(0.0))
inline runtime::VehicleModel WheelsetAndBlock(double mass) {
  runtime::VehicleModel m;
  m.name = "block";
  runtime::BodyDef w;
  w.name = "wheelset";
  w.mass = 1813.0;
  w.ixx = w.izz = 1120.0;
  w.iyy = 112.0;
  w.position = Eigen::Vector3d(0.0, 0.0, 0.46);
  w.wheelset = true;
  runtime::BodyDef b;
  b.name = "block";
  b.mass = mass;
  b.ixx = b.iyy = b.izz = 100.0;
  b.position = Eigen::Vector3d(5.0, 0.0, 1.0);
  m.bodies = {w, b};
  return m;
}

}  // namespace flange::testing
