// Tests for runtime/integrator: CVODE against the closed-form damped
// oscillator, with the dense Newton solver, the kinematic (velocity-only)
// solver and Adams.
#include "flange/runtime/integrator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange::runtime {
namespace {

// two uncoupled damped oscillators, states [x1, x2, v1, v2]:
// x'' + 2 zeta w x' + w^2 x = 0, x(0) = 1, x'(0) = 0
constexpr double kW[2] = {40.0, 3.0}, kZeta[2] = {0.05, 0.3};

double Exact(int k, double t) {
  const double w = kW[k], z = kZeta[k], wd = w * std::sqrt(1.0 - z * z);
  return std::exp(-z * w * t) * (std::cos(wd * t) + z * w / wd * std::sin(wd * t));
}

double WorstError(const IntegratorOptions& o, IntegratorStats* stats = nullptr) {
  double x[4] = {1.0, 1.0, 0.0, 0.0};
  Integrator in(4, [](double, const double* s, double* d) {
    for (int k = 0; k < 2; ++k) {
      d[k] = s[2 + k];
      d[2 + k] = -kW[k] * kW[k] * s[k] - 2.0 * kZeta[k] * kW[k] * s[2 + k];
    }
    return 0;
  }, o, 0.0, x);
  double worst = 0.0;
  for (int i = 1; i <= 200; ++i) {
    const double t = 0.01 * i;
    EXPECT_TRUE(in.Advance(t, x)) << in.error();
    for (int k = 0; k < 2; ++k) worst = std::max(worst, std::abs(x[k] - Exact(k, t)));
  }
  if (stats) *stats = in.Stats();
  return worst;
}

TEST(Integrator, BdfFollowsTheDampedOscillator) {
  // rtol 1e-8: the global error over 2 s (13 periods of the fast one) stays
  // below 1e-5 of the unit amplitude
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  EXPECT_LT(WorstError(o), 1e-5);
}

TEST(Integrator, KinematicSolverGivesTheDenseSolution) {
  // solving the Newton systems on the velocities only is exact algebra:
  // to round-off the same Newton iterations and solution
  IntegratorOptions dense;
  dense.rtol = 1e-8;
  dense.atol = 1e-10;
  // at CVODE's own Jacobian age (51 steps), where the step comparison below
  // was measured: each Jacobian evaluation is a point where round-off can
  // steer the adaptive sequence (every 20 steps, as vehicles use, the two
  // sequences differ by 7 % while both errors stay 3.6e-7)
  dense.jacobian_every = 0;
  IntegratorOptions kin = dense;
  UseMechanicalLayout(&kin, {2, 3, -1, -1}, 1e-10);
  EXPECT_EQ(kin.atol_per_state.size(), 4u);
  IntegratorStats sk, sd;
  const double ek = WorstError(kin, &sk), ed = WorstError(dense, &sd);
  EXPECT_NEAR(ek, ed, 1e-9);
  EXPECT_LT(ek, 1e-5);
  // a wrong Newton matrix would show as many more iterations; round-off
  // alone moves the adaptive step sequence a little (measured 0.4 %)
  EXPECT_NEAR(static_cast<double>(sk.steps), static_cast<double>(sd.steps), 0.02 * static_cast<double>(sd.steps));
  EXPECT_NEAR(static_cast<double>(sk.nonlinear_iterations), static_cast<double>(sd.nonlinear_iterations),
              0.02 * static_cast<double>(sd.nonlinear_iterations));
}

TEST(Integrator, AdamsFollowsTheDampedOscillator) {
  IntegratorOptions o;
  o.method = IntegratorOptions::kAdams;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  EXPECT_LT(WorstError(o), 1e-5);
}

TEST(Integrator, BdfOrderLimitTakesEffect) {
  // BDF held to order 2 (A-stable) still meets the closed form but needs
  // clearly more steps than CVODE's variable order up to 5
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  IntegratorStats free_order, second;
  EXPECT_LT(WorstError(o, &free_order), 1e-5);
  o.max_order = 2;
  EXPECT_LT(WorstError(o, &second), 1e-5);
  EXPECT_GT(static_cast<double>(second.steps), 1.5 * static_cast<double>(free_order.steps));
}

TEST(Integrator, ExplicitRungeKuttaFollowsTheDampedOscillator) {
  // ARKODE's explicit embedded pair: the same closed form, no Jacobian
  // (none evaluated), and more right-hand sides per step than steps
  IntegratorOptions o;
  o.method = IntegratorOptions::kExplicit;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  IntegratorStats st;
  EXPECT_LT(WorstError(o, &st), 1e-5);
  EXPECT_GT(st.steps, 0);
  EXPECT_EQ(st.jacobian_evaluations, 0);
  EXPECT_GT(st.rhs_evaluations, 3 * st.steps);
}

TEST(Integrator, BadLayoutsAreRefused) {
  IntegratorOptions o;
  o.velocity_of = {1, -1, -1};  // three entries for a 2-state system
  double x[2] = {0.0, 0.0};
  EXPECT_THROW(Integrator(2, [](double, const double*, double* d) { d[0] = d[1] = 0.0; return 0; }, o, 0.0, x),
               std::invalid_argument);
}

}  // namespace
}  // namespace flange::runtime
