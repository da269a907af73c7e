// Tests for runtime/force_elements: characteristics and the friction law.
#include "flange/runtime/vehicle/force_elements.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange::runtime {
namespace {

TEST(Curve, InterpolatesAndContinuesItsEndSlopes) {
  const Curve c{{-1.0, 0.0, 2.0}, {-10.0, 0.0, 40.0}};
  EXPECT_DOUBLE_EQ(c.At(-0.5), -5.0);
  EXPECT_DOUBLE_EQ(c.At(1.0), 20.0);
  EXPECT_DOUBLE_EQ(c.At(3.0), 60.0);    // the last slope, 20 per unit
  EXPECT_DOUBLE_EQ(c.At(-2.0), -20.0);  // the first slope, 10 per unit
  EXPECT_DOUBLE_EQ((Curve{{0.5}, {7.0}}.At(9.0)), 7.0);
  EXPECT_DOUBLE_EQ(Curve{}.At(1.0), 0.0);
  std::string why;
  EXPECT_FALSE((Curve{{0.0, 0.0}, {1.0, 2.0}}.IsValid(&why)));
  EXPECT_FALSE((Curve{{0.0, 1.0}, {1.0}}.IsValid(&why)));
}

TEST(FrictionElement, IsRegularisedCoulomb) {
  FrictionElement f;
  f.force = 500.0;
  f.velocity = 1e-3;
  EXPECT_NEAR(f.At(1.0), -500.0, 1e-9);  // sliding: the full force against the motion
  EXPECT_NEAR(f.At(-1.0), 500.0, 1e-9);
  EXPECT_NEAR(f.At(1e-3), -500.0 * std::tanh(1.0), 1e-12);
  EXPECT_DOUBLE_EQ(f.At(0.0), 0.0);
}

}  // namespace
}  // namespace flange::runtime
