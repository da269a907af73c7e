// Wheelset/track set-up options shared by `flange pair`, `flange conicity`
// and `flange contact-table` (§1.2.1.1, §1.3.1.1.2).
#pragma once
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "flange/contact/setup.h"

namespace flange::cli {

// A profile argument: a file (.prf or any importable format) or the name of
// a standard profile (s1002, 60e1, ...).
std::shared_ptr<const Profile> LoadProfileArg(const std::string& arg, ProfileKind kind);

class ContactOptions {
 public:
  // Adds the options to `app`. require_wheel: --wheel/--left-wheel/... needed.
  void Add(CLI::App* app, bool wheels_positional_ok = false);
  bool HasProfiles() const { return !wheel_.empty() || !left_wheel_.empty() || !right_wheel_.empty(); }
  // Builds the set-up; wheel_override replaces both wheels (fleet use),
  // rail_override both rails (a profile argument: a file or standard name).
  contact::WheelsetSetup Setup(std::shared_ptr<const Profile> wheel_override = nullptr,
                               const std::string& rail_override = "") const;
  contact::ContactCriteria Criteria() const;
  // One line describing the set-up for summaries.
  std::string Describe(const contact::WheelsetSetup& s) const;
  const std::string& rail() const { return rail_; }

 private:
  std::string wheel_, rail_ = "60e1", left_wheel_, right_wheel_, left_rail_, right_rail_;
  std::string inclination_ = "1:40";
  double r0_m_ = 0.46;
  double gauge_mm_ = 1435.0, back_to_back_mm_ = 1360.0, tape_offset_mm_ = 70.0;
  double scr_scw_mm_ = 0.0;
  bool scr_scw_given_ = false;
  double running_circles_mm_ = 0.0;
  double eta_y_mm_ = contact::ContactCriteria{}.eta_y_mm;
  double eta_n_ = contact::ContactCriteria{}.eta_n;
  CLI::Option* scr_scw_opt_ = nullptr;
};

}  // namespace flange::cli
