// The nonlinear critical speed by the manual's two methods (§1.7): runs of
// the full model with a short lateral and a long vertical excitation
// (deterministic irregularities, given), judged by the leading wheelset's
// lateral motion.
//
//  Slow decrease of speed (§1.7.1): from a start above the critical speed
//  the vehicle is braked at a constant deceleration a (0.1-0.2 m/s^2): the
//  frame follows v0 - a t and the speed controller holds the vehicle on it,
//  its force the manual's braking force -M a (plus the small correction that
//  keeps the vehicle on the profile). The limit cycle's amplitude, half the
//  peak-to-peak lateral motion over a trailing window, dies out at the
//  critical speed: the speed at the window's middle the last time the
//  amplitude was at or above the threshold. The run first dwells at the
//  start speed, and a limit cycle must be there at the dwell's end (the
//  kick's decaying motion is none).
//
//  Multivariant (§1.7.2): one run per speed at constant speed, each with
//  the same excitation; the amplitude (and RMS about the mean) over the
//  last part of each run; the critical speed is bracketed between the
//  highest stable speed below the first unstable one and that one (the
//  estimate their middle). A run that derails or fails is unstable, with
//  its reason. The runs share the case and run on `jobs` threads.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "flange/runtime/track/rail_irregularities.h"
#include "flange/stability/stability_case.h"

namespace flange::stability {

// The manual's excitation for critical-speed runs (§1.7, Figure 1.301): a
// single lateral wave H/2 (1 - cos(2 pi u / L)) of both rails a little
// ahead of the leading wheelset, and vertical waves of the same shape on
// both rails, equal, over the whole run (the deterministic shapes
// "lateral" and "hump" of flange irregularities, §1.4.2.4.3.2).
struct Excitation {
  double kick_height = 0.008, kick_wavelength = 10.0;          // m
  double kick_ahead = 5.0;                                     // m from the leading wheelset's start to the wave's
  double vertical_height = 0.001, vertical_wavelength = 20.0;  // m; height 0: none
};
// The excitation's rails over s = 0 .. length (m, sampled every 0.25 m)
// for a case whose leading wheelset starts at s = lead (m).
runtime::RailIrregularities MakeExcitation(const Excitation& e, double lead, double length);
// The leading wheelset's station at t = 0 (m).
double LeadingStation(const StabilityCase& c);

struct NonlinearSettings {
  double threshold = 5e-4;    // m: an amplitude at or above this is a limit cycle
  double output_step = 0.01;  // s: sampling of the lateral motion
};

// where a run is: its speed (m/s), simulated and total time (s)
using NonlinearProgress = std::function<void(const std::string& what, double speed, double t, double duration)>;

struct SlowDecreaseSettings {
  double start_speed = 0, end_speed = 0;  // m/s, start > end > 0
  double deceleration = 0.15;             // m/s^2
  double window = 2.0;                    // s, the amplitude's trailing window
  // s at the start speed before the braking: the kick's own motion, if it
  // decays, has time to, and a limit cycle must still be there at its end
  double dwell = 10.0;
};

struct SlowDecreaseResult {
  std::vector<double> time, speed, lateral, amplitude;  // per output: s, m/s (the vehicle's), m, m
  bool ok = true;                                       // the run ended regularly (no derailment or failure)
  std::string status;
  bool found = false;   // the amplitude fell from above the threshold to below it
  double critical = 0;  // m/s
};

SlowDecreaseResult SlowDecrease(const StabilityCase& c, const runtime::RailIrregularities& excitation,
                                const SlowDecreaseSettings& settings, const NonlinearSettings& nonlinear,
                                const NonlinearProgress& progress = {});

struct MultivariantSettings {
  std::vector<double> speeds;  // m/s, increasing
  double duration = 10.0;      // s per run
  double last = 3.0;           // s at the end of each run over which it is judged
  int jobs = 1;                // threads
};

struct VariantResult {
  double speed = 0;               // m/s
  double amplitude = 0, rms = 0;  // m, over the run's last part
  bool stable = true;
  bool ok = true;  // ran to its end (else: its status says why, and it counts unstable)
  std::string status;
};

struct MultivariantResult {
  std::vector<VariantResult> variants;  // per speed, in order
  bool found = false;
  double critical = 0, low = 0, high = 0;  // m/s
};

MultivariantResult Multivariant(const StabilityCase& c, const runtime::RailIrregularities& excitation,
                                const MultivariantSettings& settings, const NonlinearSettings& nonlinear,
                                const NonlinearProgress& progress = {});

// Half the peak-to-peak of y over the trailing window of `samples` values
// ending at each index (the amplitude envelope).
std::vector<double> TrailingAmplitude(const std::vector<double>& y, std::size_t samples);

}  // namespace flange::stability
