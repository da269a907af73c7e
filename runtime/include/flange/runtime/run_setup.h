// The run pipeline's second step: from a read scenario to everything a run
// needs, checked before it starts: the contact table, the vehicle model (a
// single wheelset is a one-body vehicle like any other), the track with its
// irregularities, stiffness and friction along it, the initial state and
// the solver options.
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "flange/runtime/contact_table.h"
#include "flange/runtime/integrator.h"
#include "flange/runtime/scenario.h"
#include "flange/runtime/vehicle.h"
#include "flange/runtime/wheel_variables.h"

namespace flange::runtime {

// The vehicle a scenario runs: the built-in one, a vehicle file's, or the
// one-body wheelset (its centre at the table's r0, its axle load a dead
// load at the centre); with the scenario's profiles, wheel forms, couplers,
// speed controller and contact settings. Throws InputError.
VehicleModel BuildVehicleModel(const Scenario& s, const ContactTable& table);

// The track, irregularities, rail stiffness and friction of the scenario,
// checked to cover the run of `model`. Throws InputError.
TrackInput LoadTrack(const Scenario& s, const VehicleModel& model);

// Everything set up. The table and the dynamics live on the heap: the
// dynamics refer to the table and the solver options to the dynamics, so a
// RunSetup may move.
struct RunSetup {
  std::unique_ptr<ContactTable> table;
  std::unique_ptr<VehicleDynamics> dynamics;
  std::vector<double> x0;  // initial state
  IntegratorOptions solver;
  std::array<DerailmentLimits, 2> limits;  // [left, right]
};
RunSetup SetUpRun(const Scenario& s);

}  // namespace flange::runtime
