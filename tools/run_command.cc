#include "run_command.h"

#include <cstdio>
#include <stdexcept>

#include "cli_common.h"
#include "flange/formats/results_check.h"
#include "flange/runtime/scenario.h"

namespace flange::cli {

RunCommand::RunCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("run", "simulate a scenario on prebuilt contact tables (same as flange-run)");
  app_->footer("Example: flange run runtime/scenarios/wheelset_tangent.toml --set contact.table=s1002_60e1.h5 -o results.h5");
  app_->add_option("scenario", scenario_, "scenario file (TOML, see docs/commands/run.md)");
  app_->add_option("-o,--out", out_, "results HDF5 file");
  app_->add_option("--set", sets_, "override section.key=value, e.g. run.speed=5");
  app_->add_flag("-q,--quiet", quiet_, "no progress on stderr");
  app_->add_option("--check", check_, "check a results file's schema (units, descriptions, finite values) instead of running");
}

int RunCommand::Run() {
  if (!check_.empty()) {
    const ResultsCheck r = CheckResultsFile(check_);
    std::fputs(FormatResultsCheck(check_, r).c_str(), r.ok() ? stdout : stderr);
    return r.ok() ? kExitOk : 1;
  }
  if (scenario_.empty() || out_.empty()) throw std::invalid_argument("a scenario file and -o results.h5 are required (see --help)");
  const runtime::Scenario s = runtime::ReadScenario(scenario_, sets_);
  const runtime::RunSummary r = runtime::RunScenario(s, out_, quiet_ ? runtime::ProgressFunction{} : runtime::TerminalProgress());
  std::fputs(flange::runtime::FormatRunSummary(scenario_, r, out_).c_str(), stdout);
  return r.ok ? kExitOk : 1;
}

}  // namespace flange::cli
