// Tests for runtime/hertz and runtime/kalker_coefficients: elliptic
// integrals at known values, Hertz coefficients against their published
// table, the sphere-on-plane closed form, and Kalker's Table E.3.
#include "flange/runtime/hertz.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flange/runtime/kalker_coefficients.h"

namespace flange::runtime {
namespace {

TEST(Elliptic, KnownValues) {
  EXPECT_DOUBLE_EQ(EllipticK(0.0), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(EllipticE(0.0), std::numbers::pi / 2);
  // k = 1/sqrt(2): K = Gamma(1/4)^2 / (4 sqrt(pi)), E = K/2 + pi / (4 K)
  const double K = std::pow(std::tgamma(0.25), 2) / (4.0 * std::sqrt(std::numbers::pi));
  EXPECT_NEAR(EllipticK(1.0 / std::sqrt(2.0)), K, 1e-14);
  EXPECT_NEAR(EllipticE(1.0 / std::sqrt(2.0)), K / 2 + std::numbers::pi / (4 * K), 1e-14);
}

TEST(Hertz, CoefficientsMatchThePublishedTable) {
  // Hertz coefficients m, n versus theta (Timoshenko & Goodier; reproduced
  // in most wheel-rail texts), given to 3 decimals
  struct Row {
    double deg, m, n;
  };
  const Row rows[] = {{90, 1.000, 1.000}, {60, 1.486, 0.717}, {30, 2.731, 0.493}};
  for (const Row& r : rows) {
    double m, n;
    HertzCoefficients(r.deg * std::numbers::pi / 180.0, &m, &n);
    EXPECT_NEAR(m, r.m, 1.5e-3) << r.deg;
    EXPECT_NEAR(n, r.n, 1.5e-3) << r.deg;
  }
}

TEST(Hertz, FastTableMatchesTheExactSolution) {
  for (double ratio : {1.0, 1.3, 2.0, 7.5, 40.0, 900.0, 5e4}) {
    const double theta = std::acos((ratio - 1.0) / (ratio + 1.0));
    double m, n, mf, nf;
    if (ratio > 1.0) HertzCoefficients(theta, &m, &n);
    else m = n = 1.0;
    HertzCoefficientsFast(ratio, &mf, &nf);
    EXPECT_NEAR(mf / m, 1.0, 2e-6) << ratio;
    EXPECT_NEAR(nf / n, 1.0, 2e-6) << ratio;
    // the approach uses K(e) from the same table: delta = p0 b K(e) / E*,
    // 1/E* = 2 (1 - nu^2) / E, with e from the exact m, n
    const Material mat;
    const double A = 1.0, B = ratio, N = 5e4;
    const HertzPatch p = Hertz(A, B, N, mat);
    const double e = std::sqrt(1.0 - (n / m) * (n / m));
    const double exact = p.max_pressure * p.b * EllipticK(e) * 2.0 * (1.0 - mat.poisson * mat.poisson) / mat.young;
    EXPECT_NEAR(p.penetration / exact, 1.0, 2e-6) << ratio;
  }
}

TEST(Hertz, SphereOnPlaneClosedForm) {
  // R = 0.46 m sphere on a plane: a^3 = 3 N R / (4 E*), delta = a^2 / R
  Material mat;
  const double R = 0.46, N = 1e5;
  const HertzPatch p = Hertz(1.0 / (2 * R), 1.0 / (2 * R), N, mat);
  const double estar = mat.young / (2.0 * (1.0 - mat.poisson * mat.poisson));
  const double a = std::cbrt(3.0 * N * R / (4.0 * estar));
  EXPECT_NEAR(p.a, a, 1e-12);
  EXPECT_NEAR(p.b, a, 1e-12);
  EXPECT_NEAR(p.penetration, a * a / R, 1e-12);
  EXPECT_NEAR(p.max_pressure, 3 * N / (2 * std::numbers::pi * a * a), 1e-3);
}

TEST(Hertz, WheelOnRailPatchIsWiderAcross) {
  // r0 0.46 m wheel on a 300 mm crown, flat tread: A = 1/(2 r0), B = 1/(2 * 0.3)
  const HertzPatch p = Hertz(1.0 / 0.92, 1.0 / 0.6, 1e5);
  EXPECT_GT(p.a, p.b);  // the smaller curvature sum (rolling direction) carries the major axis
  EXPECT_THROW(Hertz(-1.0, 1.0, 1e5), std::invalid_argument);
  EXPECT_THROW(Hertz(1.0, 1.0, 0.0), std::invalid_argument);
}

TEST(Kalker, TableE3AtItsGridPoints) {
  // circular patch, nu = 0.25: 4.12, 3.67, 1.47 (Kalker 1967, Table E.3)
  const KalkerCoefficients c = Kalker(1.0, 0.25);
  EXPECT_NEAR(c.c11, 4.12, 1e-12);
  EXPECT_NEAR(c.c22, 3.67, 1e-12);
  EXPECT_NEAR(c.c23, 1.47, 1e-12);
  const KalkerCoefficients s = Kalker(0.5, 0.0);  // a/b = 0.5
  EXPECT_NEAR(s.c11, 2.88, 1e-12);
  EXPECT_NEAR(s.c23, 0.827, 1e-12);
  const KalkerCoefficients w = Kalker(1.0 / 0.3, 0.5);  // b/a = 0.3
  EXPECT_NEAR(w.c11, 7.34, 1e-12);
  EXPECT_NEAR(w.c22, 7.51, 1e-12);
  EXPECT_NEAR(w.c23, 5.01, 1e-12);
  // between rows: linear in g
  EXPECT_NEAR(Kalker(0.45, 0.25).c22, 0.5 * (2.88 + 3.01), 1e-12);
}

TEST(Kalker, AsymptotesJoinTheTable) {
  // Kalker's slender-ellipse asymptotes against the first table row
  // (g = 0.1): C11 = pi^2 / (4 (1 - nu)), C22 = pi^2 / 4 for a/b -> 0
  const KalkerCoefficients t = Kalker(0.1, 0.25), s = Kalker(0.0999, 0.25);
  EXPECT_NEAR(s.c11, std::pow(std::numbers::pi, 2) / 3.0, 1e-12);
  EXPECT_NEAR(s.c11, t.c11, 0.025);  // 3.290 vs 3.31
  EXPECT_NEAR(s.c22, t.c22, 0.06);   // 2.467 vs 2.52
  EXPECT_NEAR(s.c23, t.c23, 0.03);
  EXPECT_THROW(Kalker(0.0, 0.25), std::invalid_argument);
  EXPECT_THROW(Kalker(1.0, 0.6), std::invalid_argument);
}

}  // namespace
}  // namespace flange::runtime
