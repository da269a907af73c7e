// A train's part of setting up a run (run_setup.h): its model checked
// against its wheelsets' tables, and its vehicles' own starting speeds.
#pragma once
#include <vector>

#include "flange/runtime/run/scenario.h"
#include "flange/runtime/run/wheelset_tables.h"
#include "flange/runtime/vehicle/vehicle.h"

namespace flange::runtime {

// The train of s on its tables (BuildVehicleModel's part for a train): each
// vehicle checked against its wheelsets' table (profiles, centre heights),
// the tables against the rails, then composed. Throws InputError.
VehicleModel BuildTrainModel(const Scenario& s, const WheelsetTables& tables);

// Each vehicle given its own train.speed started at it in x: every body's x
// rate and every wheelset's spin beyond v / r0 raised by the difference to
// run.speed. Throws InputError for a speed in a run at rest.
void SetTrainSpeeds(const Scenario& s, const VehicleDynamics& v, std::vector<double>* x);

}  // namespace flange::runtime
