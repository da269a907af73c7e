// `flange creep`: one wheel-rail contact on its own: the Hertz patch, Kalker's
// coefficients and the creep forces of each creep model, at one point or
// swept over a creepage, the spin, the load or the friction
// (docs/commands/creep.md).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "flange/runtime/contact/creep_case.h"

namespace flange::cli {

// "from:to:count" of a sweep, count >= 2.
struct SweepSpec {
  std::string name;  // xi_x, xi_y, phi, load, friction
  std::vector<double> values;
};
SweepSpec ParseSweep(const std::string& text);

class CreepCommand {
 public:
  explicit CreepCommand(CLI::App& parent);
  bool parsed() const { return app_->parsed(); }
  int Run();

 private:
  runtime::CreepCase Case(std::string* source) const;
  runtime::CreepSettings Settings() const;
  int RunPoint(const runtime::CreepCase& base, const std::vector<runtime::CreepModel>& models,
               const runtime::CreepSettings& settings, const std::string& source) const;
  int RunSweep(const runtime::CreepCase& base, const std::vector<runtime::CreepModel>& models,
               const runtime::CreepSettings& settings, const std::string& source) const;
  CLI::App* app_{};
  std::vector<double> curvatures_, semi_axes_;
  double wheel_radius_ = 0, wheel_profile_radius_ = 0, rail_radius_ = 0;
  std::string table_, side_ = "left", slot_ = "tread";
  double dy_ = 0, dalpha_ = 0;
  double load_ = 0, approach_ = 0, wheel_load_ = 0;
  double young_ = 0, shear_ = 0, poisson_ = 0.28;
  double friction_ = 0.3, xi_x_ = 0, xi_y_ = 0, spin_ = 0, speed_ = 20.0;
  int strips_ = 10, elements_ = 20;
  double polach_ka_ = 1.0, polach_ks_ = 1.0, mueller_m_ = 3.0;
  bool no_polach_spin_ = false, json_ = false;
  std::string models_ = "kalker,fastsim,polach,mueller,minov", sweep_, csv_, out_;
};

}  // namespace flange::cli
