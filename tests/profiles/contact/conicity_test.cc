// Tests for contact/conicity: equivalent conicity from dr(y) by EN 15302
// integration, harmonic linearisation and the manual's weighted fit, against
// closed forms and the EN 15302 Annex E reference results.
#include "flange/contact/conicity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "flange/formats/csv_table.h"
#include "test_paths.h"

namespace flange::contact {
namespace {

RrdCurve Sampled(double (*f)(double), double half_range, double step) {
  RrdCurve c;
  const int n = static_cast<int>(std::lround(half_range / step));
  for (int i = -n; i <= n; ++i) {
    c.y_mm.push_back(i * step);
    c.dr_mm.push_back(f(i * step));
  }
  return c;
}

ConicityOptions Method(ConicityMethod m) {
  ConicityOptions o;
  o.method = m;
  return o;
}

// Midpoint quadrature of a smooth integrand converges as 1/N^2; with 4000
// points the EN 15302 integral of a cone is exact to ~1e-7 relative.
constexpr double kQuadratureTol = 1e-6;

TEST(Conicity, LinearDrGivesItsHalfSlopeAtEveryAmplitude) {
  // dr = 2 lambda y (a cone): tan(gamma_e) = lambda by every method
  const RrdCurve c = Sampled([](double y) { return 2.0 * 0.05 * y; }, 10.0, 0.1);
  for (double a : {0.5, 2.0, 4.0, 8.0}) {
    EXPECT_NEAR(EquivalentConicity(c, a).tan_gamma_e, 0.05, 0.05 * kQuadratureTol) << a;
    EXPECT_NEAR(EquivalentConicity(c, a, Method(ConicityMethod::kHarmonic)).tan_gamma_e, 0.05, 1e-9) << a;
    EXPECT_NEAR(EquivalentConicity(c, a, Method(ConicityMethod::kGauss)).tan_gamma_e, 0.05, 1e-9) << a;
  }
}

TEST(Conicity, En15302IntegrationReproducesKlingelsWavelength) {
  // Klingel: L = 2 pi sqrt(e0 r0 / lambda) for a cone
  const RrdCurve c = Sampled([](double y) { return 2.0 * (1.0 / 40.0) * y; }, 10.0, 0.1);
  const double e0 = 750.0, r0 = 460.0;
  const double klingel = 2.0 * std::numbers::pi * std::sqrt(e0 * r0 / (1.0 / 40.0));
  EXPECT_NEAR(KinematicWavelengthMm(c, 3.0, e0, r0), klingel, klingel * kQuadratureTol);
}

TEST(Conicity, ShiftedLineOscillatesAboutItsOwnCentre) {
  // dr = 1 + 0.1 y (a 2 mm diameter difference on a 1:20 cone): conicity
  // 0.05, centre where dr = 0, y = -10 mm
  const RrdCurve c = Sampled([](double y) { return 1.0 + 0.1 * y; }, 20.0, 0.1);
  const ConicityResult r = EquivalentConicity(c, 3.0);
  EXPECT_NEAR(r.tan_gamma_e, 0.05, 0.05 * kQuadratureTol);
  EXPECT_NEAR(r.centre_mm, -10.0, 1e-9);
  const ConicityResult h = EquivalentConicity(c, 3.0, Method(ConicityMethod::kHarmonic));
  EXPECT_NEAR(h.tan_gamma_e, 0.05, 1e-9);
  EXPECT_NEAR(h.centre_mm, -10.0, 1e-9);
}

TEST(Conicity, HarmonicLinearisationOfACubic) {
  // dr = 2 lambda y + k y^3: first harmonic gives lambda + 3 k a^2 / 8
  const RrdCurve c = Sampled([](double y) { return 0.1 * y + 0.002 * y * y * y; }, 10.0, 0.01);
  for (double a : {1.0, 3.0, 5.0}) {
    const double expected = 0.05 + 3.0 * 0.002 * a * a / 8.0;
    // the piecewise linear reading of the cubic costs ~ k h^2 relative
    EXPECT_NEAR(EquivalentConicity(c, a, Method(ConicityMethod::kHarmonic)).tan_gamma_e, expected, 1e-6) << a;
  }
}

TEST(Conicity, FlatDrHasNoRestoringForceAndZeroConicity) {
  const RrdCurve c = Sampled([](double) { return 0.0; }, 10.0, 0.1);
  EXPECT_EQ(EquivalentConicity(c, 2.0).tan_gamma_e, 0.0);
}

TEST(Conicity, AmplitudesOutsideTheCurveAreDomainErrors) {
  const RrdCurve c = Sampled([](double y) { return 0.1 * y; }, 3.0, 0.1);
  EXPECT_THROW(EquivalentConicity(c, 4.0), std::domain_error);
  EXPECT_THROW(EquivalentConicity(c, 4.0, Method(ConicityMethod::kHarmonic)), std::domain_error);
  EXPECT_THROW(EquivalentConicity(c, 4.0, Method(ConicityMethod::kGauss)), std::domain_error);
  // decreasing dr (negative conicity) does not restore
  const RrdCurve neg = Sampled([](double y) { return -0.1 * y; }, 10.0, 0.1);
  EXPECT_THROW(EquivalentConicity(neg, 2.0), std::domain_error);
  RrdCurve bad = c;
  bad.y_mm[3] = bad.y_mm[2];
  EXPECT_THROW(ValidateRrd(bad, "test"), std::invalid_argument);
  EXPECT_THROW(ParseConicityMethod("klingel"), std::invalid_argument);
}

TEST(Conicity, GaussFitMatchesTheManualsClosedForm) {
  // For antisymmetric dr the manual's formula
  //   lambda = int_0^dy y f dr dy / (2 int_0^dy f y^2 dy)
  // and the weighted line fit on [-dy, dy] agree.
  auto dr = [](double y) { return 0.1 * y + 0.01 * y * std::abs(y); };
  const double interval = 5.0, sigma = 2.5;
  double num = 0.0, den = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double y = (k + 0.5) * interval / n;
    const double f = std::exp(-0.5 * y * y / (sigma * sigma));
    num += y * f * dr(y);
    den += 2.0 * f * y * y;
  }
  std::vector<double> ys, vs;
  for (int k = -5000; k <= 5000; ++k) {
    ys.push_back(k * interval / 5000.0);
    vs.push_back(dr(ys.back()));
  }
  EXPECT_NEAR(0.5 * GaussSlope(ys, vs, interval, sigma), num / den, 1e-6);
}

// EN 15302 Annex E reference results (tan gamma_e at 1.0, 1.5, ..., 6.0 mm)
// for the nine benchmark dr(y) functions, as tabulated with the curves in
// criogenox/B_ECC (ben_E*.dat, MIT licence; the numbers are the standard's).
const double kAnnexE[9][11] = {
    {0.125, 0.139, 0.155, 0.171, 0.188, 0.202, 0.216, 0.234, 0.254, 0.277, 0.303},
    {0.025, 0.025, 0.025, 0.025, 0.058, 0.189, 0.241, 0.267, 0.283, 0.293, 0.302},
    {0.025, 0.025, 0.025, 0.025, 0.245, 0.308, 0.319, 0.315, 0.306, 0.295, 0.284},
    {0.000, 0.000, 0.293, 0.458, 0.489, 0.490, 0.485, 0.479, 0.475, 0.463, 0.447},
    {0.280, 0.276, 0.272, 0.266, 0.261, 0.262, 0.269, 0.280, 0.307, 0.347, 0.395},
    {0.660, 0.472, 0.376, 0.317, 0.278, 0.249, 0.227, 0.213, 0.295, 0.357, 0.409},
    {0.712, 0.491, 0.381, 0.314, 0.270, 0.238, 0.217, 0.271, 0.275, 0.384, 0.421},
    {0.780, 0.540, 0.418, 0.343, 0.449, 0.475, 0.479, 0.470, 0.458, 0.449, 0.497},
    {0.137, 0.117, 0.104, 0.094, 0.132, 0.191, 0.225, 0.250, 0.271, 0.290, 0.307},
};

TEST(Conicity, En15302AnnexEBenchmarkCurves) {
  // The reference results are printed to 3 decimals and were computed from
  // the reference profiles, not from these 0.1 mm dr tables; EN 15302
  // Annex F accepts tools within 0.05. Integrating the tables we measured
  // at most 0.0006 off for the equal-diameter cases (E1-E4, E9) and 0.0062
  // for the 2 mm diameter-difference cases E5-E8 (E5 at 1.5 mm, where its
  // dr table is most jagged). E5-E7's tables end before their 5.5-6 mm
  // oscillations do.
  constexpr double kEqualDiameterTol = 0.002;
  constexpr double kDiameterDifferenceTol = 0.008;
  double worst[2] = {0.0, 0.0};
  for (int k = 0; k < 9; ++k) {
    const std::string file = flange::testing::ReferenceDir() + "/en15302-rrd/case_E" + std::to_string(k + 1) + ".csv";
    const CsvTable t = ReadCsvTable(file, {"y_mm", "dr_mm"});
    const RrdCurve c{t.Column("y_mm", file), t.Column("dr_mm", file)};
    const bool asym = k >= 4 && k <= 7;
    for (int i = 0; i < 11; ++i) {
      const double a = 1.0 + 0.5 * i;
      try {
        const double got = EquivalentConicity(c, a).tan_gamma_e;
        EXPECT_NEAR(got, kAnnexE[k][i], asym ? kDiameterDifferenceTol : kEqualDiameterTol)
            << "E" << k + 1 << " a=" << a;
        worst[asym] = std::max(worst[asym], std::abs(got - kAnnexE[k][i]));
      } catch (const std::domain_error&) {
        EXPECT_TRUE(k >= 4 && k <= 6 && a >= 5.5) << "E" << k + 1 << " a=" << a << " not evaluable";
      }
    }
  }
  std::printf("Annex E: largest deviation %.4f (equal diameters), %.4f (diameter difference)\n", worst[0], worst[1]);
}

}  // namespace
}  // namespace flange::contact
