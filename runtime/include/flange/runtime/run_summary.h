// What a run reports when it ends: why it ended, how long it took, the
// solver's counts and the peak values a user checks first.
#pragma once
#include <string>

#include "flange/runtime/integrator.h"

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
};

}  // namespace flange::runtime
