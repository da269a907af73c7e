#include "flange/profiles/line_arc.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace flange {
namespace {
struct Vec {
  double y, z;
};
Vec Sub(Vec a, Vec b) { return {a.y - b.y, a.z - b.z}; }
double Norm(Vec a) { return std::hypot(a.y, a.z); }
Vec Scale(Vec a, double s) { return {a.y * s, a.z * s}; }
Vec Add(Vec a, Vec b) { return {a.y + b.y, a.z + b.z}; }
}  // namespace

PiecewiseProfile BuildLineArcProfile(const std::vector<Vertex>& v) {
  const std::size_t n = v.size();
  if (n < 2) throw std::invalid_argument("line/arc profile: needs at least 2 points");
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i].radius_mm < 0.0) {
      throw std::invalid_argument("line/arc profile: point " + std::to_string(i + 1) + " has a negative radius");
    }
    if ((i == 0 || i + 1 == n) && v[i].radius_mm != 0.0) {
      throw std::invalid_argument("line/arc profile: end points cannot carry an arc radius");
    }
    if (i > 0 && !(v[i].y_mm > v[i - 1].y_mm)) {
      throw std::invalid_argument("line/arc profile: point " + std::to_string(i + 1) + " does not increase in y");
    }
  }
  // tangent points around every rounded corner
  std::vector<Vec> t_in(n), t_out(n), centre(n);
  std::vector<double> t_len(n, 0.0);
  std::vector<int> branch(n, 1);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec p{v[i].y_mm, v[i].z_mm};
    t_in[i] = t_out[i] = p;
    const double r = v[i].radius_mm;
    if (r == 0.0) continue;
    const Vec a = Sub(p, Vec{v[i - 1].y_mm, v[i - 1].z_mm});
    const Vec b = Sub(Vec{v[i + 1].y_mm, v[i + 1].z_mm}, p);
    const Vec u = Scale(a, 1.0 / Norm(a)), w = Scale(b, 1.0 / Norm(b));
    const double cross = u.y * w.z - u.z * w.y;
    const double dot = u.y * w.y + u.z * w.z;
    const double theta = std::atan2(std::abs(cross), dot);  // turning angle
    if (theta < 1e-12) {
      throw std::invalid_argument("line/arc profile: point " + std::to_string(i + 1) +
                                  " is not a corner (segments are collinear)");
    }
    t_len[i] = r * std::tan(theta / 2.0);
    t_in[i] = Sub(p, Scale(u, t_len[i]));
    t_out[i] = Add(p, Scale(w, t_len[i]));
    // centre on the inner side of the turn: left normal for a left turn
    const Vec normal = cross > 0 ? Vec{-u.z, u.y} : Vec{u.z, -u.y};
    centre[i] = Add(t_in[i], Scale(normal, r));
    branch[i] = cross > 0 ? -1 : +1;  // left turn (concave up) = lower half
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double len = std::hypot(v[i + 1].y_mm - v[i].y_mm, v[i + 1].z_mm - v[i].z_mm);
    if (t_len[i] + t_len[i + 1] > len + 1e-9) {
      throw std::invalid_argument("line/arc profile: arcs at points " + std::to_string(i + 1) + " and " +
                                  std::to_string(i + 2) + " do not fit on the segment between them");
    }
  }
  std::vector<Section> s;
  Vec start{v[0].y_mm, v[0].z_mm};
  for (std::size_t i = 1; i < n; ++i) {
    const Vec end = (i + 1 < n) ? t_in[i] : Vec{v[i].y_mm, v[i].z_mm};
    if (end.y > start.y + 1e-12) {
      const double slope = (end.z - start.z) / (end.y - start.y);
      s.push_back(Section::Line(start.y, end.y, start.y, start.z, slope, "line" + std::to_string(i)));
    }
    if (i + 1 < n && v[i].radius_mm > 0.0) {
      s.push_back(Section::Arc(t_in[i].y, t_out[i].y, centre[i].y, centre[i].z, v[i].radius_mm, branch[i],
                               "R" + std::to_string(v[i].radius_mm)));
    }
    start = (i + 1 < n) ? t_out[i] : end;
  }
  return PiecewiseProfile(std::move(s));
}

}  // namespace flange
