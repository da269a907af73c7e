// A train run's in-train forces as the [[coupler]] force files a run of one
// of its vehicles reads (§1.4.2.6.2: two columns, time and force, in the
// body's axes), so that a long train's forces replay on one detailed
// vehicle. Internal to the runtime (run_scenario.cc).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "flange/runtime/run/scenario.h"
#include "flange/runtime/vehicle/vehicle.h"

namespace flange::runtime {

class InTrainForces {
 public:
  explicit InTrainForces(const VehicleDynamics& v) : v_(v) {}
  // every coupling's force on its two bodies at (t, x), kept at full precision
  void Record(double t, const double* x);
  // Into `folder` (made when missing), each written beside and renamed:
  // per coupling and side, <vehicle>_<coupling>_f{x,y,z}.txt, and per vehicle
  // <vehicle>_couplers.toml with the [[coupler]] tables that apply them to
  // that vehicle run alone (its body names and points in its own frame, the
  // files named relative to the folder).
  void Write(const std::filesystem::path& folder) const;

 private:
  const VehicleDynamics& v_;
  ElementStates states_;
  std::vector<double> time_;
  std::vector<std::vector<Eigen::Vector3d>> on_a_, on_b_;  // per coupling, per record (body axes, N)
};

}  // namespace flange::runtime
