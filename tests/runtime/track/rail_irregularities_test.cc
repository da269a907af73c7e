// Tests for runtime/rail_irregularities: values and slopes of the rails
// under a wheel between the file's samples.
#include "flange/runtime/track/rail_irregularities.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange::runtime {
namespace {

constexpr double kPi = 3.141592653589793;

IrregularityFileData Sine(double wavelength, double amplitude, double step, double length) {
  IrregularityFileData d;
  for (double s = 0.0; s <= length + 1e-9; s += step) {
    const double v = amplitude * std::sin(2.0 * kPi * s / wavelength);
    d.s.push_back(s);
    d.vertical_left.push_back(v);
    d.vertical_right.push_back(-v);
    d.lateral_left.push_back(2.0 * v);
    d.lateral_right.push_back(0.5 * v);
  }
  return d;
}

TEST(RailIrregularities, NoneIsZero) {
  const RailIrregularities r;
  EXPECT_TRUE(r.empty());
  EXPECT_EQ(r.At(12.0).z[0], 0.0);
}

TEST(RailIrregularities, FollowsASampledSineWithItsSlope) {
  // 3 m wavelength sampled every 0.25 m (12 per wave, the shortest ERRI
  // wavelength at the default step). Catmull-Rom: the node slopes are
  // central differences, low by 1 - sin(kh)/(kh) = 4.5 % at kh = pi/6;
  // measured 0.24 % of the amplitude and 4.5 % of the slope amplitude,
  // allowed 0.5 % and 5 %
  const double a = 1e-3, L = 3.0, k = 2.0 * kPi / L;
  const RailIrregularities r(Sine(L, a, 0.25, 60.0), 1.0);
  double worst_v = 0.0, worst_s = 0.0;
  for (double s = 3.0; s < 57.0; s += 0.0371) {
    const RailOffsets o = r.At(s);
    worst_v = std::max(worst_v, std::abs(o.z[0] - a * std::sin(k * s)));
    worst_s = std::max(worst_s, std::abs(o.z_slope[0] - a * k * std::cos(k * s)));
    EXPECT_DOUBLE_EQ(o.z[1], -o.z[0]);
    EXPECT_NEAR(o.y[0], 2.0 * o.z[0], 1e-18);
    EXPECT_NEAR(o.y_slope[1], 0.5 * o.z_slope[0], 1e-15);
  }
  EXPECT_LT(worst_v, 0.005 * a);
  EXPECT_LT(worst_s, 0.05 * a * k);
}

TEST(RailIrregularities, SamplesAreExactAndTheCurveIsContinuous) {
  const RailIrregularities r(Sine(10.0, 2e-3, 0.5, 20.0), 0.5);
  EXPECT_NEAR(r.At(2.5).z[0], 0.5 * 2e-3 * std::sin(2.0 * kPi * 0.25), 1e-15);
  // value and slope continuous across a sample
  const RailOffsets below = r.At(5.0 - 1e-9), above = r.At(5.0 + 1e-9);
  EXPECT_NEAR(below.z[0], above.z[0], 1e-11);
  EXPECT_NEAR(below.z_slope[0], above.z_slope[0], 1e-9);
  // outside the file: no irregularity
  EXPECT_EQ(r.At(-1.0).z[0], 0.0);
  EXPECT_EQ(r.At(21.0).y[0], 0.0);
}

}  // namespace
}  // namespace flange::runtime
