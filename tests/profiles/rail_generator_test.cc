// Tests for profiles/rail_generator: the solved geometry satisfies the
// projection equations of §1.4.1.1.4 and is tangent-continuous.
#include "flange/profiles/rail_generator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flange/formats/error.h"

namespace flange {
namespace {

RailParameters R65Like() {
  RailParameters p;  // a wide-crown head (R500 / R80 / R15, 75 mm)
  p.r1_mm = 500;
  p.r2_mm = 80;
  p.r3_mm = 15;
  p.d_mm = 30;
  p.alpha = std::atan(1.0 / 20.0);
  p.beta = std::atan(1.0 / 4.0);
  p.D_mm = 75;
  p.H_mm = 45;
  return p;
}

TEST(RailGenerator, SolutionSatisfiesBothProjectionEquations) {
  constexpr double kTol = 1e-9;  // mm, closed-form solution
  for (const RailParameters& p : {RailParameters{}, R65Like()}) {
    const RailGeometry g = SolveRail(p);
    const double a = p.alpha;
    EXPECT_NEAR((p.r1_mm - p.r2_mm) * std::sin(g.alpha1) + (p.r2_mm - p.r3_mm) * std::sin(g.alpha2) +
                    p.r3_mm * std::cos(a) + g.h_mm * std::tan(a),
                p.D_mm / 2, kTol);
    EXPECT_NEAR(p.r1_mm -
                    ((p.r1_mm - p.r2_mm) * std::cos(g.alpha1) + (p.r2_mm - p.r3_mm) * std::cos(g.alpha2) +
                     p.r3_mm * std::sin(a)) +
                    g.h_mm,
                p.H_mm - p.D_mm / 2 * std::tan(p.beta), kTol);
    EXPECT_NEAR(g.yD, p.D_mm / 2, kTol);
    EXPECT_NEAR(g.yA, p.d_mm / 2, kTol);
  }
}

TEST(RailGenerator, HeadIsSymmetricAndTangentContinuous) {
  constexpr double kValueTol = 1e-9, kSlopeTol = 1e-9;
  const PiecewiseProfile p = BuildRail(R65Like());
  const auto& s = p.sections();
  for (std::size_t i = 1; i < s.size(); ++i) {
    const SplineValue l = s[i - 1].Evaluate(s[i].y0), r = s[i].Evaluate(s[i].y0);
    EXPECT_NEAR(l.f, r.f, kValueTol) << s[i].label;
    EXPECT_NEAR(l.df, r.df, kSlopeTol) << s[i].label;
  }
  for (double y = 0; y < p.y_max(); y += 0.37) EXPECT_NEAR(p.Evaluate(y).f, p.Evaluate(-y).f, 1e-12);
  EXPECT_NEAR(p.Evaluate(0).f, 0.0, 1e-12);  // SCR origin at the head top
  // flank slope is 1 / tan(alpha) = 20
  EXPECT_NEAR(p.Evaluate(p.y_max() - 0.1).df, -20.0, 1e-9);
}

TEST(RailGenerator, ImpossibleParametersAreRejectedWithTheReason) {
  RailParameters p;
  p.H_mm = 5;  // far too shallow for R80 + R13
  EXPECT_THROW(SolveRail(p), std::invalid_argument);
  p = RailParameters{};
  p.r2_mm = 400;  // R2 > R1
  std::string err;
  EXPECT_FALSE(p.IsValid(&err));
  EXPECT_NE(err.find("R1 > R2"), std::string::npos);
}

TEST(RailGenerator, AnglesInRadiansOrOneToN) {
  EXPECT_DOUBLE_EQ(ParseAngle("1:20", "a"), std::atan(0.05));
  EXPECT_DOUBLE_EQ(ParseAngle("0.025", "a"), 0.025);
  EXPECT_THROW(ParseAngle("1:0", "a"), InputError);
  EXPECT_THROW(ParseAngle("steep", "a"), InputError);
}

}  // namespace
}  // namespace flange
