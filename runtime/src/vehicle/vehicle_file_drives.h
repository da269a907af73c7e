// The drives' sections of a vehicle file: [[joint]], [[gear]] and [[rack]]
// (§1.1.7.1, §1.5.3) read into the model. Internal to the runtime
// (vehicle_file.cc).
#pragma once
#include <vector>

#include "flange/formats/toml_input.h"
#include "flange/runtime/vehicle/vehicle_model.h"
#include "vehicle_file_values.h"

namespace flange::runtime::vehicle_file {

void ReadJoints(std::vector<toml_input::Table> sections, Values& c, VehicleModel* m);
void ReadGears(std::vector<toml_input::Table> sections, Values& c, VehicleModel* m);
void ReadRacks(std::vector<toml_input::Table> sections, Values& c, VehicleModel* m);

}  // namespace flange::runtime::vehicle_file
