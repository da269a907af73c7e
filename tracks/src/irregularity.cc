#include "flange/tracks/irregularity.h"

#include "flange/formats/irregularity_file.h"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "flange/formats/text_fields.h"

namespace flange::tracks {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

IrregularityChannels ZeroChannels(double length, double step) {
  if (!(step > 0.0) || !(length >= step))
    throw std::invalid_argument("length and step must be positive, length >= step");
  IrregularityChannels c;
  const std::size_t n = static_cast<std::size_t>(std::floor(length / step + 1e-9)) + 1;
  for (std::size_t i = 0; i < n; ++i) c.s.push_back(static_cast<double>(i) * step);
  c.vertical_left.assign(n, 0.0);
  c.vertical_right.assign(n, 0.0);
  c.lateral_left.assign(n, 0.0);
  c.lateral_right.assign(n, 0.0);
  return c;
}

IrregularityChannels Combine(const Realisation& r, double sv, double sl) {
  IrregularityChannels c;
  c.s = r.s;
  const std::size_t n = r.s.size();
  c.vertical_left.resize(n);
  c.vertical_right.resize(n);
  c.lateral_left.resize(n);
  c.lateral_right.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double zs = r.value[kVerticalHalfSum][i], zd = r.value[kVerticalHalfDifference][i];
    const double ys = r.value[kLateralHalfSum][i], yd = r.value[kLateralHalfDifference][i];
    c.vertical_left[i] = sv * (zs + zd);
    c.vertical_right[i] = sv * (zs - zd);
    c.lateral_left[i] = sl * (ys + yd);
    c.lateral_right[i] = sl * (ys - yd);
  }
  return c;
}

void ApplyStartRamp(IrregularityChannels& c, const StartRamp& r) {
  if (!(r.zero >= 0.0) || !(r.ramp >= 0.0)) throw std::invalid_argument("ramp lengths must be >= 0");
  for (std::size_t i = 0; i < c.s.size(); ++i) {
    const double f = StartRampWeight(c.s[i], r.zero, r.ramp);
    c.vertical_left[i] *= f;
    c.vertical_right[i] *= f;
    c.lateral_left[i] *= f;
    c.lateral_right[i] *= f;
  }
}

std::string Deterministic::Describe() const {
  static const char* kNames[] = {"hump", "abs-sin", "lateral", "slump"};
  return std::string(kNames[kind]) + ": L = " + FormatNumber(wavelength) + " m, H = " + FormatNumber(height) +
         " m, x0 = " + FormatNumber(start) + " m, dx = " + FormatNumber(right_shift) +
         " m, N = " + std::to_string(waves);
}

Deterministic ParseDeterministic(const std::string& spec) {
  const std::size_t colon = spec.find(':');
  const std::string kind = ToLower(spec.substr(0, colon));
  Deterministic d;
  if (kind == "hump") d.kind = Deterministic::kHump;
  else if (kind == "abs-sin") d.kind = Deterministic::kAbsSine;
  else if (kind == "lateral") d.kind = Deterministic::kLateral;
  else if (kind == "slump") d.kind = Deterministic::kSlump;
  else
    throw std::invalid_argument("deterministic irregularity '" + spec +
                                "': type must be hump, abs-sin, lateral or slump");
  if (colon != std::string::npos) {
    std::size_t start = colon + 1;
    while (start <= spec.size()) {
      const std::size_t comma = spec.find(',', start);
      const std::string item = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos)
        throw std::invalid_argument("deterministic irregularity: expected key=value, got '" + item + "'");
      const std::string key = ToLower(item.substr(0, eq));
      const auto v = ParseNumber(item.substr(eq + 1));
      if (!v) throw std::invalid_argument("deterministic irregularity: " + key + " is not a number");
      if (key == "l") d.wavelength = *v;
      else if (key == "h") d.height = *v;
      else if (key == "x0") d.start = *v;
      else if (key == "dx") d.right_shift = *v;
      else if (key == "n") d.waves = static_cast<int>(*v);
      else throw std::invalid_argument("deterministic irregularity: unknown key '" + key + "' (L, H, x0, dx, n)");
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  if (!(d.wavelength > 0.0)) throw std::invalid_argument("deterministic irregularity: L must be positive");
  if (d.waves < 1) throw std::invalid_argument("deterministic irregularity: n must be at least 1");
  if (!(std::abs(d.height) < 1.0)) throw std::invalid_argument("deterministic irregularity: |H| must be below 1 m");
  return d;
}

void AddDeterministic(IrregularityChannels& c, const Deterministic& d) {
  auto shape = [&](double x) -> double {
    const double u = x - d.start;
    switch (d.kind) {
      case Deterministic::kHump:
      case Deterministic::kLateral:
        if (u < 0.0 || u > d.waves * d.wavelength) return 0.0;
        return 0.5 * d.height * (1.0 - std::cos(2.0 * kPi * u / d.wavelength));
      case Deterministic::kAbsSine:
        if (u < 0.0 || u > d.waves * d.wavelength) return 0.0;
        return d.height * std::abs(std::sin(kPi * u / d.wavelength));
      case Deterministic::kSlump:
        if (u < 0.0 || u > 2.0 * d.wavelength) return 0.0;
        return -0.5 * d.height * (1.0 - std::cos(kPi * u / d.wavelength));
    }
    return 0.0;
  };
  for (std::size_t i = 0; i < c.s.size(); ++i) {
    const double x = c.s[i];
    if (d.kind == Deterministic::kLateral) {
      const double v = shape(x);
      c.lateral_left[i] += v;
      c.lateral_right[i] += v;
    } else {
      c.vertical_left[i] += shape(x);
      c.vertical_right[i] += shape(x - d.right_shift);
    }
  }
}

}  // namespace flange::tracks
