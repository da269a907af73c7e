#include "flange/runtime/track_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace flange::runtime {

TrackGeometry::TrackGeometry() = default;

TrackGeometry::TrackGeometry(std::string name, std::vector<double> s, std::vector<double> curvature,
                             std::vector<double> roll, std::vector<double> widening)
    : name_(std::move(name)),
      s_(std::move(s)),
      curvature_(std::move(curvature)),
      roll_(std::move(roll)),
      widening_(std::move(widening)) {
  if (s_.size() < 2 || curvature_.size() != s_.size() || roll_.size() != s_.size())
    throw std::invalid_argument("track: s, curvature and cant need the same length, at least 2");
  if (!widening_.empty() && widening_.size() != s_.size())
    throw std::invalid_argument("track: the widening needs one value per s");
  if (std::all_of(widening_.begin(), widening_.end(), [](double w) { return w == 0.0; })) widening_.clear();
  for (std::size_t i = 1; i < s_.size(); ++i)
    if (!(s_[i] > s_[i - 1])) throw std::invalid_argument("track: s must increase");
  tangent_ = std::all_of(curvature_.begin(), curvature_.end(), [](double k) { return k == 0.0; }) &&
             std::all_of(roll_.begin(), roll_.end(), [](double r) { return r == 0.0; });
}

TrackGeometry TrackGeometry::FromFile(const TrackFileData& t) {
  std::vector<double> roll(t.s.size());
  for (std::size_t i = 0; i < t.s.size(); ++i)
    roll[i] = std::asin(std::clamp((t.cant_left[i] - t.cant_right[i]) / t.rail_distance_m, -1.0, 1.0));
  return TrackGeometry(t.name, t.s, t.curvature, roll, t.widening);
}

TrackGeometry TrackGeometry::FromCurve(const SimpleCurve& c) {
  if (!(c.radius > 0.0) || c.transition < 0.0 || c.length < 0.0 || c.lead_in < 0.0 || c.lead_out < 0.0 ||
      !(c.rail_distance > 0.0) || std::abs(c.cant) >= c.rail_distance)
    throw std::invalid_argument(
        "curve: radius and rail distance must be positive, lengths >= 0, |cant| < rail distance");
  const double k = (c.right ? -1.0 : 1.0) / c.radius;
  // the outer rail is raised: the right rail in a left curve (roll < 0)
  const double phi = (c.right ? 1.0 : -1.0) * std::asin(c.cant / c.rail_distance);
  std::vector<double> s{0.0}, kk{0.0}, rr{0.0};
  auto node = [&](double length, double kappa, double roll) {
    if (length <= 0.0) {  // a jump: step just past the previous node
      s.push_back(s.back() + 1e-6);
    } else {
      s.push_back(s.back() + length);
    }
    kk.push_back(kappa);
    rr.push_back(roll);
  };
  node(c.lead_in, 0.0, 0.0);
  node(c.transition, k, phi);
  node(c.length, k, phi);
  node(c.transition, 0.0, 0.0);
  node(std::max(c.lead_out, 1.0), 0.0, 0.0);
  char name[160];
  std::snprintf(name, sizeof name, "%s curve R %.0f m, cant %.0f mm, transitions %.0f m", c.right ? "right" : "left",
                c.radius, c.cant * 1e3, c.transition);
  return TrackGeometry(name, s, kk, rr);
}

std::size_t TrackGeometry::Segment(double s) const {
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const std::size_t i = it == s_.begin() ? 0 : static_cast<std::size_t>(it - s_.begin()) - 1;
  return std::min(i, s_.size() - 2);
}

double TrackGeometry::Curvature(double s) const {
  if (tangent_) return 0.0;
  const std::size_t i = Segment(s);
  const double u = std::clamp((s - s_[i]) / (s_[i + 1] - s_[i]), 0.0, 1.0);
  return curvature_[i] + u * (curvature_[i + 1] - curvature_[i]);
}

TrackPoint TrackGeometry::At(double s) const {
  TrackPoint p;
  if (tangent_ && widening_.empty()) return p;
  const std::size_t i = Segment(s);
  const double h = s_[i + 1] - s_[i];
  const double u = (s - s_[i]) / h;
  const bool inside = u >= 0.0 && u <= 1.0;  // beyond the ends: constant
  const double uc = std::clamp(u, 0.0, 1.0);
  if (!widening_.empty()) {
    p.widening = widening_[i] + uc * (widening_[i + 1] - widening_[i]);
    if (inside) p.widening_rate = (widening_[i + 1] - widening_[i]) / h;
  }
  if (tangent_) return p;
  p.curvature = curvature_[i] + uc * (curvature_[i + 1] - curvature_[i]);
  p.roll = roll_[i] + uc * (roll_[i + 1] - roll_[i]);
  if (inside) {
    p.curvature_rate = (curvature_[i + 1] - curvature_[i]) / h;
    p.roll_rate = (roll_[i + 1] - roll_[i]) / h;
  }
  return p;
}

FrameOffset TrackGeometry::Relative(double s_a, double s_b) const {
  FrameOffset o;
  if (tangent_) return o;
  // heading change and versine by Simpson's rule, exact for piecewise
  // linear curvature within one segment: yaw = int k ds,
  // lateral = int (s_b - u) k(u) du
  const double dx = s_b - s_a;
  const double ka = Curvature(s_a), kb = Curvature(s_b), km = Curvature(0.5 * (s_a + s_b));
  o.yaw = dx * (ka + 4.0 * km + kb) / 6.0;
  o.lateral = dx * dx * (ka + 2.0 * km) / 6.0;
  const TrackPoint pa = At(s_a), pb = At(s_b);
  o.roll = pb.roll - pa.roll;
  o.yaw_rate = kb - ka;
  o.roll_rate = pb.roll_rate - pa.roll_rate;
  o.lateral_rate = o.yaw - dx * ka;
  return o;
}

}  // namespace flange::runtime
