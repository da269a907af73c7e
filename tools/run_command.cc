#include "run_command.h"

namespace flange::cli {

RunCommand::RunCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("run", "simulate a scenario on prebuilt contact tables (same as flange-run)");
  runtime::AddRunOptions(*app_, &options_);
}

}  // namespace flange::cli
