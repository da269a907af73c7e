#include "flange/runtime/vehicle/wheel_form.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flange::runtime {
namespace {

constexpr int kSteps = 4096;          // lift table over a revolution
constexpr int kContour = 4 * kSteps;  // contour samples for the support function
constexpr double kTwoPi = 2.0 * std::numbers::pi;

double Wrap(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

}  // namespace

template <class R>
WheelForm WheelForm::FromRadius(const std::string& kind, double radius, double phase, R r) {
  if (!(radius > 0.0)) throw std::invalid_argument("wheel form: the radius must be positive");
  std::vector<double> contour(kContour);
  for (int k = 0; k < kContour; ++k) contour[static_cast<std::size_t>(k)] = r(kTwoPi * k / kContour);
  for (double c : contour)
    if (!(c > 0.5 * radius && c < 1.5 * radius))
      throw std::invalid_argument("wheel form: deviation beyond half the radius");
  // support function over a window wide enough for any flat (0.3 rad)
  const int window = static_cast<int>(0.3 / (kTwoPi / kContour));
  WheelForm f;
  f.kind_ = kind;
  f.phase_ = phase;
  f.lift_.resize(kSteps);
  for (int k = 0; k < kSteps; ++k) {
    const int centre = k * (kContour / kSteps);
    double h = 0.0;
    for (int j = -window; j <= window; ++j) {
      const int idx = ((centre + j) % kContour + kContour) % kContour;
      h = std::max(h, contour[static_cast<std::size_t>(idx)] * std::cos(kTwoPi * j / kContour));
    }
    f.lift_[static_cast<std::size_t>(k)] = h - radius;
  }
  return f;
}

WheelForm WheelForm::NewFlat(double radius, double depth, double phase) {
  if (!(depth > 0.0 && depth < 0.2 * radius)) throw std::invalid_argument("wheel flat: depth must be in (0, R/5)");
  // the chord at R - d from the centre: r = (R - d) / cos(phi) inside it
  return FromRadius("flat", radius, phase, [&](double phi) {
    const double a = std::remainder(phi, kTwoPi);
    return std::min(radius, (radius - depth) / std::max(std::cos(a), 1e-9));
  });
}

WheelForm WheelForm::RoundedFlat(double radius, double depth, double length, double phase) {
  if (!(depth > 0.0 && depth < 0.2 * radius)) throw std::invalid_argument("wheel flat: depth must be in (0, R/5)");
  if (!(length > 0.0 && length < radius)) throw std::invalid_argument("rounded wheel flat: length must be in (0, R)");
  return FromRadius("rounded flat", radius, phase, [&](double phi) {
    const double x = radius * std::remainder(phi, kTwoPi);  // arc length from the flat's centre
    return std::abs(x) <= 0.5 * length ? radius - 0.5 * depth * (1.0 + std::cos(kTwoPi * x / length)) : radius;
  });
}

WheelForm WheelForm::Ellipse(double radius, double da, double db, double phase) {
  // x^2 / (R + dA)^2 + y^2 / (R + dB)^2 = 1 with x = r sin(phi), y = r cos(phi)
  const double a = radius + da, b = radius + db;
  return FromRadius("ellipse", radius, phase, [&](double phi) {
    const double s = std::sin(phi), c = std::cos(phi);
    return 1.0 / std::sqrt(s * s / (a * a) + c * c / (b * b));
  });
}

WheelForm WheelForm::Harmonic(double radius, double amplitude, int humps, double phase) {
  if (humps < 1) throw std::invalid_argument("harmonic wheel form: N must be at least 1");
  return FromRadius("harmonic", radius, phase, [&](double phi) { return radius + amplitude * std::sin(humps * phi); });
}

WheelForm WheelForm::Points(double radius, const std::vector<double>& phi, const std::vector<double>& dr,
                            double phase) {
  if (phi.size() != dr.size() || phi.size() < 4) throw std::invalid_argument("wheel form by points: at least 4 points");
  for (std::size_t i = 0; i < phi.size(); ++i)
    if (phi[i] < 0.0 || phi[i] >= kTwoPi || (i > 0 && !(phi[i] > phi[i - 1])))
      throw std::invalid_argument("wheel form by points: angles must increase within [0, 360) degrees");
  const std::size_t n = phi.size();
  // periodic Catmull-Rom through the points (cubic, like the manual's
  // third-order Lagrange interpolation)
  auto at = [&](double a) {
    a = Wrap(a);
    std::size_t i = static_cast<std::size_t>(std::upper_bound(phi.begin(), phi.end(), a) - phi.begin());
    i = (i + n - 1) % n;  // segment i .. i+1 (wrapping)
    const std::size_t j = (i + 1) % n, h = (i + n - 1) % n, k = (j + 1) % n;
    auto gap = [&](std::size_t from, std::size_t to) { return Wrap(phi[to] - phi[from]); };
    const double w = gap(i, j) > 0.0 ? gap(i, j) : kTwoPi;
    const double t = Wrap(a - phi[i]) / w;
    const double m0 = (dr[j] - dr[h]) / (gap(h, i) + w) * w, m1 = (dr[k] - dr[i]) / (w + gap(j, k)) * w;
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * dr[i] + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * dr[j] + (t3 - t2) * m1;
  };
  return FromRadius("points", radius, phase, [&](double a) { return radius + at(a); });
}

double WheelForm::Lift(double theta) const {
  if (lift_.empty()) return radius_difference_;
  const double u = Wrap(theta + phase_) / kTwoPi * kSteps;
  const std::size_t i = static_cast<std::size_t>(u) % kSteps, j = (i + 1) % kSteps;
  const double t = u - std::floor(u);
  return radius_difference_ + (1.0 - t) * lift_[i] + t * lift_[j];
}

double WheelForm::LiftSlope(double theta) const {
  if (lift_.empty()) return 0.0;
  const double u = Wrap(theta + phase_) / kTwoPi * kSteps;
  const std::size_t i = static_cast<std::size_t>(u) % kSteps, j = (i + 1) % kSteps;
  return (lift_[j] - lift_[i]) * kSteps / kTwoPi;
}

}  // namespace flange::runtime
