// Tests for profiles/smoothing_spline against closed forms.
#include "flange/profiles/smoothing_spline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange {
namespace {

TEST(SmoothingSpline, InterpolatesSineWithCubicAccuracy) {
  // natural cubic interpolation of sin on h = 0.1: interior error is
  // O(h^4 |f''''|/384) ~ 3e-7, derivative O(h^3) ~ 1e-4 (ends excluded,
  // where the natural condition f'' = 0 differs from sin'' )
  constexpr double kValueTol = 1e-6, kSlopeTol = 2e-4, kCurvTol = 5e-3;
  std::vector<double> y, z;
  for (int i = 0; i <= 100; ++i) {
    y.push_back(0.1 * i);
    z.push_back(std::sin(0.1 * i));
  }
  const SmoothingSpline s(y, z, 0.0);
  for (double t = 2.0; t < 8.0; t += 0.0371) {
    const SplineValue v = s.Evaluate(t);
    EXPECT_NEAR(v.f, std::sin(t), kValueTol);
    EXPECT_NEAR(v.df, std::cos(t), kSlopeTol);
    EXPECT_NEAR(v.d2f, -std::sin(t), kCurvTol);
  }
  // lambda = 0 passes through the data
  EXPECT_DOUBLE_EQ(s.Evaluate(y[37]).f, z[37]);
}

TEST(SmoothingSpline, LargeLambdaTendsToLeastSquaresLine) {
  // as lambda -> inf the minimiser has f'' = 0: the regression line
  std::vector<double> y, z;
  for (int i = 0; i < 50; ++i) {
    y.push_back(i);
    z.push_back(0.5 * i + ((i % 3) - 1.0));
  }
  double sy = 0, sz = 0, syy = 0, syz = 0;
  for (int i = 0; i < 50; ++i) {
    sy += y[i];
    sz += z[i];
    syy += y[i] * y[i];
    syz += y[i] * z[i];
  }
  const double b = (50 * syz - sy * sz) / (50 * syy - sy * sy), a = (sz - b * sy) / 50;
  const SmoothingSpline s(y, z, 1e12);
  constexpr double kTol = 1e-4;  // residual curvature at lambda = 1e12
  for (double t = 0; t <= 49; t += 3.5) EXPECT_NEAR(s.Evaluate(t).f, a + b * t, kTol);
}

TEST(SmoothingSpline, SmoothingReducesNoiseRoughness) {
  std::vector<double> y, z;
  for (int i = 0; i <= 200; ++i) {
    y.push_back(0.25 * i);
    z.push_back(0.01 * y.back() * y.back() + 0.01 * std::sin(17.0 * i));  // 10 um noise
  }
  const SmoothingSpline raw(y, z, 0.0), smooth(y, z, 1.0);
  double worst_raw = 0, worst_smooth = 0;
  for (double t = 5; t < 45; t += 0.1) {
    worst_raw = std::max(worst_raw, std::abs(raw.Evaluate(t).d2f - 0.02));
    worst_smooth = std::max(worst_smooth, std::abs(smooth.Evaluate(t).d2f - 0.02));
  }
  EXPECT_LT(worst_smooth, 0.1 * worst_raw);
}

TEST(SmoothingSpline, ExtrapolatesWithEndSlope) {
  const SmoothingSpline s({0, 1, 2, 3}, {0, 1, 2, 3}, 0.0);
  EXPECT_NEAR(s.Evaluate(5.0).f, 5.0, 1e-12);
  EXPECT_NEAR(s.Evaluate(-2.0).df, 1.0, 1e-12);
}

TEST(SmoothingSpline, RejectsBadInput) {
  EXPECT_THROW(SmoothingSpline({0, 1}, {0, 1}, 0.0), std::invalid_argument);
  EXPECT_THROW(SmoothingSpline({0, 1, 1}, {0, 1, 2}, 0.0), std::invalid_argument);
  EXPECT_THROW(SmoothingSpline({0, 1, 2}, {0, 1, 2}, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace flange
