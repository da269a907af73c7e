// Tests for profiles/standard/s1002: the generator against the EN 13715
// equations written out independently here, joint continuity and the
// nominal flange dimensions.
#include <gtest/gtest.h>

#include <cmath>

#include "flange/profiles/flange_dimensions.h"
#include "flange/profiles/profile.h"
#include "flange/profiles/standard.h"

namespace flange {
namespace {

// EN 13715 S1002 in its own coordinates: F(S), S toward the field side,
// F toward the flange tip (the standard's table of sections A-H).
double F(double S) {
  if (S >= 32.15796) return 1.364323640 - 0.066666667 * S;
  if (S >= -26.0) {
    return 0.0 - 3.358537058e-02 * S + 1.565681624e-03 * std::pow(S, 2) - 2.810427944e-05 * std::pow(S, 3) +
           5.844240864e-08 * std::pow(S, 4) - 1.562379023e-08 * std::pow(S, 5) + 5.309217349e-15 * std::pow(S, 6) -
           5.957839843e-12 * std::pow(S, 7) + 2.646656573e-13 * std::pow(S, 8);
  }
  if (S >= -35.0) {
    return -4.320221063e+03 - 1.038384026e+03 * S - 1.065501873e+02 * std::pow(S, 2) - 6.051367875 * std::pow(S, 3) -
           2.054332446e-01 * std::pow(S, 4) - 4.169739389e-03 * std::pow(S, 5) - 4.687195829e-05 * std::pow(S, 6) -
           2.252755540e-07 * std::pow(S, 7);
  }
  if (S >= -38.426669071) return 16.446 - std::sqrt(13.0 * 13.0 - std::pow(S + 26.210665, 2));
  if (S >= -39.764473993) return -93.576667419 - 2.747477419 * S;
  if (S >= -49.662510381) return 8.834924130 + std::sqrt(20.0 * 20.0 - std::pow(S + 58.558326413, 2));
  if (S >= -62.764705882) return 16.0 + std::sqrt(12.0 * 12.0 - std::pow(S + 55.0, 2));
  return 9.519259302 + std::sqrt(20.5 * 20.5 - std::pow(S + 49.5, 2));
}

TEST(S1002, DefinitionEqualsTheStandardEquationsInScw) {
  // SCW: y = -S (toward the flange), z = -F (up). Both evaluate the same
  // closed forms, so agreement is to rounding (1e-9 mm).
  constexpr double kTol = 1e-9;
  const PiecewiseProfile p = S1002Definition();
  for (double y = -60.0; y <= 69.9; y += 0.0173) EXPECT_NEAR(p.Evaluate(y).f, -F(-y), kTol) << y;
}

TEST(S1002, JointsAreContinuousInValueAndSlope) {
  // The published coefficients carry 9-10 significant digits on terms up
  // to 4320 (section C), so the sections meet only to that precision:
  // measured gaps are 3.7e-5 mm (B/C) and 1.2e-4 mm (C/D).
  constexpr double kValueTol = 2e-4, kSlopeTol = 1e-3;
  const PiecewiseProfile p = S1002Definition();
  const auto& s = p.sections();
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double y = s[i].y0;
    const SplineValue l = s[i - 1].Evaluate(y), r = s[i].Evaluate(y);
    EXPECT_NEAR(l.f, r.f, kValueTol) << "joint " << s[i - 1].label << "/" << s[i].label;
    EXPECT_NEAR(l.df, r.df, kSlopeTol) << "joint " << s[i - 1].label << "/" << s[i].label;
  }
}

TEST(S1002, RunningCircleTreadAndFlangeTip) {
  const PiecewiseProfile p = S1002Definition();
  EXPECT_NEAR(p.Evaluate(0.0).f, 0.0, 1e-12);              // origin on the running circle
  EXPECT_NEAR(p.Evaluate(-45.0).df, -0.066666667, 1e-12);  // section A: the 1:15 outer tread as published
  EXPECT_NEAR(p.Evaluate(55.0).f, -28.0, 1e-9);            // section G bottom: flange tip 28 mm
}

TEST(S1002, FlangeDimensionsAreNominal) {
  // EN 13715 S1002 with 32.5 mm flange: Sd 32.5, Sh 28, qR 10.8 (EN 15313).
  // The sampled spline (0.25 mm) reproduces them to 0.01 mm.
  constexpr double kTol = 0.01;
  const Profile w(MakeStandardProfile("s1002"));
  const FlangeDimensions d = ComputeFlangeDimensions(w);
  EXPECT_NEAR(d.sd_mm, 32.5, kTol);
  EXPECT_NEAR(d.sh_mm, 28.0, kTol);
  EXPECT_NEAR(d.qr_mm, 10.8, kTol);
  // and the written profile carries them in its header
  const ProfileData data = MakeStandardProfile("s1002");
  EXPECT_EQ(data.meta.Get("flange_sd_mm"), "32.500");
  EXPECT_EQ(data.meta.Get("flange_sh_mm"), "28.000");
}

TEST(S1002, SampledSplineFollowsTheDefinition) {
  // interpolating spline through 0.25 mm samples: value within 1 um, and
  // curvature of the flange root arc D (R13) within 2 %
  const Profile w(MakeStandardProfile("s1002"));
  const PiecewiseProfile p = S1002Definition();
  for (double y = -59.0; y < 69.0; y += 0.11) EXPECT_NEAR(w.Z(y), p.Evaluate(y).f, 1e-3) << y;
  EXPECT_NEAR(w.Curvature(36.5), -1.0 / 13.0, 0.02 / 13.0);  // root R13: z'' < 0
  EXPECT_NEAR(w.Curvature(56.0), 1.0 / 12.0, 0.02 / 12.0);   // G: flange tip R12
}

}  // namespace
}  // namespace flange
