// Tests for runtime/integrator: CVODE against the closed-form damped
// oscillator, with the dense Newton solver, the kinematic (velocity-only)
// solver, banded and block-diagonal Newton matrices, Adams and ERKStep.
#include "flange/runtime/integrator/integrator.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "runtime/integrator/oscillators.h"

namespace flange::runtime {
namespace {

// a system of two displacements and their rates [x1, x2, v1, v2] from x0
// over 2 s: the largest |x_k - exact(k, t)| at the 10 ms outputs
double WorstErrorOf(const RhsFunction& rhs, std::array<double, 4> x, double (*exact)(int, double),
                    const IntegratorOptions& o, IntegratorStats* stats) {
  Integrator in(4, rhs, o, 0.0, x.data());
  double worst = 0.0;
  for (int i = 1; i <= 200; ++i) {
    const double t = 0.01 * i;
    EXPECT_TRUE(in.Advance(t, x.data())) << in.error();
    for (int k = 0; k < 2; ++k) worst = std::max(worst, std::abs(x[static_cast<std::size_t>(k)] - exact(k, t)));
  }
  if (stats) *stats = in.Stats();
  return worst;
}

double WorstError(const IntegratorOptions& o, IntegratorStats* stats = nullptr) {
  return WorstErrorOf(
      [](double, const double* s, double* d) {
        for (int k = 0; k < 2; ++k) {
          d[k] = s[2 + k];
          d[2 + k] = -kW[k] * kW[k] * s[k] - 2.0 * kZeta[k] * kW[k] * s[2 + k];
        }
        return 0;
      },
      {1.0, 1.0, 0.0, 0.0}, Exact, o, stats);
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

TEST(Integrator, BandedAndBlockDiagonalMatricesOfUncoupledOscillatorsAreExact) {
  // [x1, x2, v1, v2]: every coupling lies within |i - j| <= 2 and within
  // each oscillator's block {x_k, v_k}, so both layouts hold the whole
  // Newton matrix: the dense solution and its iterations (the same 2 % of
  // round-off in the adaptive steps as the kinematic solver's test)
  IntegratorOptions dense;
  dense.rtol = 1e-8;
  dense.atol = 1e-10;
  dense.jacobian_every = 0;
  IntegratorOptions band = dense, blocks = dense;
  band.layout = IntegratorOptions::kBanded;
  band.half_bandwidth = 2;
  blocks.layout = IntegratorOptions::kBlockDiagonal;
  UseMechanicalLayout(&blocks, {2, 3, -1, -1}, 1e-10);
  blocks.block_of = {0, 1, 0, 1};
  IntegratorStats sd, sb, sk;
  const double ed = WorstError(dense, &sd), eb = WorstError(band, &sb), ek = WorstError(blocks, &sk);
  EXPECT_LT(ed, 1e-5);
  EXPECT_NEAR(eb, ed, 1e-9);
  EXPECT_NEAR(ek, ed, 1e-9);
  for (const IntegratorStats* s : {&sb, &sk})
    EXPECT_NEAR(static_cast<double>(s->nonlinear_iterations), static_cast<double>(sd.nonlinear_iterations),
                0.02 * static_cast<double>(sd.nonlinear_iterations));
}

double ChainWorstError(const IntegratorOptions& o, IntegratorStats* stats) {
  return WorstErrorOf(
      [](double, const double* s, double* d) {
        ChainRhs(s, d);
        return 0;
      },
      {1.0, 0.0, 0.0, 0.0}, [](int k, double t) { return ChainExact(k, t); }, o, stats);
}

TEST(Integrator, BlockDiagonalMatrixLeavesTheCouplingToNewton) {
  // per-mass blocks drop the stiff, heavily damped coupling from the Newton
  // matrix (§1.4.4.1's block-diagonal Jacobians): the solution still meets
  // the closed form (the error test is the same), at the cost of more
  // Newton iterations per step and, as CVODE cuts the step where the
  // iteration converges slowly, more steps (measured 1.13 against 1.31
  // iterations per step, 344 against 660 steps)
  IntegratorOptions dense;
  dense.rtol = 1e-6;
  dense.atol = 1e-8;
  UseMechanicalLayout(&dense, {2, 3, -1, -1}, 1e-8);
  IntegratorOptions blocks = dense;
  blocks.layout = IntegratorOptions::kBlockDiagonal;
  blocks.block_of = {0, 1, 0, 1};
  IntegratorStats sd, sk;
  const double ed = ChainWorstError(dense, &sd), ek = ChainWorstError(blocks, &sk);
  EXPECT_LT(ed, 1e-4);
  EXPECT_LT(ek, 1e-4);
  const double per_step_dense = static_cast<double>(sd.nonlinear_iterations) / static_cast<double>(sd.steps);
  const double per_step_blocks = static_cast<double>(sk.nonlinear_iterations) / static_cast<double>(sk.steps);
  EXPECT_GT(per_step_blocks, per_step_dense);
  EXPECT_GT(sk.steps, sd.steps);
  std::printf(
      "coupled chain: error %.2e / %.2e, %ld / %ld steps, Newton iterations per step %.2f / %.2f "
      "(dense / block-diagonal)\n",
      ed, ek, sd.steps, sk.steps, per_step_dense, per_step_blocks);
}

TEST(Integrator, BlockDiagonalMatrixWithTheModelsJacobianIsTheDenseOnesSolution) {
  // with a Jacobian function the block layout's Newton matrix is the block
  // matrix (copied and scaled on its blocks alone, block_matrix.h; its
  // operations are checked bit for bit in block_matrix_test.cc). On the
  // coupled chain it meets the closed form as the dense matrix with CVODE's
  // own difference quotients does: the two Jacobians differ in their
  // increments' round-off, which moves the Newton iterations and the steps
  // (measured 628 against 660) but not the error test
  IntegratorOptions dense;
  dense.rtol = 1e-6;
  dense.atol = 1e-8;
  UseMechanicalLayout(&dense, {2, 3, -1, -1}, 1e-8);
  dense.layout = IntegratorOptions::kBlockDiagonal;
  dense.block_of = {0, 1, 0, 1};
  IntegratorOptions blocks = dense;
  // the chain's Jacobian by forward differences, as the vehicle's are
  blocks.jacobian = [](double, const double* x, const double* fx, const double* inc, double* jac, double* work) {
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 4; ++i) work[i] = x[i];
      work[j] += inc[j];
      double f[4];
      ChainRhs(work, f);
      for (int i = 0; i < 4; ++i) jac[j * 4 + i] = (f[i] - fx[i]) / inc[j];
    }
    return 0;
  };
  IntegratorStats sd, sk;
  const double ed = ChainWorstError(dense, &sd), ek = ChainWorstError(blocks, &sk);
  EXPECT_LT(ek, 1e-4);
  EXPECT_LT(ed, 1e-4);
  // both within the same few of the 1e-6 relative tolerance's errors
  EXPECT_NEAR(ek, ed, 2e-6);
  EXPECT_NEAR(static_cast<double>(sk.steps), static_cast<double>(sd.steps), 0.1 * static_cast<double>(sd.steps));
  EXPECT_GT(sk.jacobian_evaluations, 0);
}

TEST(Integrator, BadLayoutsAreRefused) {
  auto rhs = [](double, const double*, double* d) {
    d[0] = d[1] = 0.0;
    return 0;
  };
  double x[2] = {0.0, 0.0};
  IntegratorOptions o;
  o.velocity_of = {1, -1, -1};  // three entries for a 2-state system
  EXPECT_THROW(Integrator(2, rhs, o, 0.0, x), std::invalid_argument);
  IntegratorOptions band;
  band.layout = IntegratorOptions::kBanded;  // no bandwidth
  EXPECT_THROW(Integrator(2, rhs, band, 0.0, x), std::invalid_argument);
  IntegratorOptions blocks;
  blocks.layout = IntegratorOptions::kBlockDiagonal;
  blocks.block_of = {0};  // one block id for two states
  EXPECT_THROW(Integrator(2, rhs, blocks, 0.0, x), std::invalid_argument);
  blocks.block_of = {0, 1};
  blocks.velocity_of = {1, -1};  // a displacement in another block than its velocity
  EXPECT_THROW(Integrator(2, rhs, blocks, 0.0, x), std::invalid_argument);
}

// each option IsValid checks, one wrong at a time, named in the reason
// (the defaults are valid for any size)
TEST(Integrator, OptionsNameWhatIsWrong) {
  std::string why;
  EXPECT_TRUE(IntegratorOptions{}.IsValid(4, &why)) << why;
  const auto refused = [](IntegratorOptions o, const std::string& word) {
    std::string reason;
    EXPECT_FALSE(o.IsValid(2, &reason)) << word;
    EXPECT_NE(reason.find(word), std::string::npos) << reason;
  };
  IntegratorOptions o;
  o.rtol = 0.0;
  refused(o, "rtol");
  o = {};
  o.rtol = 2.0;
  refused(o, "rtol");
  o = {};
  o.atol = std::nan("");
  refused(o, "atol");
  o = {};
  o.atol_per_state = {1e-9};
  refused(o, "per state");
  o.atol_per_state = {1e-9, -1.0};
  refused(o, "per-state");
  o = {};
  o.velocity_of = {2, -1};  // state 2 of a 2-state system
  refused(o, "velocity_of");
  o = {};
  o.max_step = HUGE_VAL;
  refused(o, "max_step");
  o = {};
  o.max_order = 6;  // BDF goes to 5
  refused(o, "max_order");
  o.method = IntegratorOptions::kAdams;  // Adams to 12
  EXPECT_TRUE(o.IsValid(2, &why)) << why;
  o = {};
  o.max_steps = 0;
  refused(o, "max_steps");
  o = {};
  o.jacobian_every = -1;
  refused(o, "jacobian_every");
}

// a step that collapses ends the run in one line instead of crawling on:
// an explicit method on an undamped oscillator of 1e11 rad/s is stable only
// below about 3e-11 s a step (a body of a milligram on a steel spring is of
// that kind), so the first chunk of 2000 steps shows a mean step far below
// 1e-9 s and Advance stops there
TEST(Integrator, ACollapsedStepStopsWithOneLine) {
  const IntegratorOptions o = CollapsingOptions();
  constexpr double w = kStiffW;
  std::array<double, 2> x = {1e-6, 0.0};
  Integrator in(
      2,
      [](double, const double* s, double* d) {
        d[0] = s[1];
        d[1] = -w * w * s[0];
        return 0;
      },
      o, 0.0, x.data());
  EXPECT_FALSE(in.Advance(0.01, x.data()));
  EXPECT_NE(in.error().find("the solver's step collapsed at t = "), std::string::npos) << in.error();
  EXPECT_EQ(in.error().find('\n'), std::string::npos);
  // it stopped after the first chunk, not after max_steps
  EXPECT_LE(in.Stats().steps, 2001);
}

}  // namespace
}  // namespace flange::runtime
