// `flange render`: off-screen 3D snapshots of a run (OSMesa), one time or
// a sequence of frames (docs/commands/render.md).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace flange::cli {

class RenderCommand {
 public:
  explicit RenderCommand(CLI::App& parent);
  bool parsed() const { return app_->parsed(); }
  int Run();

 private:
  void AddCommon(CLI::App* a);  // the options snapshot and sequence share
  CLI::App* app_{};
  CLI::App* snapshot_{};
  CLI::App* sequence_{};
  CLI::App* mode_{};
  int mode_number_ = 0, frames_ = 24;
  double mode_speed_ = -1.0, amplitude_ = 0.03;
  int RunMode();
  std::string file_, out_, camera_ = "side", table_, focus_;
  std::vector<double> eye_, target_;
  double time_ = 0.0, from_ = 0.0, to_ = -1.0, step_ = 0.1;
  double force_scale_ = 0.0, exaggerate_ = 1.0;
  int width_ = 1920, height_ = 1080, antialias_ = 1;
  bool no_overlay_ = false, forces_ = false, json_ = false;
};

}  // namespace flange::cli
