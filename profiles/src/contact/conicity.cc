#include "flange/contact/conicity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "flange/contact/fit.h"
#include "flange/formats/text_fields.h"

namespace flange::contact {
namespace {

// Cumulative integral of the piecewise linear dr at the nodes.
std::vector<double> Cumulative(const RrdCurve& c) {
  std::vector<double> s(c.y_mm.size(), 0.0);
  for (std::size_t i = 1; i < s.size(); ++i)
    s[i] = s[i - 1] + 0.5 * (c.dr_mm[i] + c.dr_mm[i - 1]) * (c.y_mm[i] - c.y_mm[i - 1]);
  return s;
}

// integral of dr from y_min to y, exact for the piecewise linear curve
double Integral(const RrdCurve& c, const std::vector<double>& cum, double y) {
  const auto it = std::upper_bound(c.y_mm.begin(), c.y_mm.end(), y);
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - c.y_mm.begin(), 1)) - 1;
  i = std::min(i, c.y_mm.size() - 2);
  const double h = y - c.y_mm[i];
  const double slope = (c.dr_mm[i + 1] - c.dr_mm[i]) / (c.y_mm[i + 1] - c.y_mm[i]);
  return cum[i] + h * (c.dr_mm[i] + 0.5 * slope * h);
}

// bisection for an increasing function f on [lo, hi] with f(lo) <= 0 <= f(hi)
template <typename F>
double Bisect(F f, double lo, double hi) {
  for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ConicityResult En15302(const RrdCurve& c, double a, int n) {
  const std::vector<double> cum = Cumulative(c);
  const double lo = c.y_mm.front(), hi = c.y_mm.back() - 2.0 * a;
  if (hi <= lo) throw std::domain_error("amplitude " + FormatNumber(a, 3) + " mm exceeds half the dr(y) range");
  // turning points: integral(dr, y1, y1 + 2a) = 0
  auto g = [&](double y1) { return Integral(c, cum, y1 + 2.0 * a) - Integral(c, cum, y1); };
  if (g(lo) > 0.0 || g(hi) < 0.0)
    throw std::domain_error("amplitude " + FormatNumber(a, 3) + " mm: the oscillation leaves the dr(y) data range");
  ConicityResult r;
  r.amplitude_mm = a;
  r.y1_mm = Bisect(g, lo, hi);
  r.y2_mm = r.y1_mm + 2.0 * a;
  r.centre_mm = 0.5 * (r.y1_mm + r.y2_mm);
  // y = y1 + a (1 - cos theta) removes the 1/sqrt end singularities
  const double top = Integral(c, cum, r.y2_mm);
  double scale = 0.0;  // size of W for the tests below (mm^2)
  for (double d : c.dr_mm) scale = std::max(scale, std::abs(d) * a);
  if (scale == 0.0) scale = 1.0;
  double sum = 0.0;
  const double dt = std::numbers::pi / n;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) * dt;
    const double y = r.y1_mm + a * (1.0 - std::cos(t));
    const double w = top - Integral(c, cum, y);
    if (w < -1e-9 * scale)
      throw std::domain_error("amplitude " + FormatNumber(a, 3) +
                              " mm: dr(y) does not restore the wheelset (W < 0 at y = " + FormatNumber(y, 3) + " mm)");
    if (w <= 1e-12 * scale) {
      // dr = 0 over part of the motion: no restoring force, the wavelength is
      // infinite and tan(gamma_e) = 0 (EN 15302 case E4 below 1.7 mm)
      r.half_wave_integral = std::numeric_limits<double>::infinity();
      r.tan_gamma_e = 0.0;
      return r;
    }
    sum += a * std::sin(t) / std::sqrt(w);
  }
  r.half_wave_integral = sum * dt;
  r.tan_gamma_e = std::pow(std::numbers::pi / r.half_wave_integral, 2);
  return r;
}

ConicityResult Harmonic(const RrdCurve& c, double a, int n) {
  const double lo = c.y_mm.front() + a, hi = c.y_mm.back() - a;
  if (hi <= lo) throw std::domain_error("amplitude " + FormatNumber(a, 3) + " mm exceeds half the dr(y) range");
  const double dp = 2.0 * std::numbers::pi / n;
  auto mean = [&](double centre) {
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += RrdAt(c, centre + a * std::sin((k + 0.5) * dp));
    return s / n;
  };
  if (mean(lo) > 0.0 || mean(hi) < 0.0)
    throw std::domain_error("amplitude " + FormatNumber(a, 3) +
                            " mm: no centre with zero mean dr inside the data range");
  ConicityResult r;
  r.amplitude_mm = a;
  r.centre_mm = Bisect(mean, lo, hi);
  r.y1_mm = r.centre_mm - a;
  r.y2_mm = r.centre_mm + a;
  double s = 0.0;
  for (int k = 0; k < n; ++k) {
    const double p = (k + 0.5) * dp;
    s += RrdAt(c, r.centre_mm + a * std::sin(p)) * std::sin(p);
  }
  r.tan_gamma_e = s * dp / (2.0 * std::numbers::pi * a);
  return r;
}

}  // namespace

void ValidateRrd(const RrdCurve& curve, const std::string& what) {
  if (curve.y_mm.size() != curve.dr_mm.size())
    throw std::invalid_argument(what + ": y and dr columns differ in length");
  if (curve.y_mm.size() < 3) throw std::invalid_argument(what + ": need at least 3 (y, dr) points");
  for (std::size_t i = 0; i < curve.y_mm.size(); ++i) {
    if (!std::isfinite(curve.y_mm[i]) || !std::isfinite(curve.dr_mm[i]))
      throw std::invalid_argument(what + ": non-finite value in row " + std::to_string(i + 1));
    if (i > 0 && !(curve.y_mm[i] > curve.y_mm[i - 1]))
      throw std::invalid_argument(what + ": y must increase strictly (row " + std::to_string(i + 1) + ")");
  }
}

double RrdAt(const RrdCurve& c, double y) {
  const auto it = std::upper_bound(c.y_mm.begin(), c.y_mm.end(), y);
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - c.y_mm.begin(), 1)) - 1;
  i = std::min(i, c.y_mm.size() - 2);
  const double t = (y - c.y_mm[i]) / (c.y_mm[i + 1] - c.y_mm[i]);
  return c.dr_mm[i] + t * (c.dr_mm[i + 1] - c.dr_mm[i]);
}

ConicityMethod ParseConicityMethod(const std::string& name) {
  const std::string n = ToLower(name);
  if (n == "en15302") return ConicityMethod::kEn15302;
  if (n == "harmonic") return ConicityMethod::kHarmonic;
  if (n == "gauss") return ConicityMethod::kGauss;
  throw std::invalid_argument("unknown conicity method '" + name + "' (expected en15302, harmonic or gauss)");
}

const char* ConicityMethodName(ConicityMethod m) {
  switch (m) {
    case ConicityMethod::kEn15302:
      return "en15302";
    case ConicityMethod::kHarmonic:
      return "harmonic";
    case ConicityMethod::kGauss:
      return "gauss";
  }
  return "?";
}

double GaussSlope(const std::vector<double>& y, const std::vector<double>& v, double interval, double sigma) {
  if (!(interval > 0.0) || !(sigma > 0.0))
    throw std::invalid_argument("Gauss fit: interval and sigma must be positive");
  const double edge = interval * (1.0 - 1e-9);
  if (y.size() < 3 || y.front() > -edge || y.back() < edge)
    throw std::domain_error("Gauss fit: interval +-" + FormatNumber(interval, 3) + " mm exceeds the curve");
  // trapezoid weights times the normal density on [-interval, interval]
  std::vector<double> xs, vs, ws;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::abs(y[i]) > interval * (1.0 + 1e-12)) continue;
    const double left = i > 0 ? std::max(y[i - 1], -interval) : y[i];
    const double right = i + 1 < y.size() ? std::min(y[i + 1], interval) : y[i];
    const double f = std::exp(-0.5 * y[i] * y[i] / (sigma * sigma)) / (sigma * std::sqrt(2.0 * std::numbers::pi));
    xs.push_back(y[i]);
    vs.push_back(v[i]);
    ws.push_back(f * 0.5 * (right - left));
  }
  const LineFit fit = WeightedLineFit(xs, vs, ws);
  if (!fit.converged) throw std::domain_error("Gauss fit did not converge");
  return fit.slope;
}

ConicityResult EquivalentConicity(const RrdCurve& curve, double a, const ConicityOptions& o) {
  ValidateRrd(curve, "dr(y) curve");
  if (!(a > 0.0)) throw std::invalid_argument("amplitude must be positive");
  if (o.quadrature_points < 16) throw std::invalid_argument("quadrature needs at least 16 points");
  switch (o.method) {
    case ConicityMethod::kEn15302:
      return En15302(curve, a, o.quadrature_points);
    case ConicityMethod::kHarmonic:
      return Harmonic(curve, a, o.quadrature_points);
    case ConicityMethod::kGauss: {
      // resample at 0.01 mm so that the weights follow the normal density
      if (-a < curve.y_mm.front() || a > curve.y_mm.back())
        throw std::domain_error("amplitude " + FormatNumber(a, 3) + " mm exceeds the dr(y) range");
      std::vector<double> ys, vs;
      const int n = std::max(20, static_cast<int>(std::ceil(2.0 * a / 0.01)));
      for (int k = 0; k <= n; ++k) {
        const double y = -a + 2.0 * a * k / n;
        ys.push_back(y);
        vs.push_back(RrdAt(curve, y));
      }
      ConicityResult r;
      r.amplitude_mm = a;
      r.tan_gamma_e = 0.5 * GaussSlope(ys, vs, a, o.sigma_mm);
      r.y1_mm = -a;
      r.y2_mm = a;
      return r;
    }
  }
  throw std::invalid_argument("unknown conicity method");
}

double KinematicWavelengthMm(const RrdCurve& curve, double a, double e0_mm, double r0_mm) {
  ConicityOptions o;
  o.method = ConicityMethod::kEn15302;
  const ConicityResult r = EquivalentConicity(curve, a, o);
  return 2.0 * std::sqrt(e0_mm * r0_mm) * r.half_wave_integral;
}

std::vector<double> AmplitudeRange(const RrdCurve& curve, double from, double to, double step) {
  std::vector<double> out;
  for (int k = 0;; ++k) {
    const double a = from + k * step;
    if (a > to + 1e-9) break;
    if (2.0 * a > curve.y_mm.back() - curve.y_mm.front()) break;
    out.push_back(a);
  }
  return out;
}

}  // namespace flange::contact
