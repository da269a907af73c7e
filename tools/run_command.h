// `flange run`: the same as flange-run (a scenario on prebuilt tables).
#pragma once
#include <CLI/CLI.hpp>

#include "run_app.h"

namespace flange::cli {

class RunCommand {
 public:
  explicit RunCommand(CLI::App& parent);
  bool parsed() const { return app_->parsed(); }
  int Run() { return runtime::RunFromCommandLine(options_); }

 private:
  CLI::App* app_{};
  runtime::RunOptions options_;
};

}  // namespace flange::cli
