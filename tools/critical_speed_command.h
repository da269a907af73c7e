// `flange critical-speed`: the nonlinear critical speed by slow decrease
// of speed (§1.7.1) or by multivariant runs (§1.7.2), with the manual's
// short lateral and long vertical excitation (docs/commands/stability.md).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace flange::cli {

class CriticalSpeedCommand {
 public:
  explicit CriticalSpeedCommand(CLI::App& parent);
  bool parsed() const { return app_->parsed(); }
  int Run();

 private:
  CLI::App* app_{};
  std::string scenario_, method_ = "multivariant", speeds_, speeds_kmh_, irregularities_, out_, csv_;
  std::vector<std::string> overrides_;
  double from_ = 0, to_ = 0, deceleration_ = 0.15, window_ = 2.0, dwell_ = 10.0;
  double duration_ = 10.0, last_ = 3.0, threshold_mm_ = 0.5;
  double kick_mm_ = 8.0, kick_length_ = 10.0, kick_at_ = 5.0, vertical_mm_ = 1.0, vertical_length_ = 20.0;
  int jobs_ = 0;
  bool linear_ = false, quiet_ = false, json_ = false;
};

}  // namespace flange::cli
