// The run command as users see it, shared by `flange-run` and `flange run`:
// its options, the check of outputs before work, SIGINT/SIGTERM ending a run
// cleanly, the progress line on stderr and the summary on stdout.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "flange/runtime/run/run_summary.h"
#include "flange/runtime/run/scenario.h"
#include "flange/runtime/run/simulation_loop.h"
#include "flange/runtime/run/start_forces.h"

namespace flange::runtime {

struct RunOptions {
  std::string scenario, out, check;
  std::vector<std::string> sets;
  bool quiet = false;
  bool forces_at_start = false;  // print the force elements at t = 0 and stop (no -o needed)
  bool json = false;             // the summary (or the start forces) as JSON
  // shorthands of --set run.speed / run.speed_kmh / run.duration, as modes
  // and critical-speed spell them (0: the scenario's own)
  double speed = 0, speed_kmh = 0, duration = 0;
};
void AddRunOptions(CLI::App& app, RunOptions* o);

// Runs (or checks a results file). Exit code: 0 completed or settled, 1 the
// run stopped (derailment, solver failure) or the check failed, 130 / 143
// interrupted by SIGINT / SIGTERM (results so far written, marked
// incomplete). Throws InputError for bad input (exit 2 for the callers).
int RunFromCommandLine(const RunOptions& o);

// Prints the scenario's warnings (likely unit mistakes), one line each,
// "flange: warning: <place>: <what>", on stderr.
void PrintScenarioWarnings(const Scenario& s);
// Names each `<out>.part-<pid>` a run killed outright left beside `out`
// (its process gone) and what it holds, on stderr, before a new run to it.
void NoteLeftoverResults(const std::string& out);

// The start-force check (start_forces.h) as a table, or as JSON.
std::string FormatStartForces(const std::string& scenario, const std::string& vehicle, const StartForces& f);
std::string StartForcesJson(const std::string& scenario, const std::string& vehicle, const StartForces& f);

// Two summary lines (status, real-time factor, solver counts, peak values
// with the body or wheel where each occurred, the speed in m/s and km/h).
std::string FormatRunSummary(const std::string& scenario, const RunSummary& r, const std::string& results);
// The same as JSON (SI units, names ending in their unit).
std::string RunSummaryJson(const std::string& scenario, const RunSummary& r, const std::string& results);
// "t 5.20 / 20.00 s, s 260.0 m, v 50.00 m/s, 9.8x real time"
std::string FormatRunProgress(const RunProgress& p);
// That line on stderr, rewritten in place about twice a second, when stderr
// is a terminal (nothing otherwise), ended by a newline at the end.
ProgressFunction TerminalProgress();

}  // namespace flange::runtime
