// Tests for runtime/simulation_loop: the output times end at exactly the
// duration asked, the loop records each of them, stops on a criterion's
// verdict and on a stop request (as from SIGINT) with the time it reached.
#include "flange/runtime/run/simulation_loop.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange::runtime {
namespace {

TEST(OutputTimes, TheLastOutputIsTheDurationAsked) {
  // 0.6 s in 5 ms: 120 outputs, the last exactly 0.6 (not 0.6000000000000001)
  const std::vector<double> a = OutputTimes(0.6, 0.005);
  ASSERT_EQ(a.size(), 120u);
  EXPECT_EQ(a.back(), 0.6);
  EXPECT_NEAR(a[59], 0.3, 1e-15);
  // a step that does not divide the duration: whole steps, then the end
  // (a lax loop ran 0.6 s asked as 1.0 s, and 0.4 s as 0 s)
  EXPECT_EQ(OutputTimes(0.6, 0.5), (std::vector<double>{0.5, 0.6}));
  EXPECT_EQ(OutputTimes(0.4, 0.3), (std::vector<double>{0.3, 0.4}));
  EXPECT_EQ(OutputTimes(0.2, 0.3).size(), 1u);
  EXPECT_EQ(OutputTimes(0.2, 0.3).back(), 0.2);
  EXPECT_EQ(OutputTimes(1.0, 0.1).size(), 10u);
}

// x' = -x from x = 1: the loop's records follow exp(-t)
struct Decay {
  double x = 1.0;
  IntegratorOptions options;
  Decay() {
    options.rtol = 1e-10;
    options.atol = 1e-12;
  }
  Integrator Make() {
    return Integrator(
        1,
        [](double, const double* a, double* d) {
          d[0] = -a[0];
          return 0;
        },
        options, 0.0, &x);
  }
};

TEST(RunLoop, RecordsEveryOutputAndStopsOnAVerdict) {
  Decay d;
  Integrator in = d.Make();
  std::vector<double> times, values;
  RunSummary sum;
  RunLoop(
      0.35, 0.1, in, &d.x,
      [&](double t) {
        times.push_back(t);
        values.push_back(d.x);
      },
      [](double) { return Stop{}; }, SpeedProfile(2.0), {}, &sum);
  EXPECT_EQ(sum.status, "completed");
  EXPECT_TRUE(sum.ok);
  EXPECT_EQ(sum.simulated, 0.35);
  ASSERT_EQ(times.size(), 5u);  // 0, 0.1, 0.2, 0.3, 0.35
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_NEAR(values[i], std::exp(-times[i]), 1e-8);
  Decay e;
  Integrator again = e.Make();
  RunLoop(
      1.0, 0.1, again, &e.x, [](double) {},
      [&](double t) {
        return t > 0.25 ? Stop{"below", true} : Stop{};
      },
      SpeedProfile(2.0), {}, &sum);
  EXPECT_EQ(sum.status, "below");
  EXPECT_NEAR(sum.simulated, 0.3, 1e-12);
}

TEST(RunLoop, AStopRequestEndsTheRunWhereItIs) {
  Decay d;
  Integrator in = d.Make();
  RunSummary sum;
  int records = 0;
  std::vector<RunProgress> seen;
  RunLoop(
      1.0, 0.1, in, &d.x,
      [&](double) {
        if (++records == 4) RequestStop("SIGINT");  // during the output at 0.3 s
      },
      [](double) { return Stop{}; }, SpeedProfile(2.0), [&](const RunProgress& p) { seen.push_back(p); }, &sum);
  ClearStopRequest();
  EXPECT_TRUE(sum.interrupted);
  EXPECT_FALSE(sum.ok);
  EXPECT_NEAR(sum.simulated, 0.3, 1e-12);
  EXPECT_EQ(sum.status, "interrupted at t = 0.3 s (SIGINT); results up to there");
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(seen.back().last);
  EXPECT_NEAR(seen.back().distance, 0.6, 1e-12);  // 2 m/s for 0.3 s
}

}  // namespace
}  // namespace flange::runtime
