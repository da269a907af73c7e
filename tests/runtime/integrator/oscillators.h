// Closed forms for the integrator tests: two uncoupled damped oscillators
// and a chain of two masses joined by a stiff, heavily damped coupling.
#pragma once
#include <cmath>

#include "flange/runtime/integrator/integrator.h"

namespace flange::runtime {

// two uncoupled damped oscillators, states [x1, x2, v1, v2]:
// x'' + 2 zeta w x' + w^2 x = 0, x(0) = 1, x'(0) = 0
constexpr double kW[2] = {40.0, 3.0}, kZeta[2] = {0.05, 0.3};

inline double Exact(int k, double t) {
  const double w = kW[k], z = kZeta[k], wd = w * std::sqrt(1.0 - z * z);
  return std::exp(-z * w * t) * (std::cos(wd * t) + z * w / wd * std::sin(wd * t));
}

// an explicit solver's options under which a 1e11 rad/s oscillator
// (kStiffW) collapses the step: for the collapsed-step tests
constexpr double kStiffW = 1e11;
inline IntegratorOptions CollapsingOptions() {
  IntegratorOptions o;
  o.method = IntegratorOptions::kExplicit;
  o.rtol = 1e-6;
  o.atol = 1e-9;
  return o;
}

// two unit masses on springs k and dampers c to the ground, joined by a
// spring kc and a damper cc (by default kKc, kCc), x1(0) = 1: the modes x1 +- x2 are
// x'' + 2 zeta w x' + w^2 x = 0 with w^2 = k, 2 zeta w = c (in phase) and
// w^2 = k + 2 kc, 2 zeta w = c + 2 cc (opposed, overdamped here)
constexpr double kK = 100.0, kC = 2.0, kKc = 2500.0, kCc = 200.0;
inline double ChainExact(int mass, double t, double kc = kKc, double cc = kCc) {
  auto mode = [&](double w2, double damping) {
    const double w = std::sqrt(w2), z = damping / (2.0 * w);
    if (z < 1.0) {
      const double wd = w * std::sqrt(1.0 - z * z);
      return std::exp(-z * w * t) * (std::cos(wd * t) + z * w / wd * std::sin(wd * t));
    }
    const double r1 = -z * w + w * std::sqrt(z * z - 1.0), r2 = -z * w - w * std::sqrt(z * z - 1.0);
    return (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1);
  };
  const double in_phase = mode(kK, kC), opposed = mode(kK + 2.0 * kc, kC + 2.0 * cc);
  return mass == 0 ? 0.5 * (in_phase + opposed) : 0.5 * (in_phase - opposed);
}

// the chain's right-hand side, states [x1, x2, v1, v2] (another coupling: kc, cc)
inline void ChainRhs(const double* s, double* d, double kc = kKc, double cc = kCc) {
  d[0] = s[2];
  d[1] = s[3];
  d[2] = -kK * s[0] - kc * (s[0] - s[1]) - kC * s[2] - cc * (s[2] - s[3]);
  d[3] = -kK * s[1] - kc * (s[1] - s[0]) - kC * s[3] - cc * (s[3] - s[2]);
}

}  // namespace flange::runtime
