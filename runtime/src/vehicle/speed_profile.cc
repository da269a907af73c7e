#include "flange/runtime/vehicle/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace flange::runtime {
namespace {

void CheckAxis(const std::vector<double>& x, const std::vector<double>& v, const char* what) {
  if (x.size() != v.size() || x.empty())
    throw std::invalid_argument(std::string("speed profile: one speed per ") + what);
  if (x.front() != 0.0) throw std::invalid_argument(std::string("speed profile: the ") + what + " must start at 0");
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1])) throw std::invalid_argument(std::string("speed profile: the ") + what + " must increase");
}

}  // namespace

SpeedProfile::SpeedProfile(double speed) {
  if (!(speed >= 0.0)) throw std::invalid_argument("speed profile: speed must be >= 0");
  knots_.push_back({0.0, 0.0, speed, 0.0, false});
}

SpeedProfile SpeedProfile::OverTime(const std::vector<double>& t, const std::vector<double>& v) {
  CheckAxis(t, v, "time");
  SpeedProfile p(v.front());
  p.knots_.clear();
  double s = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!(v[i] >= 0.0)) throw std::invalid_argument("speed profile: speeds must be >= 0");
    const double rate = i + 1 < t.size() ? (v[i + 1] - v[i]) / (t[i + 1] - t[i]) : 0.0;
    p.knots_.push_back({t[i], s, v[i], rate, false});
    if (i + 1 < t.size()) s += 0.5 * (v[i] + v[i + 1]) * (t[i + 1] - t[i]);
  }
  return p;
}

SpeedProfile SpeedProfile::OverDistance(const std::vector<double>& s, const std::vector<double>& v) {
  CheckAxis(s, v, "distance");
  SpeedProfile p(v.front());
  p.knots_.clear();
  double t = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!(v[i] > 0.0))
      throw std::invalid_argument("speed profile over distance: speeds must be > 0 (the vehicle must move)");
    const double c = i + 1 < s.size() ? (v[i + 1] - v[i]) / (s[i + 1] - s[i]) : 0.0;
    p.knots_.push_back({t, s[i], v[i], c, true});
    if (i + 1 < s.size()) t += c != 0.0 ? std::log(v[i + 1] / v[i]) / c : (s[i + 1] - s[i]) / v[i];
  }
  return p;
}

SpeedProfile::Point SpeedProfile::At(double t) const {
  // the last knot at or before t (before the first: its constant speed)
  auto it = std::upper_bound(knots_.begin(), knots_.end(), t, [](double x, const Knot& k) { return x < k.t; });
  if (it == knots_.begin()) return {knots_.front().v * t, knots_.front().v, 0.0};
  const Knot& k = *(it - 1);
  const double tau = t - k.t;
  if (it == knots_.end()) return {k.s + k.v * tau, k.v, 0.0};  // beyond the profile: its last speed
  if (!k.exponential) return {k.s + k.v * tau + 0.5 * k.rate * tau * tau, k.v + k.rate * tau, k.rate};
  if (k.rate == 0.0) return {k.s + k.v * tau, k.v, 0.0};
  const double e = std::exp(k.rate * tau);
  return {k.s + k.v * (e - 1.0) / k.rate, k.v * e, k.rate * k.v * e};
}

}  // namespace flange::runtime
