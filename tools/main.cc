// flange — railway vehicle dynamics toolkit, preparation tools front door.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli_common.h"
#include "comfort_command.h"
#include "conicity_command.h"
#include "contact_table_command.h"
#include "creep_command.h"
#include "critical_speed_command.h"
#include "irregularities_command.h"
#include "modes_command.h"
#include "pair_command.h"
#include "parse_error.h"
#include "plot_command.h"
#include "profile_command.h"
#include "render_command.h"
#include "run_command.h"
#include "simplified_table_command.h"
#include "stats_command.h"
#include "track_command.h"

namespace {

// `flange scan ...` is flange-scan beside this binary (the scan tool alone
// links MPI): the process becomes it, keeping the environment mpirun set.
int HandOverToScan(int argc, char** argv) {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  const std::filesystem::path scan =
      n > 0 ? std::filesystem::path(std::string(buf, static_cast<std::size_t>(n))).parent_path() / "flange-scan"
            : std::filesystem::path("flange-scan");
  std::vector<char*> args = {const_cast<char*>(scan.c_str())};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(scan.c_str(), args.data());
  std::cerr << "flange: scan: cannot start " << scan.string() << ": " << std::strerror(errno)
            << " (flange-scan is installed beside flange)\n";
  return flange::cli::kExitInternal;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "scan") return HandOverToScan(argc, argv);
  CLI::App app{"flange: wheel/rail profiles, contact tables, tracks and railway vehicle dynamics"};
  app.set_version_flag("--version", std::string("flange ") + FLANGE_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'flange <command> --help' for the options of a command.");
  flange::cli::ProfileCommand profile(app);
  flange::cli::PairCommand pair(app);
  flange::cli::ConicityCommand conicity(app);
  flange::cli::ContactTableCommand table(app);
  flange::cli::SimplifiedTableCommand simplified(app);
  flange::cli::CreepCommand creep(app);
  flange::cli::ComfortCommand comfort(app);
  flange::cli::StatsCommand stats(app);
  flange::cli::TrackCommand track(app);
  flange::cli::IrregularitiesCommand irregularities(app);
  flange::cli::RunCommand run(app);
  flange::cli::ModesCommand modes(app);
  flange::cli::CriticalSpeedCommand critical(app);
  flange::cli::PlotCommand plot(app);
  flange::cli::ReportCommand report(app);
  flange::cli::RenderCommand render(app);
  // listed for --help; `flange scan` never reaches the parser (HandOverToScan)
  app.add_subcommand("scan", "many runs from one scan file, on every core or over MPI ranks (flange scan --help)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << flange::cli::ParseErrorLine("flange", app, e, std::vector<std::string>(argv + 1, argv + argc)) << "\n";
    return flange::cli::kExitBadInput;
  }
  return flange::cli::Guard([&] {
    flange::cli::CheckCommandLineOutputs(app);
    if (pair.parsed()) return pair.Run();
    if (conicity.parsed()) return conicity.Run();
    if (table.parsed()) return table.Run();
    if (simplified.parsed()) return simplified.Run();
    if (creep.parsed()) return creep.Run();
    if (comfort.parsed()) return comfort.Run();
    if (stats.parsed()) return stats.Run();
    if (track.parsed()) return track.Run();
    if (irregularities.parsed()) return irregularities.Run();
    if (run.parsed()) return run.Run();
    if (modes.parsed()) return modes.Run();
    if (critical.parsed()) return critical.Run();
    if (plot.parsed()) return plot.Run();
    if (report.parsed()) return report.Run();
    if (render.parsed()) return render.Run();
    return profile.Run();
  });
}
