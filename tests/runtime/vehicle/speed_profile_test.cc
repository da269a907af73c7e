// Tests for runtime/speed_profile: the moving frame's distance, speed and
// acceleration against their closed forms.
#include "flange/runtime/vehicle/speed_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace flange::runtime {
namespace {

TEST(SpeedProfile, ConstantSpeedRunsVT) {
  const SpeedProfile p(30.0);
  EXPECT_TRUE(p.constant());
  EXPECT_DOUBLE_EQ(p.At(2.5).s, 75.0);
  EXPECT_DOUBLE_EQ(p.At(2.5).v, 30.0);
  EXPECT_DOUBLE_EQ(p.At(2.5).a, 0.0);
}

TEST(SpeedProfile, OverTimeIntegratesTheTrapezoids) {
  // 20 m/s for 1 s, up to 21 m/s over 2 s (0.5 m/s^2), then constant
  const SpeedProfile p = SpeedProfile::OverTime({0.0, 1.0, 3.0}, {20.0, 20.0, 21.0});
  EXPECT_DOUBLE_EQ(p.At(0.5).s, 10.0);
  const SpeedProfile::Point m = p.At(2.0);
  EXPECT_DOUBLE_EQ(m.v, 20.5);
  EXPECT_DOUBLE_EQ(m.a, 0.5);
  EXPECT_DOUBLE_EQ(m.s, 20.0 + 20.0 + 0.25);  // 20 t + a t^2 / 2 over the second second
  EXPECT_DOUBLE_EQ(p.At(5.0).s, 20.0 + 41.0 + 42.0);
  EXPECT_DOUBLE_EQ(p.At(5.0).a, 0.0);
}

TEST(SpeedProfile, OverDistanceMeetsItsKnotsAndDvDs) {
  // 10 m/s at 0 m to 20 m/s at 150 m: dv/ds = 1/15 1/s, reached at
  // t = ln 2 / c = 15 ln 2 s; a = c v throughout
  const SpeedProfile p = SpeedProfile::OverDistance({0.0, 150.0, 300.0}, {10.0, 20.0, 20.0});
  const double c = 10.0 / 150.0, t1 = std::log(2.0) / c;
  const SpeedProfile::Point k = p.At(t1);
  EXPECT_NEAR(k.s, 150.0, 1e-9);
  EXPECT_NEAR(k.v, 20.0, 1e-12);
  const SpeedProfile::Point mid = p.At(0.5 * t1);
  EXPECT_NEAR(mid.v, 10.0 + c * mid.s, 1e-12);  // linear in distance
  EXPECT_NEAR(mid.a, c * mid.v, 1e-12);
  EXPECT_NEAR(p.At(t1 + 2.0).s, 190.0, 1e-9);  // then 20 m/s
}

TEST(SpeedProfile, BadProfilesAreRefused) {
  EXPECT_THROW(SpeedProfile::OverTime({0.0, 1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::OverTime({1.0, 2.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::OverTime({0.0, 1.0}, {1.0, -2.0}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::OverDistance({0.0, 10.0}, {0.0, 5.0}), std::invalid_argument);  // would never start
}

}  // namespace
}  // namespace flange::runtime
