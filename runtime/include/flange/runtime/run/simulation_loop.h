// The run pipeline's third step: advancing the integrator output step by
// output step, recording each, until the end time or a stop criterion
// (derailment, settling at rest, a stop request from a signal handler).
#pragma once
#include <functional>
#include <string>

#include "flange/runtime/integrator/integrator.h"
#include "flange/runtime/run/run_summary.h"
#include "flange/runtime/vehicle/speed_profile.h"

namespace flange::runtime {

// Where a run is, for progress reports: simulated time and duration (s), the
// frame's distance travelled (m) and speed (m/s), the wall time so far (s);
// last: the run has ended (completed or stopped), the final report.
struct RunProgress {
  double t = 0, duration = 0, distance = 0, speed = 0, wall = 0;
  bool last = false;
};
using ProgressFunction = std::function<void(const RunProgress&)>;

// A stop criterion's verdict: empty status to go on; ok: a regular end
// (settled), else a failure (derailment).
struct Stop {
  std::string status;
  bool ok = false;
};

// The output times of a run: every output_step, and the end time itself
// when the step does not divide the duration (the last output is at
// exactly `duration`).
std::vector<double> OutputTimes(double duration, double output_step);

// Runs from t = 0 to duration: record(t) at 0 and at each output time,
// check(t) after each; fills the summary's status, ok, simulated time, wall
// time and solver statistics. Stops early on solver failure, on a check's
// verdict, or when RequestStop() was called (status "interrupted ...",
// interrupted = true). progress, when given, sees every output and the end.
void RunLoop(double duration, double output_step, Stepper& integrator, double* x,
             const std::function<void(double)>& record, const std::function<Stop(double)>& check,
             const SpeedProfile& frame, const ProgressFunction& progress, RunSummary* summary);

// Asks the running loop to stop after its current output step; safe to call
// from a signal handler (a lock-free atomic store). `why` must be a string
// literal, e.g. "SIGINT".
void RequestStop(const char* why);
// Clears a request (a new run starts).
void ClearStopRequest();

}  // namespace flange::runtime
