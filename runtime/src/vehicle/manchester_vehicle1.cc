#include "flange/runtime/vehicle/manchester_vehicle1.h"

#include "flange/runtime/vehicle/vehicle_file.h"
#include "manchester_vehicle1_text.h"

namespace flange::runtime {

VehicleModel ManchesterVehicle1() {
  // the shipped vehicle file itself (runtime/vehicles/manchester_vehicle1.toml,
  // compiled in by CMake): Iwnicki (ed.), "Manchester Benchmarks for Rail
  // Vehicle Simulation", VSD 30 (1998) 295-313, per
  // runtime/vehicles/sources/manchester-vehicle1.md
  return ReadVehicleText("manchester_vehicle1.toml (built in)", kManchesterVehicle1Toml);
}

}  // namespace flange::runtime
