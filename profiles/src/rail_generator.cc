#include "flange/profiles/rail_generator.h"

#include <cmath>
#include <stdexcept>

#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"

namespace flange {

bool RailParameters::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(r1_mm > r2_mm && r2_mm > r3_mm && r3_mm > 0.0)) {
    return fail("radii must satisfy R1 > R2 > R3 > 0");
  }
  if (!(d_mm > 0.0 && d_mm < 2.0 * r1_mm)) return fail("d must be in (0, 2 R1)");
  if (!(alpha >= 0.0 && alpha < 0.5)) return fail("alpha must be in [0, 0.5) rad");
  if (!(beta >= 0.0 && beta < 0.8)) return fail("beta must be in [0, 0.8) rad");
  if (!(D_mm > d_mm)) return fail("D must exceed d");
  if (!(H_mm > 0.0)) return fail("H must be > 0");
  return true;
}

RailGeometry SolveRail(const RailParameters& p) {
  std::string err;
  if (!p.IsValid(&err)) throw std::invalid_argument("rail generator: " + err);
  RailGeometry g;
  const double R1 = p.r1_mm, R2 = p.r2_mm, R3 = p.r3_mm, a = p.alpha;
  g.alpha1 = std::asin(p.d_mm / (2.0 * R1));
  g.alpha3 = M_PI / 2.0 - a;
  // right-hand sides of the reduced equations (named a1, a2 in §1.4.1.1.4)
  const double c1 = p.D_mm / 2.0 - (R1 - R2) * std::sin(g.alpha1) - R3 * std::cos(a);
  const double c2 = p.H_mm - p.D_mm / 2.0 * std::tan(p.beta) - R1 + (R1 - R2) * std::cos(g.alpha1) + R3 * std::sin(a);
  const double s = (c1 * std::cos(a) - c2 * std::sin(a)) / (R2 - R3);
  if (std::abs(s) > 1.0) {
    throw std::invalid_argument("rail generator: no R2 arc fits (sin(alpha2 + alpha) = " + std::to_string(s) +
                                "); check D and H against the radii");
  }
  g.alpha2 = std::asin(s) - a;
  g.h_mm = c2 + (R2 - R3) * std::cos(g.alpha2);
  if (!(g.alpha2 > g.alpha1 && g.alpha2 < g.alpha3)) {
    throw std::invalid_argument("rail generator: R2 arc ends at " + std::to_string(g.alpha2) +
                                " rad, outside (alpha1, pi/2 - alpha); check d, D and H");
  }
  if (!(g.h_mm >= 0.0)) {
    throw std::invalid_argument("rail generator: flank height h = " + std::to_string(g.h_mm) +
                                " mm < 0; H is too small for the radii");
  }
  // centres: C1 = (0, -R1); C2 = C1 + (R1-R2) n(alpha1); C3 = C2 + (R2-R3) n(alpha2)
  g.yA = R1 * std::sin(g.alpha1);
  g.zA = -R1 + R1 * std::cos(g.alpha1);
  g.c2y = (R1 - R2) * std::sin(g.alpha1);
  g.c2z = -R1 + (R1 - R2) * std::cos(g.alpha1);
  g.yB = g.c2y + R2 * std::sin(g.alpha2);
  g.zB = g.c2z + R2 * std::cos(g.alpha2);
  g.c3y = g.c2y + (R2 - R3) * std::sin(g.alpha2);
  g.c3z = g.c2z + (R2 - R3) * std::cos(g.alpha2);
  g.yC = g.c3y + R3 * std::cos(a);
  g.zC = g.c3z + R3 * std::sin(a);
  g.yD = g.yC + g.h_mm * std::tan(a);
  g.zD = g.zC - g.h_mm;
  return g;
}

PiecewiseProfile BuildRail(const RailParameters& p) {
  const RailGeometry g = SolveRail(p);
  const double R1 = p.r1_mm, R2 = p.r2_mm, R3 = p.r3_mm;
  if (!(p.alpha > 0.0)) {
    throw std::invalid_argument("rail generator: a vertical flank (alpha = 0) is not a graph z(y)");
  }
  const double flank_slope = -1.0 / std::tan(p.alpha);
  std::vector<Section> s;
  // field side (mirror), then gauge side
  s.push_back(Section::Line(-g.yD, -g.yC, -g.yC, g.zC, -flank_slope, "flank-"));
  s.push_back(Section::Arc(-g.yC, -g.yB, -g.c3y, g.c3z, R3, +1, "R3-"));
  s.push_back(Section::Arc(-g.yB, -g.yA, -g.c2y, g.c2z, R2, +1, "R2-"));
  s.push_back(Section::Arc(-g.yA, g.yA, 0.0, -R1, R1, +1, "R1"));
  s.push_back(Section::Arc(g.yA, g.yB, g.c2y, g.c2z, R2, +1, "R2+"));
  s.push_back(Section::Arc(g.yB, g.yC, g.c3y, g.c3z, R3, +1, "R3+"));
  s.push_back(Section::Line(g.yC, g.yD, g.yC, g.zC, flank_slope, "flank+"));
  return PiecewiseProfile(std::move(s));
}

double ParseAngle(const std::string& text, const std::string& what) {
  const std::string t(Trim(text));
  const auto colon = t.find(':');
  if (colon != std::string::npos) {
    const auto num = ParseNumber(t.substr(0, colon));
    const auto den = ParseNumber(t.substr(colon + 1));
    if (!num || !den || !(*num > 0.0) || !(*den > 0.0)) {
      throw InputError(what, "", "'" + text + "' is not an angle (expected rad or 1:n)");
    }
    return std::atan(*num / *den);
  }
  const auto v = ParseNumber(t);
  if (!v || !std::isfinite(*v)) {
    throw InputError(what, "", "'" + text + "' is not an angle (expected rad or 1:n)");
  }
  return *v;
}

}  // namespace flange
