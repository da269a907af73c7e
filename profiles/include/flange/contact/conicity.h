// Equivalent conicity tan(gamma_e) from a rolling radius difference curve
// dr(y) (§1.3.1.1.3.1, EN 15302).
//
// Methods:
//  - kEn15302: integration of the nonlinear kinematic equation
//    y'' = -dr(y) / (2 e0 r0) (EN 15302 Annex B). For amplitude a the motion
//    runs between y1 and y2 = y1 + 2a with integral(dr, y1, y2) = 0 (so
//    asymmetric pairs with dr(0) != 0 oscillate about their own centre); the
//    wavelength is L = 2 sqrt(e0 r0) integral(dy / sqrt(W(y)), y1, y2) with
//    W(y) = integral(dr, y, y2), and tan(gamma_e) = e0 r0 (2 pi / L)^2
//    (Klingel), which no longer depends on e0 r0.
//  - kHarmonic: harmonic linearisation (first-harmonic describing function)
//    about the centre c where the mean of dr(c + a sin phi) vanishes:
//    tan(gamma_e) = integral(dr(c + a sin phi) sin phi, 0, 2 pi) / (2 pi a).
//  - kGauss: the manual's weighted least squares, dr(y) ~ c + 2 lambda y on
//    [-a, a] with a normal weight of standard deviation sigma (the manual
//    writes it on [0, a] for antisymmetric dr, which gives the same lambda).
// dr(y) is read as a piecewise linear curve; y and dr in mm.
#pragma once
#include <string>
#include <vector>

namespace flange::contact {

struct RrdCurve {
  std::vector<double> y_mm;   // lateral displacement, strictly increasing
  std::vector<double> dr_mm;  // rolling radius difference r_left - r_right
};

// Throws std::invalid_argument naming `what` unless the curve has >= 3
// finite points with y strictly increasing.
void ValidateRrd(const RrdCurve& curve, const std::string& what);

// Linear interpolation of dr at y (y inside the curve's range).
double RrdAt(const RrdCurve& curve, double y_mm);

enum class ConicityMethod { kEn15302, kHarmonic, kGauss };
ConicityMethod ParseConicityMethod(const std::string& name);  // en15302 | harmonic | gauss
const char* ConicityMethodName(ConicityMethod method);

struct ConicityOptions {
  ConicityMethod method = ConicityMethod::kEn15302;
  double sigma_mm = 2.5;         // kGauss: standard deviation of the weight
  int quadrature_points = 4000;  // kEn15302 / kHarmonic: midpoint-rule points
};

struct ConicityResult {
  double amplitude_mm = 0;
  double tan_gamma_e = 0;
  double centre_mm = 0;           // centre of the oscillation (y1 + y2) / 2
  double y1_mm = 0, y2_mm = 0;    // turning points (kEn15302), c -+ a otherwise
  double half_wave_integral = 0;  // kEn15302: integral(dy / sqrt(W)), dimensionless
};

// Throws std::domain_error when the amplitude cannot be evaluated on this
// curve (the motion leaves the data range, or dr does not restore).
ConicityResult EquivalentConicity(const RrdCurve& curve, double amplitude_mm, const ConicityOptions& options = {});

// Kinematic wavelength (mm) by the EN 15302 integration; e0 = half the
// distance between contact points, r0 the nominal rolling radius, both mm.
double KinematicWavelengthMm(const RrdCurve& curve, double amplitude_mm, double e0_mm, double r0_mm);

// Slope of the normal-weighted least-squares line through v(y) on
// [-interval, interval] (the manual's formula (1.1) generalised to any
// curve): for dr(y) it is 2 lambda, for E(y) it is epsilon.
double GaussSlope(const std::vector<double>& y_mm, const std::vector<double>& v, double interval_mm, double sigma_mm);

// Amplitudes from `from` up in `step` (mm) as far as the curve allows for
// the method (at most to_mm).
std::vector<double> AmplitudeRange(const RrdCurve& curve, double from_mm, double to_mm, double step_mm);

}  // namespace flange::contact
