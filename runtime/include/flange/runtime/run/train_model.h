// A train as one model (§1.4.2.2.5, §1.4.2.6): the vehicles of a
// scenario's [[train]] in order from the front, each from its own vehicle
// file (the same file may come several times), set behind one another by
// their spacings and joined by the [[coupling]]s' buffers and draw gear.
// The runtime runs it as any vehicle; TrainMember (vehicle_model.h) keeps
// which bodies are whose.
#pragma once
#include <filesystem>
#include <vector>

#include "flange/runtime/run/scenario.h"
#include "flange/runtime/vehicle/vehicle_model.h"

namespace flange::runtime {

// Each [[train]] vehicle's model, read and checked. Throws InputError.
std::vector<VehicleModel> TrainVehicles(const Scenario& s);

// The train's model: each vehicle's bodies named "<vehicle>.<body>" and
// moved back by its offset (minus the spacings so far) with its elements,
// loads and sensors, their preloads as in the vehicle alone; the
// couplings between them (their pivots in the train's frame; tightened to
// their preload). Throws InputError naming the scenario's key.
VehicleModel ComposeTrain(const Scenario& s, const std::vector<VehicleModel>& vehicles);

// One entry per wheelset of the train from the front: its vehicle's table
// (empty: contact.table), for WheelsetTables.
std::vector<std::filesystem::path> TrainWheelsetTables(const Scenario& s);

}  // namespace flange::runtime
