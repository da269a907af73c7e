#include "flange/contact/nearest.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flange::contact {

NearestPoints::NearestPoints(const SideSetup& side, const ContactCriteria& criteria)
    : side_(side),
      criteria_(criteria),
      cos_a_(std::cos(side.inclination_rad)),
      sin_a_(std::sin(side.inclination_rad)) {}

bool NearestPoints::Evaluate(double y_rail, double dy, double dalpha, PointPair* out) const {
  const Profile& wheel = *side_.wheel;
  const double zr = side_.rail->Z(y_rail);
  const double Y = y_rail * cos_a_ + zr * sin_a_;
  const double Zr = -y_rail * sin_a_ + zr * cos_a_;
  // direct iteration y_w = (Y - dy + z_w(y_w) sin da) / cos da (§1.3.1.1.1)
  const double cd = std::cos(dalpha), sd = std::sin(dalpha);
  double yw = Y - dy;
  double zw = 0.0;
  for (int it = 0; it < 50; ++it) {
    if (yw < wheel.y_min() || yw > wheel.y_max()) return false;
    zw = wheel.Z(yw);
    if (sd == 0.0) break;
    const double next = (Y - dy + zw * sd) / cd;
    if (std::abs(next - yw) < 1e-10) {
      yw = next;
      if (yw < wheel.y_min() || yw > wheel.y_max()) return false;
      zw = wheel.Z(yw);
      break;
    }
    yw = next;
  }
  out->y0 = Y;
  out->z_rail0 = Zr;
  out->y_wheel = yw;
  out->delta_z = yw * sd + zw * cd - Zr;
  return true;
}

double NearestPoints::Polish(double lo, double hi, double dy, double dalpha) const {
  // golden section on delta_z, points the wheel does not cover count as +inf
  auto f = [&](double y) {
    PointPair p;
    return Evaluate(y, dy, dalpha, &p) ? p.delta_z : 1e300;
  };
  constexpr double kInvPhi = 0.6180339887498949;
  double a = lo, b = hi;
  double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
  double f1 = f(x1), f2 = f(x2);
  while (b - a > criteria_.tolerance_mm) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - kInvPhi * (b - a);
      f1 = f(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + kInvPhi * (b - a);
      f2 = f(x2);
    }
  }
  return 0.5 * (a + b);
}

ContactPoint NearestPoints::Describe(double y_rail, double dy, double dalpha) const {
  PointPair p;
  if (!Evaluate(y_rail, dy, dalpha, &p)) throw std::invalid_argument("rail point outside the wheel profile");
  const SplineValue r = side_.rail->Evaluate(y_rail);
  const SplineValue w = side_.wheel->Evaluate(p.y_wheel);
  ContactPoint c;
  c.y_rail = y_rail;
  c.z_rail = r.f;
  c.y_wheel = p.y_wheel;
  c.z_wheel = w.f;
  c.y0 = p.y0;
  c.delta_z = p.delta_z;
  c.angle = side_.inclination_rad - std::atan(r.df);
  c.curvature_rail = -r.d2f / std::pow(1.0 + r.df * r.df, 1.5);
  c.curvature_wheel = w.d2f / std::pow(1.0 + w.df * w.df, 1.5);
  return c;
}

std::vector<ContactPoint> NearestPoints::Minima(double dy, double dalpha) const {
  const Profile& rail = *side_.rail;
  const double h = criteria_.coarse_step_mm;
  const int n = static_cast<int>(std::floor((rail.y_max() - rail.y_min()) / h)) + 1;
  std::vector<double> ys, dz;
  ys.reserve(static_cast<std::size_t>(n) + 1);
  dz.reserve(static_cast<std::size_t>(n) + 1);
  // coarse scan; the wheel covers one contiguous stretch of the rail
  for (int i = 0; i <= n; ++i) {
    const double y = std::min(rail.y_min() + i * h, rail.y_max());
    PointPair p;
    if (Evaluate(y, dy, dalpha, &p)) {
      ys.push_back(y);
      dz.push_back(p.delta_z);
    } else if (!ys.empty()) {
      break;
    }
    if (y >= rail.y_max()) break;
  }
  if (ys.size() < 3)
    throw std::invalid_argument("wheel and rail profiles do not overlap laterally at dy = " + std::to_string(dy) +
                                " mm");
  const double lo_edge = ys.front(), hi_edge = ys.back();
  std::vector<ContactPoint> out;
  const std::size_t m = ys.size();
  for (std::size_t i = 0; i < m; ++i) {
    const bool left_ok = i == 0 || dz[i] < dz[i - 1];
    const bool right_ok = i + 1 == m || dz[i] <= dz[i + 1];
    if (!left_ok || !right_ok) continue;
    // fine scan over the two neighbouring coarse intervals
    const double a = i == 0 ? ys[i] : ys[i - 1];
    const double b = i + 1 == m ? ys[i] : ys[i + 1];
    const double hf = criteria_.fine_step_mm;
    double best_y = ys[i], best = dz[i];
    for (double y = a; y <= b + 1e-12; y += hf) {
      PointPair p;
      if (Evaluate(y, dy, dalpha, &p) && p.delta_z < best) {
        best = p.delta_z;
        best_y = y;
      }
    }
    const double yr = Polish(std::max(lo_edge, best_y - hf), std::min(hi_edge, best_y + hf), dy, dalpha);
    ContactPoint c = Describe(yr, dy, dalpha);
    c.at_edge = yr - lo_edge < hf || hi_edge - yr < hf;
    if (!out.empty() && std::abs(out.back().y_rail - c.y_rail) < 10.0 * criteria_.tolerance_mm) {
      if (c.delta_z < out.back().delta_z) out.back() = c;
      continue;
    }
    out.push_back(c);
  }
  return out;
}

ContactPoint NearestPoints::Nearest(double dy, double dalpha) const {
  const std::vector<ContactPoint> minima = Minima(dy, dalpha);
  return *std::min_element(minima.begin(), minima.end(),
                           [](const ContactPoint& a, const ContactPoint& b) { return a.delta_z < b.delta_z; });
}

}  // namespace flange::contact
