// The start-force check (§1.1.7.2.2.3): every force element's force at
// t = 0 of a run, so that a wrong preload or geometry is seen before a long
// run, and per suspension stage the summed vertical force beside the weight
// the stage carries (the bodies resting on the stage's elements, everything
// resting on those, and their dead loads).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flange/runtime/vehicle/vehicle.h"

namespace flange::runtime {

struct StartForceRow {
  std::string name, kind, stage, body_a, body_b;     // body "track" for the reference
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N on body b, track axes at the element
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N m (linear elements)
  double static_vertical = 0;                        // the nominal position's vertical force on b (N)
};

struct StartStage {
  std::string name;
  int elements = 0;
  double vertical = 0;         // summed vertical force on the elements' bodies b at t = 0 (N)
  double static_vertical = 0;  // the same at the nominal position
  double weight = 0;           // weight carried: the bodies resting on the stage and their dead loads (N)
};

struct StartForces {
  std::vector<StartForceRow> rows;  // linear elements, bump stops, bipolars, frictions
  std::vector<StartStage> stages;   // in order of first appearance
};

StartForces ForcesAtStart(const VehicleDynamics& v, const std::vector<double>& x0);

}  // namespace flange::runtime
