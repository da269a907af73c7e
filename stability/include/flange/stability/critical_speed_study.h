// A whole nonlinear critical-speed study of a scenario (§1.7), as
// `flange critical-speed` runs it: the case built for the runs' length, the
// excitation (the manual's kick and vertical waves, or an irregularity
// file), the slow decrease or the multivariant runs, and on request the
// linear critical speed from the root locus; the result as the critical-speed
// file holds it (formats/critical_speed_file.h).
#pragma once
#include <filesystem>
#include <vector>

#include "flange/formats/critical_speed_file.h"
#include "flange/runtime/run/scenario.h"
#include "flange/stability/nonlinear_critical_speed.h"

namespace flange::stability {

struct CriticalSpeedStudy {
  enum Method { kSlowDecrease, kMultivariant } method = kMultivariant;
  SlowDecreaseSettings slow;          // kSlowDecrease (start > end speed)
  MultivariantSettings multivariant;  // kMultivariant (speeds increasing, duration > last)
  NonlinearSettings nonlinear;
  Excitation excitation;                 // unless irregularities is given
  std::filesystem::path irregularities;  // an irregularity file covering the runs instead
  // the linear critical speed too: the root locus from the lowest speed to
  // three times the highest, 100 steps (at least 1 m/s each)
  bool linear = false;
};

// The runs' length along the track (m): the slow decrease's dwell and
// braking, or the highest speed times the run's duration.
double StudyRunLength(const CriticalSpeedStudy& study);

// Throws InputError naming the scenario (a failure at the start speed, a
// root locus that fails) or the irregularity file (unreadable, too short).
CriticalSpeedData RunCriticalSpeedStudy(const runtime::Scenario& s, const CriticalSpeedStudy& study,
                                        const NonlinearProgress& progress = {});

}  // namespace flange::stability
