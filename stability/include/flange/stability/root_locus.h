// Linear stability over speed (§1.7; Knothe & Stichel, Rail Vehicle
// Dynamics, ch. 7): the modes of the linearised model at each speed (root
// locus) and the linear critical speed, where the least damped mode first
// loses its damping. In a passive suspension only the modes the creep
// forces drive (the kinematic, hunting modes) can do so.
#pragma once
#include <functional>
#include <vector>

#include "flange/stability/linearisation.h"
#include "flange/stability/modes.h"
#include "flange/stability/stability_case.h"

namespace flange::stability {

struct LinearSettings {
  Hold hold;
  EquilibriumOptions equilibrium;
  // when Newton's method does not reach the equilibrium from the start
  // (the centred position, or the previous speed's), the model runs this
  // long (s) at the speed, speed controlled, and Newton starts again there
  double settle = 20.0;
  double tolerance = 0.1;  // the linear critical speed's bracket (m/s)
};

struct SpeedModes {
  double speed = 0;  // m/s
  LinearModel linear;
  std::vector<Mode> modes;
};

// The modes at `speed` (m/s > 0); start: an equilibrium to start Newton
// from (another speed's), else the centred position. Throws
// std::runtime_error ("no equilibrium ...") when none is found.
SpeedModes ModesAtSpeed(const StabilityCase& c, double speed, const LinearSettings& settings,
                        const std::vector<double>* start = nullptr);

struct LinearCriticalSpeed {
  bool found = false;
  double speed = 0, low = 0, high = 0;  // m/s: the estimate and its bracket (stable at low, not at high)
  Mode mode;                            // the mode that loses its damping, at high
};

struct RootLocus {
  std::vector<SpeedModes> points;  // one per speed, in the order given
  LinearCriticalSpeed critical;
};

// done of total speeds, the one just finished
using LocusProgress = std::function<void(std::size_t done, std::size_t total, double speed)>;

// The modes at each speed (increasing, > 0), each equilibrium starting from
// the previous one; then the first bracket where the least damped mode's
// damping ratio turns negative, bisected to settings.tolerance.
RootLocus ComputeRootLocus(const StabilityCase& c, const std::vector<double>& speeds, const LinearSettings& settings,
                           const LocusProgress& progress = {});

// "from:to:step" (step > 0, to >= from > 0) or a comma list (each > 0,
// increasing) of speeds; kmh: the values are km/h (returned in m/s).
// Throws std::invalid_argument naming what was expected.
std::vector<double> ParseSpeeds(const std::string& text, bool kmh);

}  // namespace flange::stability
