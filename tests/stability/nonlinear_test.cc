// Tests for stability/nonlinear_critical_speed: the manual's two methods
// (§1.7.1 slow decrease of speed, §1.7.2 multivariant runs) on the
// shipped Manchester bogie (S1002 / 60E1 at 1:40, FASTSIM), against each
// other, and their bookkeeping (envelope, derailing variants).
#include "flange/stability/nonlinear_critical_speed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flange/runtime/run/scenario_file.h"
#include "flange/stability/root_locus.h"
#include "runtime/run_inputs.h"

namespace flange::stability {
namespace {

runtime::Scenario Bogie(const std::vector<std::string>& extra = {}) {
  const std::filesystem::path dir = testing::RunInputs("stability_nonlinear");
  std::vector<std::string> sets = {"contact.table=" + (dir / "s1002_60e1.h5").string()};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return runtime::ReadScenario(FLANGE_SOURCE_DIR "/runtime/scenarios/bogie_tangent.toml", sets);
}

TEST(NonlinearCriticalSpeed, TheTwoMethodsAgreeOnTheManchesterBogie) {
  // The bogie's limit cycle (about 1.7 mm at 65 m/s, 1 mm at 57 m/s)
  // collapses between 56 and 57 m/s: far below its linear critical speed
  // (about 97 m/s), a subcritical bifurcation. Braked at 0.2 m/s^2 from
  // 66 m/s, its envelope falls through the 0.5 mm threshold there; runs
  // every 2 m/s from 50 to 64 m/s, each kicked by the same 8 mm lateral
  // wave, bracket it between the last that settles and the first that
  // keeps hunting. The tolerance: the two within 5 %.
  const StabilityCase c(Bogie(), 66.0 * 100.0 + 200.0);
  const double lead = LeadingStation(c);
  const runtime::RailIrregularities excitation = MakeExcitation({}, lead, lead + 66.0 * 100.0 + 100.0);
  SlowDecreaseSettings slow;
  slow.start_speed = 66.0;
  slow.end_speed = 48.0;
  slow.deceleration = 0.2;
  const NonlinearSettings n;
  const SlowDecreaseResult sd = SlowDecrease(c, excitation, slow, n);
  ASSERT_TRUE(sd.ok) << sd.status;
  ASSERT_TRUE(sd.found) << sd.status;
  MultivariantSettings multi;
  multi.speeds = ParseSpeeds("50:64:2", false);
  multi.duration = 10.0;
  multi.last = 3.0;
  multi.jobs = 2;
  const MultivariantResult mv = Multivariant(c, excitation, multi, n);
  ASSERT_TRUE(mv.found);
  std::printf("Manchester bogie: slow decrease %.2f m/s, multivariant %.2f m/s (%.1f .. %.1f)\n", sd.critical,
              mv.critical, mv.low, mv.high);
  for (const VariantResult& v : mv.variants)
    std::printf("  %.1f m/s: amplitude %.3f mm, RMS %.3f mm, %s\n", v.speed, 1e3 * v.amplitude, 1e3 * v.rms,
                v.status.c_str());
  EXPECT_NEAR(sd.critical / mv.critical, 1.0, 0.05);
  // the slow decrease's estimate inside (or within a step of) the bracket
  EXPECT_GT(sd.critical, mv.low - 2.0);
  EXPECT_LT(sd.critical, mv.high + 2.0);
  // every stable run below every hunting one
  for (const VariantResult& v : mv.variants) EXPECT_EQ(v.stable, v.speed < mv.high) << v.speed;
}

TEST(NonlinearCriticalSpeed, ADerailingVariantIsUnstableWithItsReason) {
  // A 60 mm lateral wave throws the wheelset off the table's +-range at
  // speed: recorded as unstable, with the reason, and the scan goes on.
  const StabilityCase c(Bogie(), 80.0 * 3.0 + 200.0);
  Excitation e;
  e.kick_height = 0.06;
  const runtime::RailIrregularities excitation = MakeExcitation(e, LeadingStation(c), LeadingStation(c) + 400.0);
  MultivariantSettings multi;
  multi.speeds = {5.0, 80.0};
  multi.duration = 3.0;
  multi.last = 1.0;
  const MultivariantResult mv = Multivariant(c, excitation, multi, NonlinearSettings{});
  ASSERT_EQ(mv.variants.size(), 2u);
  const VariantResult& fast = mv.variants[1];
  EXPECT_FALSE(fast.stable);
  EXPECT_FALSE(fast.ok);
  EXPECT_NE(fast.status.find("derailed"), std::string::npos) << fast.status;
}

TEST(NonlinearCriticalSpeed, TrailingAmplitudeIsHalfThePeakToPeakOfItsWindow) {
  const std::vector<double> y = {0.0, 1.0, -1.0, 0.5, 0.5, 0.5};
  const std::vector<double> a = TrailingAmplitude(y, 3);
  const std::vector<double> want = {0.0, 0.5, 1.0, 1.0, 0.75, 0.0};
  ASSERT_EQ(a.size(), want.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_DOUBLE_EQ(a[i], want[i]) << i;
}

TEST(NonlinearCriticalSpeed, BadSettingsAreRefused) {
  const StabilityCase c(Bogie(), 100.0);
  const runtime::RailIrregularities none;
  SlowDecreaseSettings slow;
  slow.start_speed = 40.0;
  slow.end_speed = 50.0;
  EXPECT_THROW(SlowDecrease(c, none, slow, {}), std::invalid_argument);
  MultivariantSettings multi;
  EXPECT_THROW(Multivariant(c, none, multi, {}), std::invalid_argument);
  multi.speeds = {10.0, 5.0};
  EXPECT_THROW(Multivariant(c, none, multi, {}), std::invalid_argument);
  multi.speeds = {5.0};
  multi.last = 20.0;
  EXPECT_THROW(Multivariant(c, none, multi, {}), std::invalid_argument);
}

}  // namespace
}  // namespace flange::stability
