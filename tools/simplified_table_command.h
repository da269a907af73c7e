// `flange simplified-table`: a contact table from the equivalent conicity
// and the contact angle parameter (§1.3.1.1.3.3) instead of profiles.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "flange/contact/simplified_table.h"

namespace flange::cli {

class SimplifiedTableCommand {
 public:
  explicit SimplifiedTableCommand(CLI::App& parent);
  bool parsed() const { return app_->parsed(); }
  int Run();

 private:
  CLI::App* app_{};
  contact::SimplifiedGeometry g_;
  double beta0_deg_ = -1.0, flange_deg_ = 70.0, y_star_mm_ = 6.5, y_r_mm_ = 35.0, z_r_mm_ = -12.0;
  std::string out_;
  bool json_{false};
};

}  // namespace flange::cli
