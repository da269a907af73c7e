// Tests for runtime/hertz and runtime/kalker_coefficients: elliptic
// integrals at known values, Hertz coefficients against their published
// table, the elliptic and the sphere-on-plane closed forms, and Kalker's
// Table E.3 (C11, C22, C23, C33).
#include "flange/runtime/contact/hertz.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flange/runtime/contact/kalker_coefficients.h"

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

TEST(Hertz, EllipticPatchAgainstTheClosedFormOfTheEllipsoidalPressure) {
  // Johnson, Contact Mechanics, eqs. (3.61)-(3.63) and (4.41): the pressure
  // p0 sqrt(1 - x^2/a^2 - y^2/b^2) on an ellipse a > b (e^2 = 1 - b^2/a^2)
  // displaces the surfaces by (L - M x^2 - N y^2) / (pi E*), with
  //   L = pi p0 b K(e), M = pi p0 b (K - E) / (e^2 a^2),
  //   N = pi p0 b ((a^2/b^2) E - K) / (e^2 a^2),
  // so the gap A x^2 + B y^2 closes for A = M / (pi E*), B = N / (pi E*),
  // at the approach delta = L / (pi E*). Chosen a, b and N give A, B and
  // delta; Hertz() must give a, b, delta and p0 back. 1/E* = 2 (1 - nu^2)/E.
  const Material mat;
  const double estar = mat.young / (2.0 * (1.0 - mat.poisson * mat.poisson));
  struct Case {
    double a, b, load;
  };
  for (const Case& c :
       {Case{6e-3, 4e-3, 8e4}, Case{9e-3, 3e-3, 1.2e5}, Case{5e-3, 4.9e-3, 5e4}, Case{20e-3, 1e-3, 2e4}}) {
    const double e = std::sqrt(1.0 - (c.b / c.a) * (c.b / c.a));
    const double K = EllipticK(e), E = EllipticE(e);
    const double p0 = 3.0 * c.load / (2.0 * std::numbers::pi * c.a * c.b);
    const double A = p0 * c.b * (K - E) / (e * e * c.a * c.a) / estar;
    const double B = p0 * c.b * ((c.a * c.a) / (c.b * c.b) * E - K) / (e * e * c.a * c.a) / estar;
    const double delta = p0 * c.b * K / estar;
    const HertzPatch p = Hertz(A, B, c.load, mat);
    // the fast coefficient table is exact to 2e-6 (FastTableMatchesTheExactSolution)
    EXPECT_NEAR(p.a / c.a, 1.0, 3e-6) << c.a / c.b;
    EXPECT_NEAR(p.b / c.b, 1.0, 3e-6) << c.a / c.b;
    EXPECT_NEAR(p.penetration / delta, 1.0, 5e-6) << c.a / c.b;
    EXPECT_NEAR(p.max_pressure / p0, 1.0, 1e-5) << c.a / c.b;
    // swapping the curvatures turns the patch: the major axis follows the smaller curvature
    const HertzPatch q = Hertz(B, A, c.load, mat);
    EXPECT_NEAR(q.a / c.b, 1.0, 3e-6);
    EXPECT_NEAR(q.b / c.a, 1.0, 3e-6);
  }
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

TEST(Kalker, SpinMomentColumnC33AtItsGridPoints) {
  // Table E.3's C33 column (nu = 0, 0.25, 0.5) at a few rows of each half
  struct Row {
    double a_over_b, nu, c33;
  };
  const Row rows[] = {{0.1, 0.0, 6.42},        {0.1, 0.25, 8.28},       {0.5, 0.25, 1.93},
                      {0.8, 0.5, 1.42},        {1.0, 0.0, 1.21},        {1.0, 0.25, 1.19},
                      {1.0, 0.5, 1.16},        {1.0 / 0.9, 0.25, 1.11}, {1.0 / 0.5, 0.0, 0.958},
                      {1.0 / 0.5, 0.5, 0.650}, {1.0 / 0.3, 0.25, 0.674}};
  for (const Row& r : rows) EXPECT_NEAR(Kalker(r.a_over_b, r.nu).c33, r.c33, 1e-12) << r.a_over_b << " " << r.nu;
  // C33 falls steadily with a/b through the circle (rows of both halves meet at g = 1)
  double previous = 1e9;
  for (double g = 0.1; g <= 10.0; g *= 1.05) {
    const double c = Kalker(g, 0.25).c33;
    EXPECT_LT(c, previous) << g;
    previous = c;
  }
}

TEST(Kalker, SteelsPoissonRatioIsInterpolatedBetweenThePublishedColumns) {
  // Table E.3 has columns for nu = 0, 0.25 and 0.5 only; nu = 0.28 (steel)
  // is the quadratic through the three. At the circle, by hand:
  // L0 = (0.28-0.25)(0.28-0.5)/((0-0.25)(0-0.5)) = -0.0528,
  // L1 = 0.28 (0.28-0.5)/(0.25 (0.25-0.5)) = 0.9856, L2 = 0.28 (0.03)/(0.5 0.25) = 0.0672.
  const double l0 = -0.0528, l1 = 0.9856, l2 = 0.0672;
  const KalkerCoefficients c = Kalker(1.0, 0.28);
  EXPECT_NEAR(c.c11, l0 * 3.40 + l1 * 4.12 + l2 * 5.20, 1e-12);
  EXPECT_NEAR(c.c22, l0 * 3.40 + l1 * 3.67 + l2 * 3.98, 1e-12);
  EXPECT_NEAR(c.c23, l0 * 1.33 + l1 * 1.47 + l2 * 1.63, 1e-12);
  EXPECT_NEAR(c.c33, l0 * 1.21 + l1 * 1.19 + l2 * 1.16, 1e-12);
  // and lies between the 0.25 and 0.5 columns, nearer 0.25, on every row
  for (double g : {0.1, 0.3, 0.7, 1.0, 1.0 / 0.7, 1.0 / 0.3, 10.0}) {
    const KalkerCoefficients k25 = Kalker(g, 0.25), k28 = Kalker(g, 0.28), k50 = Kalker(g, 0.5);
    for (auto f :
         {&KalkerCoefficients::c11, &KalkerCoefficients::c22, &KalkerCoefficients::c23, &KalkerCoefficients::c33}) {
      const double t = (k28.*f - k25.*f) / (k50.*f - k25.*f);
      EXPECT_GT(t, 0.0) << g;
      EXPECT_LT(t, 0.25) << g;
    }
  }
}

TEST(Kalker, AsymptotesJoinTheTable) {
  // Kalker's slender-ellipse asymptotes against the first table row
  // (g = 0.1): C11 = pi^2 / (4 (1 - nu)), C22 = pi^2 / 4 for a/b -> 0
  const KalkerCoefficients t = Kalker(0.1, 0.25), s = Kalker(0.0999, 0.25);
  EXPECT_NEAR(s.c11, std::pow(std::numbers::pi, 2) / 3.0, 1e-12);
  EXPECT_NEAR(s.c11, t.c11, 0.025);  // 3.290 vs 3.31
  EXPECT_NEAR(s.c22, t.c22, 0.06);   // 2.467 vs 2.52
  EXPECT_NEAR(s.c23, t.c23, 0.03);
  // C33 = pi^2 / (16 (1 - nu) g): 8.22 against the row's 8.28
  EXPECT_NEAR(s.c33, std::pow(std::numbers::pi, 2) / (16.0 * 0.75 * 0.0999), 1e-12);
  EXPECT_NEAR(s.c33 / t.c33, 1.0, 0.01);
  EXPECT_THROW(Kalker(0.0, 0.25), std::invalid_argument);
  EXPECT_THROW(Kalker(1.0, 0.6), std::invalid_argument);
}

}  // namespace
}  // namespace flange::runtime
