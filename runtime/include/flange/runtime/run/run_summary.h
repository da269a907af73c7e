// What a run reports when it ends: why it ended, how long it took, the
// solver's counts and the peak values a user checks first.
#pragma once
#include <string>

#include "flange/runtime/integrator/integrator.h"

namespace flange::runtime {

struct RunSummary {
  std::string status;        // "completed", "settled ...", "interrupted ..." or why it stopped
  bool ok = false;           // completed or settled
  bool interrupted = false;  // stopped by a signal (SIGINT, SIGTERM): the results are incomplete
  double simulated = 0;      // s
  double wall = 0;           // s
  IntegratorStats stats;
  double max_lateral = 0;                         // m
  double max_q = 0, max_y = 0, max_l_over_v = 0;  // wheel forces (N) and Nadal ratio
  // where each peak occurred: the body ("wheelset 1") or the wheel
  // ("wheelset1 left"), and when (s)
  std::string max_lateral_at, max_q_at, max_y_at, max_l_over_v_at;
  double max_lateral_t = 0, max_q_t = 0, max_y_t = 0, max_l_over_v_t = 0;
  // the speed at the first output (m/s) and the distance run (m)
  double start_speed = 0;
  double first_distance = 0, last_distance = 0;
};

}  // namespace flange::runtime
