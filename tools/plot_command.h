// `flange plot`: report figures of results, tracks and irregularities
// (PNG, SVG or PDF by the output's extension; docs/commands/plot.md).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "flange/renders/figures.h"

namespace flange::cli {

// `flange report`: a folder with the standard figures of a results file and
// an index page (Markdown) with the run's key numbers.
class ReportCommand {
 public:
  explicit ReportCommand(CLI::App& parent);
  bool parsed() const { return app_->parsed(); }
  int Run();

 private:
  CLI::App* app_{};
  std::string file_, out_, table_;
  bool json_{false};
};

class PlotCommand {
 public:
  explicit PlotCommand(CLI::App& parent);
  bool parsed() const { return app_->parsed(); }
  int Run();

 private:
  CLI::App* app_{};
  CLI::App* results_{};
  CLI::App* track_{};
  CLI::App* irregularities_{};
  CLI::App* derailment_{};
  CLI::App* contact_{};
  CLI::App* patch_{};
  CLI::App* creep_{};
  CLI::App* comfort_{};
  CLI::App* modes_{};
  CLI::App* critical_{};
  CLI::App* scan_{};
  CLI::App* profile_{};
  CLI::App* pair_{};
  CLI::App* gangway_{};
  renders::FigureJob job_;
  bool json_{false};
};

}  // namespace flange::cli
