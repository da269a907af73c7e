// Tests for the partitioned integrator (partitioned_integrator.h): parts on
// their own solvers meet the closed forms of a coupled chain and of two
// oscillators at very different frequencies, each part at its own steps;
// bad partitions and a failing part are named.
#include "flange/runtime/integrator/partitioned_integrator.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "runtime/integrator/oscillators.h"

namespace flange::runtime {
namespace {

// [x1, x2, v1, v2] in two parts, one per mass
Partition TwoMasses() {
  Partition p;
  p.parts = {{0, 2}, {1, 3}};
  p.names = {"front", "rear"};
  return p;
}

IntegratorOptions Options(double rtol, double atol) {
  IntegratorOptions o;
  o.rtol = rtol;
  o.atol = atol;
  UseMechanicalLayout(&o, {2, 3, -1, -1}, atol);
  return o;
}

// a part's rows of f(x) for a 4-state system [x1, x2, v1, v2]
using Full = std::function<void(const double*, double*)>;
PartRhsFunction PartRows(Full f) {
  return [f](std::size_t part, double, const double* x, double* d) {
    double all[4];
    f(x, all);
    d[part] = all[part];
    d[part + 2] = all[part + 2];
    return 0;
  };
}

void Oscillators(const double* s, double* d) {
  for (int k = 0; k < 2; ++k) {
    d[k] = s[2 + k];
    d[2 + k] = -kW[k] * kW[k] * s[k] - 2.0 * kZeta[k] * kW[k] * s[2 + k];
  }
}

using Exactly = std::function<double(int, double)>;

// the largest |x_k - exact(k, t)| at the 10 ms outputs over 2 s
template <class Solver>
double WorstError(Solver& in, std::array<double, 4> x, const Exactly& exact) {
  double worst = 0.0;
  for (int i = 1; i <= 200; ++i) {
    const double t = 0.01 * i;
    EXPECT_TRUE(in.Advance(t, x.data())) << in.error();
    for (int k = 0; k < 2; ++k) worst = std::max(worst, std::abs(x[static_cast<std::size_t>(k)] - exact(k, t)));
  }
  return worst;
}

// the chain with coupling kc, cc on two solvers and on one: their errors and steps
struct ChainRun {
  double parts_error, one_error;
  long parts_steps, one_steps;
};
ChainRun Chain(double kc, double cc, double rtol) {
  const std::array<double, 4> x0 = {1.0, 0.0, 0.0, 0.0};
  const Full f = [kc, cc](const double* s, double* d) { ChainRhs(s, d, kc, cc); };
  const Exactly exact = [kc, cc](int k, double t) { return ChainExact(k, t, kc, cc); };
  const IntegratorOptions o = Options(rtol, 1e-2 * rtol);
  PartitionedIntegrator parts(4, TwoMasses(), PartRows(f), nullptr, o, 0.0, x0.data());
  Integrator one(
      4,
      [&f](double, const double* s, double* d) {
        f(s, d);
        return 0;
      },
      o, 0.0, x0.data());
  ChainRun r{WorstError(parts, x0, exact), WorstError(one, x0, exact), parts.Stats().steps, one.Stats().steps};
  std::printf("chain kc %g, cc %g, rtol %.0e: error %.2e on two solvers (%ld steps), %.2e on one (%ld)\n", kc, cc, rtol,
              r.parts_error, r.parts_steps, r.one_error, r.one_steps);
  return r;
}

TEST(PartitionedIntegrator, AChainOnTwoSolversMeetsItsClosedForm) {
  // two unit masses on their ground springs (k 100, c 2), joined as
  // strongly (kc 100, cc 2; modes at 10 and 17.3 rad/s), each mass on its
  // own solver reading the other's interpolated or extrapolated motion:
  // the coupling is here the very motion the steps resolve, the partition's
  // worst case, so it takes four to eight times one solver's steps and its
  // error is 15 to 80 times larger (measured 5.7e-5 in 1 207 steps against
  // 3.7e-6 in 310 at rtol 1e-6, 4.7e-6 in 5 284 against 5.7e-8 in 687 at
  // 1e-8), but it converges with the
  // tolerance. (A train's couplings move at 1-3 Hz beside the 2-3 ms steps
  // its wheels' contacts take: there a coach takes about its own steps.)
  const ChainRun loose = Chain(100.0, 2.0, 1e-6), tight = Chain(100.0, 2.0, 1e-8);
  EXPECT_LT(loose.parts_error, 2e-4);
  EXPECT_LT(tight.parts_error, 2e-5);
  EXPECT_LT(tight.parts_error, 0.2 * loose.parts_error);
}

TEST(PartitionedIntegrator, AStiffCouplingCostsStepsAndAccuracyButConverges) {
  // joined 25 and 100 times as stiffly as to the ground (kc 2500, cc 200:
  // cc h / m near 1 at the steps one solver takes): stable, converging,
  // but with 14 to 38 times the steps and 170 to 210 times the error
  // (measured 4.0e-4 in 4 896 steps against 2.3e-6 in 344 at rtol 1e-6;
  // 1.5e-5 in 22 793 against 7.3e-8 in 598 at 1e-8), in the masses'
  // common motion: two
  // halves of one vehicle are no parts to integrate apart
  const ChainRun loose = Chain(kKc, kCc, 1e-6), tight = Chain(kKc, kCc, 1e-8);
  EXPECT_LT(loose.parts_error, 1e-3);
  EXPECT_LT(tight.parts_error, 5e-5);
  EXPECT_LT(tight.parts_error, 0.1 * loose.parts_error);
}

TEST(PartitionedIntegrator, EachPartTakesItsOwnSteps) {
  // a 40 rad/s and a 3 rad/s oscillator, one per part: the slow one takes
  // a fraction of the fast one's steps (one solver would take the fast
  // one's steps for both) and both meet their closed forms
  const std::array<double, 4> x0 = {1.0, 1.0, 0.0, 0.0};
  Partition p = TwoMasses();
  p.reads = {{}, {}};  // uncoupled: neither reads the other
  PartitionedIntegrator in(4, p, PartRows(Oscillators), nullptr, Options(1e-8, 1e-10), 0.0, x0.data());
  EXPECT_LT(WorstError(in, x0, Exact), 1e-5);
  const long fast = in.PartStats(0).steps, slow = in.PartStats(1).steps;
  EXPECT_LT(3 * slow, fast);
  EXPECT_EQ(in.Stats().steps, fast + slow);
  std::printf("40 and 3 rad/s oscillators: %ld and %ld steps\n", fast, slow);
}

TEST(PartitionedIntegrator, TheModelsJacobianBlocksServeEachPart) {
  // each part's block of the chain's Jacobian by forward differences, as
  // the vehicles' are: the same closed form as with CVODE's own quotients
  const std::array<double, 4> x0 = {1.0, 0.0, 0.0, 0.0};
  long evaluations = 0;
  PartJacobianFunction jac = [&evaluations](std::size_t part, double, const double* x, const double* inc, double* block,
                                            double* work) {
    ++evaluations;
    const int rows[2] = {static_cast<int>(part), static_cast<int>(part) + 2};
    double f0[4], f[4];
    ChainRhs(x, f0);
    for (int c = 0; c < 2; ++c) {
      for (int i = 0; i < 4; ++i) work[i] = x[i];
      work[rows[c]] += inc[rows[c]];
      ChainRhs(work, f);
      for (int r = 0; r < 2; ++r) block[c * 2 + r] = (f[rows[r]] - f0[rows[r]]) / inc[rows[c]];
    }
    return 0;
  };
  PartitionedIntegrator in(4, TwoMasses(), PartRows([](const double* x, double* d) { ChainRhs(x, d); }), jac,
                           Options(1e-6, 1e-8), 0.0, x0.data());
  EXPECT_LT(WorstError(in, x0, [](int k, double t) { return ChainExact(k, t); }), 1e-3);
  EXPECT_GT(evaluations, 0);
  EXPECT_EQ(in.Stats().jacobian_evaluations, evaluations);
}

TEST(PartitionedIntegrator, BadPartitionsAreRefused) {
  const double x[4] = {0.0, 0.0, 0.0, 0.0};
  const IntegratorOptions o = Options(1e-6, 1e-8);
  const PartRhsFunction rows = PartRows([](const double* s, double* d) { ChainRhs(s, d); });
  auto make = [&](Partition p) { PartitionedIntegrator(4, std::move(p), rows, nullptr, o, 0.0, x); };
  Partition twice = TwoMasses();
  twice.parts[1].push_back(0);  // state 0 in both parts
  EXPECT_THROW(make(twice), std::invalid_argument);
  Partition missing = TwoMasses();
  missing.parts[1].pop_back();  // state 3 in none
  EXPECT_THROW(make(missing), std::invalid_argument);
  Partition apart;
  apart.parts = {{0, 1}, {2, 3}};  // the displacements' velocities in the other part
  EXPECT_THROW(make(apart), std::invalid_argument);
  Partition names = TwoMasses();
  names.names.pop_back();
  EXPECT_THROW(make(names), std::invalid_argument);
}

TEST(PartitionedIntegrator, AFailingPartIsNamed) {
  const std::array<double, 4> x0 = {1.0, 0.0, 0.0, 0.0};
  const PartRhsFunction rows = PartRows([](const double* s, double* f) { ChainRhs(s, f); });
  PartitionedIntegrator in(
      4, TwoMasses(),
      [&rows](std::size_t part, double t, const double* x, double* d) {
        rows(part, t, x, d);
        return part == 1 && t > 0.5 ? -1 : 0;
      },
      nullptr, Options(1e-6, 1e-8), 0.0, x0.data());
  std::array<double, 4> x = x0;
  EXPECT_TRUE(in.Advance(0.4, x.data()));
  EXPECT_FALSE(in.Advance(1.0, x.data()));
  EXPECT_NE(in.error().find("rear: CVODE stopped"), std::string::npos) << in.error();
}

TEST(PartitionedIntegrator, ACollapsedStepStopsWithOneLine) {
  // a 1e11 rad/s oscillator in one part (as integrator_test.cc's): the part
  // stops after its first chunk of steps, named, not after max_steps
  const IntegratorOptions o = CollapsingOptions();
  constexpr double w = kStiffW;
  const std::array<double, 4> x0 = {1e-6, 0.0, 0.0, 0.0};
  const PartRhsFunction rows = PartRows([](const double* s, double* d) {
    d[0] = s[2];
    d[2] = -w * w * s[0];
    d[1] = s[3];
    d[3] = -s[1];
  });
  PartitionedIntegrator in(4, TwoMasses(), rows, nullptr, o, 0.0, x0.data());
  std::array<double, 4> x = x0;
  EXPECT_FALSE(in.Advance(0.01, x.data()));
  EXPECT_NE(in.error().find("front: the solver's step collapsed at t = "), std::string::npos) << in.error();
  EXPECT_EQ(in.error().find('\n'), std::string::npos);
  EXPECT_LE(in.PartStats(0).steps, kStepChunk + 1);
}

}  // namespace
}  // namespace flange::runtime
