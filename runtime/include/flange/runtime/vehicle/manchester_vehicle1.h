// Manchester benchmark Vehicle 1 built in C++ (the same vehicle as
// runtime/vehicles/manchester_vehicle1.toml).
#pragma once
#include "flange/runtime/vehicle/vehicle_model.h"

namespace flange::runtime {

// Manchester benchmark Vehicle 1 (Iwnicki 1998, as transcribed in the
// project's reference data): car body, two bogies, four wheelsets, primary
// and secondary suspension, anti-roll bars, yaw stiffness and lateral bump
// stops. Preloads computed.
VehicleModel ManchesterVehicle1();

}  // namespace flange::runtime
