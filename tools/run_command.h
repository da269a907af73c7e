// `flange run`: the same as flange-run (a scenario on prebuilt tables).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace flange::cli {

class RunCommand {
 public:
  explicit RunCommand(CLI::App& parent);
  bool parsed() const { return app_->parsed(); }
  int Run();

 private:
  CLI::App* app_{};
  std::string scenario_, out_, check_;
  std::vector<std::string> sets_;
  bool quiet_ = false;
};

}  // namespace flange::cli
