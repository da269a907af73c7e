// Manchester benchmark Vehicle 1, built in: the shipped
// runtime/vehicles/manchester_vehicle1.toml compiled into the runtime and
// read as any vehicle file, so the two cannot drift.
#pragma once
#include "flange/runtime/vehicle/vehicle_model.h"

namespace flange::runtime {

// Manchester benchmark Vehicle 1 (Iwnicki 1998, as transcribed in
// runtime/vehicles/sources/): car body, two bogies, four wheelsets, primary
// and secondary suspension, anti-roll bars, yaw stiffness, lateral bump
// stops and three ride-comfort sensors. Preloads computed.
VehicleModel ManchesterVehicle1();

}  // namespace flange::runtime
