#include "flange/contact/multipoint.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "flange/contact/table.h"

namespace flange::contact {

bool MultipointOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (points < 0 || points > kMultipointMaxPoints)
    return fail("multi-point: points must be 0 to " + std::to_string(kMultipointMaxPoints));
  if (!(gap_max_mm > 0.0 && gap_max_mm <= 10.0)) return fail("multi-point: the gap limit must be in (0, 10] mm");
  if (!(half_width_mm > 0.0 && half_width_mm <= 50.0)) return fail("multi-point: the half width must be in (0, 50] mm");
  if (!(step_mm >= 0.05 && step_mm <= half_width_mm)) return fail("multi-point: the step must be in [0.05 mm, w]");
  if (2 * std::lround(half_width_mm / step_mm) + 1 > kMultipointMaxOffsets)
    return fail("multi-point: at most " + std::to_string(kMultipointMaxOffsets) +
                " offsets (widen the step or narrow the half width)");
  return true;
}

namespace {

struct Vec {
  double y = 0, z = 0;
};
double Dot(Vec a, Vec b) { return a.y * b.y + a.z * b.z; }

// A profile in SCR0 as a curve of its own abscissa: point and derivative.
struct Curve {
  const Profile* profile;
  double c11, c12, c21, c22, y0, z0;  // SCR0 = (c11 u + c12 f, c21 u + c22 f) + (y0, z0)
  void At(double u, Vec* p, Vec* d) const {
    const SplineValue v = profile->Evaluate(u);
    *p = {c11 * u + c12 * v.f + y0, c21 * u + c22 * v.f + z0};
    *d = {c11 + c12 * v.df, c21 + c22 * v.df};
  }
};

// The abscissa u where (curve(u) - P).T = s, from u (Newton); false where
// the curve turns within 5 degrees of the normal or leaves its profile.
bool Meet(const Curve& c, Vec P, Vec T, double s, double* u) {
  double x = *u;
  for (int it = 0; it < 40; ++it) {
    Vec p, d;
    c.At(x, &p, &d);
    const double along = Dot(d, T);
    if (!(along > 0.087 * std::hypot(d.y, d.z))) return false;
    const double step = (Dot({p.y - P.y, p.z - P.z}, T) - s) / along;
    x -= step;
    if (x < c.profile->y_min() || x > c.profile->y_max()) return false;
    if (std::abs(step) < 1e-10) {
      *u = x;
      return true;
    }
  }
  return false;
}

}  // namespace

std::vector<double> NormalSeparation(const NearestPoints& np, const ContactPoint& cp, double dy, double dalpha,
                                     const std::vector<double>& s_mm) {
  const SideSetup& side = np.side();
  const double ca = std::cos(side.inclination_rad), sa = std::sin(side.inclination_rad);
  const double cd = std::cos(dalpha), sd = std::sin(dalpha);
  const Curve rail{side.rail.get(), ca, sa, -sa, ca, 0.0, 0.0};
  const Curve wheel{side.wheel.get(), cd, -sd, sd, cd, dy, -cp.delta_z};
  Vec P, dr;
  rail.At(cp.y_rail, &P, &dr);
  const double len = std::hypot(dr.y, dr.z);
  const Vec T{dr.y / len, dr.z / len}, N{-T.z, T.y};
  std::vector<double> h(s_mm.size(), kMultipointFar);
  // outward from the offset nearest 0 in each direction, each solution
  // starting the next
  const std::size_t mid = static_cast<std::size_t>(
      std::min_element(s_mm.begin(), s_mm.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }) -
      s_mm.begin());
  for (int dir : {-1, 1}) {
    double ur = cp.y_rail, uw = cp.y_wheel;
    for (std::ptrdiff_t i = static_cast<std::ptrdiff_t>(mid); i >= 0 && i < static_cast<std::ptrdiff_t>(s_mm.size());
         i += dir) {
      const double s = s_mm[static_cast<std::size_t>(i)];
      if (!Meet(rail, P, T, s, &ur) || !Meet(wheel, P, T, s, &uw)) break;
      Vec pr, pw, d;
      rail.At(ur, &pr, &d);
      wheel.At(uw, &pw, &d);
      h[static_cast<std::size_t>(i)] = (Dot({pw.y - P.y, pw.z - P.z}, N) - Dot({pr.y - P.y, pr.z - P.z}, N)) * 1e-3;
    }
  }
  return h;
}

void InitMultipoint(const MultipointOptions& o, std::size_t na, std::size_t ny, ContactMultipoint* m) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument(why);
  *m = {};
  if (o.points == 0) return;
  m->points = o.points;
  const int half = static_cast<int>(std::lround(o.half_width_mm / o.step_mm));
  for (int i = -half; i <= half; ++i) m->s_m.push_back(i * o.step_mm * 1e-3);
  const std::size_t k = static_cast<std::size_t>(o.points);
  m->count.assign(na * ny, 0.0);
  for (auto& f : m->field) f.assign(na * ny * k, 0.0);
  m->separation.assign(na * ny * k * m->s_m.size(), kMultipointFar);
}

void StoreMultipoint(const NearestPoints& np, const MultipointOptions& o, double r0_mm, std::size_t entry, double dy,
                     double dalpha, std::vector<ContactPoint> minima, ContactMultipoint* m) {
  if (m->points == 0 || minima.empty()) return;
  const std::size_t k = static_cast<std::size_t>(m->points), ns = m->s_m.size();
  std::vector<double> s_mm;
  for (double s : m->s_m) s_mm.push_back(s * 1e3);
  double lowest = 1e300;
  for (const ContactPoint& c : minima) lowest = std::min(lowest, c.delta_z);
  std::erase_if(minima, [&](const ContactPoint& c) { return c.delta_z - lowest > o.gap_max_mm; });
  if (minima.size() > k) {
    // the k nearest to touching, then again from the field side
    std::sort(minima.begin(), minima.end(),
              [](const ContactPoint& a, const ContactPoint& b) { return a.delta_z < b.delta_z; });
    minima.resize(k);
    std::sort(minima.begin(), minima.end(), [](const ContactPoint& a, const ContactPoint& b) { return a.y0 < b.y0; });
  }
  m->count[entry] = static_cast<double>(minima.size());
  for (std::size_t p = 0; p < k; ++p) {
    const ContactPoint& c = minima[std::min(p, minima.size() - 1)];
    const std::array<double, kContactFieldCount> f = PointFields(c, lowest, r0_mm);
    for (std::size_t q = 0; q < f.size(); ++q) m->field[q][entry * k + p] = f[q];
    const std::vector<double> h = NormalSeparation(np, c, dy, dalpha, s_mm);
    std::copy(h.begin(), h.end(), m->separation.begin() + static_cast<std::ptrdiff_t>((entry * k + p) * ns));
  }
}

}  // namespace flange::contact
