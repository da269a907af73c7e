// `flange modes`: the linear modes of a scenario's vehicle about its steady
// motion at one speed, or over speeds (root locus) with the linear critical
// speed (docs/commands/stability.md).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace flange::cli {

class ModesCommand {
 public:
  explicit ModesCommand(CLI::App& parent);
  bool parsed() const { return app_->parsed(); }
  int Run();

 private:
  CLI::App* app_{};
  std::string scenario_, hold_ = "longitudinal,spin", speeds_, speeds_kmh_, out_;
  std::vector<std::string> overrides_;
  double speed_ = 0, speed_kmh_ = 0, tolerance_ = 0.1, settle_ = 20.0;
  bool json_ = false, all_ = false, quiet_ = false;
};

}  // namespace flange::cli
