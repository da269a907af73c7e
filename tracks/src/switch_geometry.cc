#include "flange/tracks/switch_geometry.h"

#include <cmath>
#include <stdexcept>

namespace flange::tracks {

bool SwitchParameters::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = "switch: " + why;
    return false;
  };
  if (!(q >= 0.0)) return fail("stock rail overhang q must be >= 0 m");
  if (!(gauge > 0.5 && gauge < 2.0)) return fail("gauge must be between 0.5 and 2 m");
  if (!(beta_n >= 0.0 && alpha > beta_n && alpha < 0.5))
    return fail("angles must satisfy 0 <= beta_n < alpha < 0.5 rad");
  if (!(r0 > 0.0 && r > 0.0)) return fail("radii R0 and R must be positive");
  if (!(b_r >= 0.0 && b_r < gauge)) return fail("switch deviation b_r must be in [0, gauge)");
  if (!(m >= 0.0)) return fail("frog tail m must be >= 0 m");
  return true;
}

SwitchDerived DeriveSwitch(const SwitchParameters& p) {
  std::string why;
  if (!p.IsValid(&why)) throw std::invalid_argument(why);
  SwitchDerived d;
  const double c1 = std::cos(p.beta_n) - p.b_r / p.r0;
  if (c1 < std::cos(p.alpha))
    throw std::invalid_argument("switch: the point curve R0 reaches the switch angle before deviating b_r");
  d.beta_1 = std::acos(c1);
  d.k = (p.gauge - p.b_r - p.r * (c1 - std::cos(p.alpha))) / std::sin(p.alpha);
  if (d.k < 0.0)
    throw std::invalid_argument("switch: the curves deviate more than the gauge before the frog angle (k < 0)");
  d.point_curve_length = p.r0 * (d.beta_1 - p.beta_n);
  d.switch_curve_length = p.r * (p.alpha - d.beta_1);
  d.theoretical_length = p.r0 * (std::sin(d.beta_1) - std::sin(p.beta_n)) +
                         p.r * (std::sin(p.alpha) - std::sin(d.beta_1)) + d.k * std::cos(p.alpha);
  d.full_length = p.q + d.theoretical_length + p.m;
  return d;
}

SwitchParameters R65Switch1in11() {
  SwitchParameters p;
  p.q = 2.769;
  p.gauge = 1.520;
  p.beta_n = 7.9488e-3;
  p.alpha = 90.6602e-3;
  p.r0 = 300.0;
  p.r = 300.0;
  p.b_r = 0.075;
  // Figure 1.142 does not list m; its full length 34.862 m less q and the
  // theoretical length gives the frog tail.
  p.m = 34.862 - 2.769 - 28.048;
  p.d = 4.1;
  return p;
}

}  // namespace flange::tracks
