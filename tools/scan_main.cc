// flange-scan (also `flange scan`): many runs from one scan file, on this
// machine's cores or over MPI ranks (docs/commands/scan.md). The scan tool
// alone links MPI (docs/design.md).
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <climits>
#include <cstring>
#include <iostream>
#include <set>

#include "cli_common.h"
#include "flange/scans/case_run.h"
#include "flange/scans/local_pool.h"
#include "flange/scans/scan.h"
#include "parse_error.h"
#include "scan_mpi.h"

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

void OnSignal(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
}

// `flange` beside this binary (it builds the prepared inputs).
std::filesystem::path SiblingFlange() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "flange";
  buf[n] = '\0';
  return std::filesystem::path(buf).parent_path() / "flange";
}

int RunLocally(const flange::cli::ScanRequest& q, int jobs) {
  flange::scans::Scan scan(q.file, q.folder);
  const flange::scans::PreparationCounts p = scan.Prepare(q.flange, [&](const std::string& s) {
    if (!q.quiet) std::cerr << s << "\n";
  });
  const std::vector<const flange::scans::ScanCase*> pending = scan.Pending();
  if (q.dry_run) {
    const std::set<const flange::scans::ScanCase*> to_run(pending.begin(), pending.end());
    for (const flange::scans::ScanCase& c : scan.cases())
      std::cout << "case " << c.id << ": " << flange::scans::DescribeCase(scan.definition(), c)
                << (to_run.count(&c) ? "" : " (in the journal)") << "\n";
    std::cout << scan.cases().size() << " cases, " << pending.size() << " to run; prepared inputs: " << p.distinct
              << " (" << p.built << " built now, " << p.cached << " cached, used " << p.uses << " times)\n";
    return flange::cli::kExitOk;
  }
  const int workers = std::max(1, std::min<int>(jobs, static_cast<int>(pending.size())));
  if (!q.quiet)
    std::cerr << "scan: " << scan.cases().size() << " cases, " << pending.size() << " to run (" << scan.journaled()
              << " in the journal) on " << workers << " worker(s); prepared inputs: " << p.distinct << " (" << p.built
              << " built, " << p.cached << " cached)\n";
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  flange::scans::RunLocal(
      scan.definition(), pending, scan.folder(), workers,
      [&](const flange::scans::CaseRecord& r) {
        const std::string line = scan.Record(r);
        if (!q.quiet) std::cerr << line << "\n";
      },
      &g_stop);
  std::cout << flange::cli::FinishScan(scan, q.json) << "\n";
  if (const int sig = g_signal.load()) {
    std::cerr << "scan: interrupted by " << strsignal(sig) << "; start it again to run the cases not done\n";
    return 128 + sig;
  }
  return flange::cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"flange scan: many runs of a scenario from one scan file, on every core or over MPI ranks",
               "flange scan"};
  app.set_version_flag("--version", std::string("flange ") + FLANGE_VERSION);
  app.footer(
      "Example: flange scan speeds.toml -o speeds --jobs 2\n"
      "         mpirun -n 9 flange scan speeds.toml -o speeds   (rank 0 hands out the cases, 8 run them)\n"
      "A scan started again in the same folder runs only the cases its journal does not hold.");
  std::string file, folder;
  int jobs = flange::scans::MachineCores();
  bool quiet = false, dry_run = false, json = false;
  app.add_option("scan", file, "scan file (TOML)")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output,--out", folder, "the scan's folder: cases, prepared inputs, journal and summary")
      ->required();
  app.add_option("-j,--jobs", jobs, "worker processes on this machine (default the cores; not under mpirun)")
      ->check(CLI::Range(1, 4096));
  app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  app.add_flag("--dry-run", dry_run, "prepare and check, list the cases, run none");
  app.add_flag("--json", json, "print the closing summary (cases, not completed, the summary's files) as JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << flange::cli::ParseErrorLine("flange scan", app, e, std::vector<std::string>(argv + 1, argv + argc))
              << "\n";
    return flange::cli::kExitBadInput;
  }
  return flange::cli::Guard([&] {
    flange::cli::ScanRequest q;
    q.file = std::filesystem::absolute(file);
    q.folder = std::filesystem::absolute(folder);
    q.flange = SiblingFlange();
    q.quiet = quiet;
    q.dry_run = dry_run;
    q.json = json;
    // relative paths in the scan's --set values are the scan file's
    if (chdir(q.file.parent_path().c_str()) != 0)
      throw std::invalid_argument("cannot enter the scan file's folder " + q.file.parent_path().string());
    if (flange::cli::LaunchedByMpi()) return flange::cli::RunScanMpi(q);
    return RunLocally(q, jobs);
  });
}
