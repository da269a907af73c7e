// One contact's creep forces swept over one of its inputs (flange creep
// --sweep): at each value the case with that value set, every model's
// forces, the Hertz patch and Kalker's coefficients, as the creep-curves
// file holds them (formats/creep_curves_file.h).
#pragma once
#include <string>
#include <vector>

#include "flange/formats/creep_curves_file.h"
#include "flange/runtime/contact/creep_case.h"

namespace flange::runtime {

// swept: xi_x, xi_y, phi (1/m), load (N) or friction (CreepSweepNames);
// source: how the patch was given (kept in the result). Throws
// std::invalid_argument for another name, and as EvaluateCreep for a point
// it cannot evaluate. The settings' numbers go into the result's numbers.
CreepCurvesData SweepCreep(const CreepCase& base, const std::vector<CreepModel>& models, const CreepSettings& settings,
                           const std::string& swept, const std::vector<double>& values, const std::string& source);

}  // namespace flange::runtime
