// flange-run: time-domain simulation of a scenario on prebuilt tables.
#include <CLI/CLI.hpp>
#include <iostream>

#include "flange/formats/error.h"
#include "parse_error.h"
#include "run_app.h"

int main(int argc, char** argv) {
  CLI::App app{"flange-run: simulate a rail vehicle scenario (TOML) on prebuilt contact tables"};
  app.set_version_flag("--version", std::string("flange-run ") + FLANGE_VERSION);
  flange::runtime::RunOptions options;
  flange::runtime::AddRunOptions(app, &options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << flange::cli::ParseErrorLine("flange-run", app, e, std::vector<std::string>(argv + 1, argv + argc))
              << "\n";
    return 2;
  }
  try {
    return flange::runtime::RunFromCommandLine(options);
  } catch (const flange::InputError& e) {
    std::cerr << "flange-run: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "flange-run: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "flange-run: internal error: " << e.what() << "\n";
    return 3;
  }
}
