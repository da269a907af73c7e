// Tests for profiles/piecewise: sections and sampling.
#include "flange/profiles/piecewise.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange {
namespace {

TEST(Piecewise, ArcMatchesCircleEquationAndDerivatives) {
  const Section a = Section::Arc(-5, 5, 1.0, -20.0, 20.0, +1, "R20");
  for (double y = -5; y <= 5; y += 0.5) {
    const SplineValue v = a.Evaluate(y);
    EXPECT_NEAR((y - 1.0) * (y - 1.0) + (v.f + 20.0) * (v.f + 20.0), 400.0, 1e-9);
    // curvature of a circle is -1/R on its upper half
    EXPECT_NEAR(v.d2f / std::pow(1 + v.df * v.df, 1.5), -1.0 / 20.0, 1e-12);
  }
}

TEST(Piecewise, PolynomialDerivatives) {
  const Section p = Section::Polynomial(0, 2, {1.0, -2.0, 3.0, 0.5}, "p");
  const SplineValue v = p.Evaluate(1.5);
  EXPECT_DOUBLE_EQ(v.f, 1 - 3 + 3 * 2.25 + 0.5 * 3.375);
  EXPECT_DOUBLE_EQ(v.df, -2 + 6 * 1.5 + 1.5 * 2.25);
  EXPECT_DOUBLE_EQ(v.d2f, 6 + 3 * 1.5);
}

TEST(Piecewise, SamplingKeepsJointsAndStep) {
  const PiecewiseProfile p({Section::Line(-10, 0, 0, 0, -0.05, "a"), Section::Arc(0, 9, 0, -10, 10, +1, "b")});
  std::vector<double> y, z;
  p.Sample(0.5, y, z);
  ASSERT_GT(y.size(), 30u);
  EXPECT_EQ(y.front(), -10.0);
  EXPECT_EQ(y.back(), 9.0);
  EXPECT_NE(std::find(y.begin(), y.end(), 0.0), y.end());
  for (std::size_t i = 1; i < y.size(); ++i) {
    EXPECT_GT(y[i], y[i - 1]);
    EXPECT_LE(std::hypot(y[i] - y[i - 1], z[i] - z[i - 1]), 0.5 * 1.05);  // 5% slope-change slack
  }
}

TEST(Piecewise, RejectsGaps) {
  EXPECT_THROW(PiecewiseProfile({Section::Line(0, 1, 0, 0, 0, "a"), Section::Line(1.5, 2, 0, 0, 0, "b")}),
               std::invalid_argument);
}

}  // namespace
}  // namespace flange
