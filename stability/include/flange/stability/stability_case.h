// A scenario prepared for stability studies: its contact tables, vehicle
// model and ideal track read once, and the run conditions at any speed. The scenario's irregularities are left out (the
// linear analysis is about the ideal track; the nonlinear methods bring their own excitation). Immutable once made: the
// dynamics of several speeds may run on it from several threads.
#pragma once
#include <memory>

#include "flange/runtime/contact/contact_table.h"
#include "flange/runtime/run/run_setup.h"
#include "flange/runtime/run/scenario.h"
#include "flange/runtime/track/rail_irregularities.h"
#include "flange/runtime/vehicle/vehicle.h"

namespace flange::stability {

class StabilityCase {
 public:
  // length: the longest distance (m) any run of the study travels, for the
  // track's coverage check. Throws InputError (as SetUpRun).
  StabilityCase(runtime::Scenario s, double length);
  // The scenario's vehicle, read once.
  const runtime::VehicleModel& model() const { return model_; }
  // The conditions at constant `speed` (m/s) in `mode` (kNeutral or
  // kController), with the scenario's contact settings, couplers and wheel
  // forms.
  runtime::RunConditions Conditions(double speed, runtime::SpeedMode mode) const;
  // The model's dynamics under `conditions` on the case's track with
  // `irregularities`.
  std::unique_ptr<runtime::VehicleDynamics> Dynamics(runtime::RunConditions conditions,
                                                     runtime::RailIrregularities irregularities = {}) const;
  const runtime::Scenario& scenario() const { return s_; }
  // the scenario's table (contact.table)
  const runtime::ContactTable& table() const { return tables_->common(); }

 private:
  runtime::Scenario s_;
  std::unique_ptr<runtime::WheelsetTables> tables_;
  runtime::VehicleModel model_;
  runtime::TrackInput track_;
};

}  // namespace flange::stability
