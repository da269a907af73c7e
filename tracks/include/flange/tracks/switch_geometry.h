// Switch (turnout) geometry from its parameters (§1.2.1.3, Figure 1.82).
//
// The diverging centreline leaves the straight at the switch point with the
// initial angle beta_n, follows the point curve R0 until it has deviated b_r,
// then the switch curve R up to the switch (frog) angle alpha, then the
// straight k before the frog and the frog tail m. With gauge S:
//   cos(beta_1) = cos(beta_n) - b_r / R0           (end of the point curve)
//   S = b_r + R (cos beta_1 - cos alpha) + k sin alpha   -> k
//   L_t = R0 (sin beta_1 - sin beta_n) + R (sin alpha - sin beta_1) + k cos alpha
//   L_p = q + L_t + m
// Lengths in m, angles in rad.
#pragma once
#include <string>

namespace flange::tracks {

struct SwitchParameters {
  double q = 0;  // stock rail overhang before the switch point
  double gauge = 1.52;
  double beta_n = 0;  // initial angle
  double alpha = 0;   // switch (frog) angle
  double r0 = 0;      // radius of the point curve
  double r = 0;       // radius of the switch curve
  double b_r = 0;     // deviation at the end of the point curve
  double m = 0;       // frog tail length
  double d = 0;       // track spacing (for crossovers; not used by one switch)
  double r1 = 0;      // radius of the frog tail m (0: straight)
  bool IsValid(std::string* error) const;
};

struct SwitchDerived {
  double beta_1 = 0;  // angle at the end of the point curve
  double k = 0;       // straight before the frog
  double theoretical_length = 0;
  double full_length = 0;
  double point_curve_length = 0;   // arc R0
  double switch_curve_length = 0;  // arc R
};

// Throws std::invalid_argument when the parameters give no switch (k < 0, ...).
SwitchDerived DeriveSwitch(const SwitchParameters& p);

// The R65 1/11 switch of Figure 1.142 (gauge 1520 mm).
SwitchParameters R65Switch1in11();

}  // namespace flange::tracks
