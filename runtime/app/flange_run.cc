// flange-run: time-domain simulation of a scenario on prebuilt tables.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "flange/formats/error.h"
#include "flange/formats/results_check.h"
#include "flange/runtime/scenario.h"

int main(int argc, char** argv) {
  CLI::App app{"flange-run: simulate a rail vehicle scenario (TOML) on prebuilt contact tables"};
  app.set_version_flag("--version", std::string("flange-run ") + FLANGE_VERSION);
  std::string scenario, out, check;
  std::vector<std::string> sets;
  bool quiet = false;
  app.add_option("scenario", scenario, "scenario file (TOML, see docs/commands/run.md)");
  app.add_option("-o,--out", out, "results HDF5 file");
  app.add_option("--set", sets, "override section.key=value, e.g. run.speed=5");
  app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  app.add_option("--check", check, "check a results file's schema (units, descriptions, finite values) instead of running");
  app.footer("Examples:\n  flange-run scenario.toml -o results.h5 --set run.speed_kmh=160\n  flange-run --check results.h5");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "flange-run: " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    if (!check.empty()) {
      const flange::ResultsCheck r = flange::CheckResultsFile(check);
      std::fputs(flange::FormatResultsCheck(check, r).c_str(), r.ok() ? stdout : stderr);
      return r.ok() ? 0 : 1;
    }
    if (scenario.empty() || out.empty()) {
      std::cerr << "flange-run: a scenario file and -o results.h5 are required (see --help)\n";
      return 2;
    }
    const flange::runtime::Scenario s = flange::runtime::ReadScenario(scenario, sets);
    const flange::runtime::RunSummary r = flange::runtime::RunScenario(
        s, out, quiet ? flange::runtime::ProgressFunction{} : flange::runtime::TerminalProgress());
    std::fputs(flange::runtime::FormatRunSummary(scenario, r, out).c_str(), stdout);
    return r.ok ? 0 : 1;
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
