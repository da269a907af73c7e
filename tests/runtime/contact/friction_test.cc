// Tests for runtime/friction: the transition in the contact angle and the
// sliding-velocity law f = f0 ((1 - A) exp(-B v) + A) with Table 1.3.
#include "flange/runtime/contact/friction.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange::runtime {
namespace {

TEST(Friction, LinearInTheContactAngleBetweenRunningAndSide) {
  FrictionLaw f;
  f.running = 0.4;
  f.side = 0.1;
  EXPECT_DOUBLE_EQ(f.At(0.1, 0.0), 0.4);
  EXPECT_DOUBLE_EQ(f.At(1.2, 0.0), 0.1);
  EXPECT_NEAR(f.At(0.5 * (f.angle_from + f.angle_to), 0.0), 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(f.At(-1.2, 0.0), 0.1);  // either side of the rail
}

TEST(Friction, SlidingVelocityLawAndTable13) {
  // Figure 1.104: A = 0.4, B = 0.6 s/m ("typical, dry"): f -> 0.4 f0 at high sliding
  const FrictionPreset& p = FindFrictionPreset("Typical-Dry");
  EXPECT_EQ(p.a, 0.4);
  EXPECT_EQ(p.b, 0.6);
  FrictionLaw f;
  f.running = f.side = 0.35;
  f.a = p.a;
  f.b = p.b;
  EXPECT_DOUBLE_EQ(f.At(0.0, 0.0), 0.35);
  EXPECT_NEAR(f.At(0.0, 2.0), 0.35 * (0.6 * std::exp(-1.2) + 0.4), 1e-15);
  EXPECT_NEAR(f.At(0.0, 1e3), 0.35 * 0.4, 1e-12);
  EXPECT_EQ(FrictionPresets().size(), 8u);
  EXPECT_EQ(FindFrictionPreset("sbb460-wet").b, 0.16);
  EXPECT_THROW(FindFrictionPreset("tgv-icy"), std::invalid_argument);
  f.a = 0.0;
  std::string why;
  EXPECT_FALSE(f.IsValid(&why));
}

}  // namespace
}  // namespace flange::runtime
