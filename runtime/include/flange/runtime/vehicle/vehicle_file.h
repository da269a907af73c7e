// Vehicle files (TOML): named parameters with expressions, bodies, linear
// elements and bump stops (docs/commands/run.md, runtime/vehicles/).
//
//   name = "..."; source = "..."
//   [parameters]  name = number or "expression" (may use other parameters)
//   [[body]]      name, mass, inertia = [Ixx, Iyy, Izz], position = [x, y, z], wheelset
//   [[element]]   name, a, b (body names; a = "track" for the reference),
//                 point = [x, y, z], stiffness, damping, rotational (3 each)
//   [[bump_stop]] name, a, b, point, axis ("x" | "y" | "z"), clearance,
//                 displacement = [...], force = [...]
//   [[bipolar]]   name, a, b, point_a, point_b; stiffness (N/m) or extension = [...]
//                 with extension_force = [...]; damping (N s/m) or rate = [...] with
//                 rate_force = [...]; preload (tension at the nominal length, N)
//   [[friction]]  name, a, b, point, axis, force (N), velocity (regularisation, m/s)
// Every number may be an expression string. Overrides replace parameters
// by name before anything is evaluated.
#pragma once
#include <filesystem>
#include <map>
#include <string>

#include "flange/runtime/vehicle/vehicle_model.h"

namespace flange::runtime {

// Throws InputError naming the file, line and key (unknown keys and
// parameters, expressions that do not evaluate, negative masses, unknown
// bodies). Preloads are computed.
VehicleModel ReadVehicleFile(const std::filesystem::path& file,
                             const std::map<std::string, std::string>& overrides = {});
// The same from a vehicle file's text; `name` stands for the file in messages.
VehicleModel ReadVehicleText(const std::string& name, const std::string& text,
                             const std::map<std::string, std::string>& overrides = {});

}  // namespace flange::runtime
