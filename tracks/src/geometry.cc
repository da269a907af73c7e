#include "flange/tracks/geometry.h"

#include "flange/formats/text_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "flange/tracks/cubic_spline.h"
#include "plan_pieces.h"
#include "vertical_profile.h"

namespace flange::tracks {
namespace {

using plan::Blend;
using plan::CubicParabola;
using plan::Piece;
using plan::PieceState;
using plan::Place;
using plan::PointCurve;
using plan::State;
using plan::Vertical;

constexpr double kPi = std::numbers::pi;

struct Ramp {
  std::vector<double> s, v;
  std::vector<Blend> blends;
  void Add(double at, double value) {
    s.push_back(at);
    v.push_back(value);
  }
  double At(double q) const {
    if (s.empty()) return 0.0;
    double out;
    if (q <= s.front()) out = v.front();
    else if (q >= s.back()) out = v.back();
    else {
      std::size_t i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), q) - s.begin()) - 1;
      while (i + 1 < s.size() && s[i + 1] == s[i]) ++i;
      const double h = s[i + 1] - s[i];
      out = h > 0.0 ? v[i] + (q - s[i]) / h * (v[i + 1] - v[i]) : v[i + 1];
    }
    for (const Blend& b : blends) {
      const double t = q - b.s + 0.5 * b.length;
      if (t <= 0.0 || t >= b.length) continue;
      out += (b.m2 - b.m1) * t * t / (2.0 * b.length) - (q >= b.s ? (b.m2 - b.m1) * (q - b.s) : 0.0);
    }
    return out;
  }
};

std::string SectionName(std::size_t i) { return "section " + std::to_string(i + 1); }

void Require(bool ok, std::size_t i, const std::string& what) {
  if (!ok) throw std::invalid_argument(SectionName(i) + ": " + what);
}

struct SectionFunctions {
  Friction friction;
  bool right_outer = false;  // right rail is the outer rail (left curves)
};

}  // namespace

double TrackGeometry::min_radius() const {
  double k = 0.0;
  for (double c : curvature) k = std::max(k, std::abs(c));
  return k > 0.0 ? 1.0 / k : std::numeric_limits<double>::infinity();
}

double TrackGeometry::max_cant() const {
  double h = 0.0;
  for (std::size_t i = 0; i < cant_left.size(); ++i) h = std::max(h, std::abs(cant_left[i] - cant_right[i]));
  return h;
}

namespace {

// The horizontal alignment as pieces one after another, each section's
// cant and widening ramps, its friction, and the sections' summary.
struct Horizontal {
  const TrackLayout& layout;
  TrackGeometry& g;
  std::vector<Piece> pieces;
  std::vector<SectionFunctions> fn;  // per section
  Ramp cant_l, cant_r, widen;
  double s = 0.0;  // the end of the pieces so far (m)

  void Add(Piece p, std::size_t sec) {
    p.section = sec;
    p.s0 = s;
    s += p.length;
    pieces.push_back(std::move(p));
  }
  void Section(const TangentSection& sec, std::size_t i, double start, SectionFunctions& f) {
    Require(sec.length > 0.0, i, "tangent length must be positive, got " + FormatNumber(sec.length) + " m");
    Piece p;
    p.kind = Piece::kLine;
    p.length = sec.length;
    Add(p, i);
    f.friction = sec.friction;
    g.sections.push_back({"tangent", start, sec.length, ""});
  }
  void Section(const CurveSection& sec, std::size_t i, double start, SectionFunctions& f) {
    Require(sec.radius > 0.0, i, "radius must be positive, got " + FormatNumber(sec.radius) + " m");
    Require(sec.entry >= 0.0 && sec.steady >= 0.0 && sec.exit >= 0.0, i, "lengths must be >= 0");
    Require(sec.entry + sec.steady + sec.exit > 0.0, i, "the curve has no length");
    Require(std::abs(sec.cant) < layout.rail_distance * 0.2, i,
            "cant " + FormatNumber(sec.cant) + " m is beyond 20% of the rail distance");
    if (sec.transition == Transition::kCubicParabola)
      Require(sec.entry <= 0.5 * sec.radius && sec.exit <= 0.5 * sec.radius, i,
              "cubic parabola transitions may be at most R/2 = " + FormatNumber(0.5 * sec.radius) +
                  " m long (§1.4.2.4.2.3); use clothoid transitions");
    else
      Require(sec.entry <= 2.0 * sec.radius && sec.exit <= 2.0 * sec.radius, i,
              "a clothoid transition longer than 2R = " + FormatNumber(2.0 * sec.radius) +
                  " m turns by more than 1 rad; split the curve");
    const double sigma = sec.right ? -1.0 : 1.0;
    const double k = sigma / sec.radius;
    auto transition = [&](double len, bool exit) {
      if (len <= 0.0) return;
      Piece p;
      if (sec.transition == Transition::kClothoid) {
        p.kind = Piece::kClothoid;
        p.length = len;
        p.k0 = exit ? k : 0.0;
        p.k1 = exit ? 0.0 : k;
      } else {
        p.kind = Piece::kParametric;
        p.curve = std::make_shared<CubicParabola>(sec.radius, len, sigma, exit);
        p.length = p.curve->length();
      }
      Add(p, i);
    };
    transition(sec.entry, false);
    const double s_entry_end = s;
    if (sec.steady > 0.0) {
      Piece p;
      p.kind = Piece::kArc;
      p.length = sec.steady;
      p.k0 = p.k1 = k;
      Add(p, i);
    }
    const double s_steady_end = s;
    transition(sec.exit, true);
    const double w = sec.widening ? *sec.widening : AutomaticWidening(sec.radius);
    Require(w >= 0.0 && w < 0.05, i, "gauge widening must be in [0, 0.05) m");
    Ramp& outer = sec.right ? cant_l : cant_r;
    Ramp& inner = sec.right ? cant_r : cant_l;
    for (Ramp* r : {&outer, &inner, &widen}) {
      const double top = r == &outer ? sec.cant : (r == &widen ? w : 0.0);
      r->Add(start, 0.0);
      r->Add(s_entry_end, top);
      r->Add(s_steady_end, top);
      r->Add(s, 0.0);
    }
    if (sec.smoothing > 0.0 && sec.cant != 0.0) {
      Require(sec.smoothing <= std::min(sec.entry, sec.exit) && (sec.steady == 0.0 || sec.smoothing <= sec.steady), i,
              "cant smoothing length " + FormatNumber(sec.smoothing) +
                  " m exceeds the shortest transition or the steady curve");
      Require(sec.entry > 0.0 && sec.exit > 0.0, i, "cant smoothing needs both transitions");
      const double m_in = sec.cant / (s_entry_end - start), m_out = -sec.cant / (s - s_steady_end);
      outer.blends.push_back({start, 0.0, m_in, sec.smoothing});
      outer.blends.push_back({s_entry_end, m_in, 0.0, sec.smoothing});
      outer.blends.push_back({s_steady_end, 0.0, m_out, sec.smoothing});
      outer.blends.push_back({s, m_out, 0.0, sec.smoothing});
    }
    f.friction = sec.friction;
    f.right_outer = !sec.right;
    CurveSummary c;
    c.start = start;
    c.end = s;
    c.radius = sec.radius;
    c.cant = sec.cant;
    c.right = sec.right;
    c.widening = w;
    c.balance_speed = BalanceSpeed(sec.radius, sec.cant, layout.rail_distance);
    g.curves.push_back(c);
    g.sections.push_back({"curve", start, s - start,
                          std::string(sec.right ? "right" : "left") + " R " + FormatNumber(sec.radius) + " m"});
  }
  void Section(const SwitchSection& sec, std::size_t i, double start, SectionFunctions& f) {
    SwitchDerived d;
    try {
      d = DeriveSwitch(sec.parameters);
    } catch (const std::invalid_argument& e) {
      Require(false, i, e.what());
    }
    const SwitchParameters& p = sec.parameters;
    const double sigma = sec.left ? 1.0 : -1.0;
    std::vector<Piece> seq;
    auto line = [](double len) {
      Piece q;
      q.kind = Piece::kLine;
      q.length = len;
      return q;
    };
    auto arc = [&](double len, double radius) {
      Piece q;
      q.kind = Piece::kArc;
      q.length = len;
      q.k0 = q.k1 = sigma / radius;
      return q;
    };
    Piece kink;
    kink.kind = Piece::kKink;
    kink.kink = sigma * p.beta_n;
    if (p.q > 0.0) seq.push_back(line(p.q));
    if (p.beta_n > 0.0) seq.push_back(kink);
    if (d.point_curve_length > 0.0) seq.push_back(arc(d.point_curve_length, p.r0));
    if (d.switch_curve_length > 0.0) seq.push_back(arc(d.switch_curve_length, p.r));
    // behind the frog: straight, or an arc of radius R1 when given
    if (p.r1 > 0.0) {
      if (d.k > 0.0) seq.push_back(line(d.k));
      if (p.m > 0.0) seq.push_back(arc(p.m, p.r1));
    } else if (d.k + p.m > 0.0) {
      seq.push_back(line(d.k + p.m));
    }
    if (!sec.facing) {
      // trailing: run from the frog back to the points, turning the other way
      std::reverse(seq.begin(), seq.end());
      for (Piece& q : seq) {
        q.k0 = -q.k0;
        q.k1 = -q.k1;
        q.kink = -q.kink;
      }
    }
    for (Piece& q : seq) Add(q, i);
    f.friction = sec.friction;
    char detail[200];
    std::snprintf(detail, sizeof detail,
                  "%s %s: full length %.3f m, theoretical length %.3f m, tangent before the frog %.1f mm",
                  sec.left ? "left" : "right", sec.facing ? "facing" : "trailing", d.full_length, d.theoretical_length,
                  d.k * 1e3);
    g.sections.push_back({"switch", start, s - start, detail});
  }
  void Section(const PointSection& sec, std::size_t i, double start, SectionFunctions& f) {
    Require(sec.x.size() == sec.y.size() && sec.x.size() >= 2, i, "a point curve needs >= 2 (x, y) points");
    for (std::size_t k = 0; k < sec.x.size(); ++k)
      Require(std::abs(sec.x[k]) <= kMaxLayoutPlan && std::abs(sec.y[k]) <= kMaxLayoutPlan, i,
              "point " + std::to_string(k + 1) + " lies beyond " + FormatNumber(kMaxLayoutPlan) + " m");
    Piece p;
    p.kind = Piece::kParametric;
    try {
      p.curve = std::make_shared<PointCurve>(sec.x, sec.y);
    } catch (const std::invalid_argument& e) {
      Require(false, i, e.what());
    }
    p.length = p.curve->length();
    Add(p, i);
    auto table = [&](const std::vector<double>& at, const std::vector<double>& v, Ramp* r, const char* what) {
      Require(at.size() == v.size(), i, std::string(what) + ": distances and values differ in number");
      for (std::size_t k = 0; k < at.size(); ++k) {
        Require(k == 0 || at[k] > at[k - 1], i, std::string(what) + ": distances must increase");
        Require(at[k] >= -1e-9 && at[k] <= p.length + 1e-6, i,
                std::string(what) + ": distance " + FormatNumber(at[k]) + " m outside the curve (length " +
                    FormatNumber(p.length) + " m)");
        r->Add(start + at[k], v[k]);
      }
    };
    table(sec.cant_s, sec.cant_left, &cant_l, "cant");
    table(sec.cant_s, sec.cant_right, &cant_r, "cant");
    table(sec.widening_s, sec.widening, &widen, "widening");
    f.friction = sec.friction;
    g.sections.push_back({"points", start, p.length, std::to_string(sec.x.size()) + " points"});
  }
};

// the track sampled every layout.step (and at its end)
void Sample(const TrackLayout& layout, const Horizontal& h, const Vertical& vertical, TrackGeometry& g) {
  const std::vector<Piece>& pieces = h.pieces;
  const double total = h.s;
  const std::size_t n = static_cast<std::size_t>(std::floor(total / layout.step + 1e-9)) + 1;
  std::vector<double> grid;
  for (std::size_t k = 0; k < n; ++k) grid.push_back(static_cast<double>(k) * layout.step);
  if (total - grid.back() > 1e-9) grid.push_back(total);
  std::size_t pi = 0;
  double prev_psi = 0.0;
  for (double q : grid) {
    while (pi + 1 < pieces.size() && q >= pieces[pi].s0 + pieces[pi].length) ++pi;
    // a kink at q belongs to what follows it
    while (pi + 1 < pieces.size() && pieces[pi].length == 0.0) ++pi;
    const Piece& p = pieces[pi];
    State at = PieceState(p, std::clamp(q - p.s0, 0.0, p.length));
    // unwrap headings of parametric pieces against the previous sample
    if (!g.heading.empty()) {
      while (at.psi - prev_psi > kPi) at.psi -= 2.0 * kPi;
      while (at.psi - prev_psi < -kPi) at.psi += 2.0 * kPi;
    }
    prev_psi = at.psi;
    g.s.push_back(q);
    g.x.push_back(at.x);
    g.y.push_back(at.y);
    g.heading.push_back(at.psi);
    g.curvature.push_back(at.kappa);
    double grade = 0.0;
    g.z.push_back(vertical.At(q, &grade));
    g.grade.push_back(grade);
    g.cant_left.push_back(h.cant_l.At(q));
    g.cant_right.push_back(h.cant_r.At(q));
    g.widening.push_back(h.widen.At(q));
    const SectionFunctions& f = h.fn[p.section];
    const bool curve = std::holds_alternative<CurveSection>(layout.horizontal[p.section]);
    const double left_run = curve && f.right_outer ? f.friction.inner : f.friction.outer;
    const double right_run = curve && !f.right_outer ? f.friction.inner : f.friction.outer;
    g.friction_left_running.push_back(left_run);
    g.friction_right_running.push_back(right_run);
    g.friction_left_flange.push_back(curve && f.right_outer ? f.friction.inner : f.friction.flange);
    g.friction_right_flange.push_back(curve && !f.right_outer ? f.friction.inner : f.friction.flange);
    g.friction_angle_from.push_back(f.friction.angle_from);
    g.friction_angle_to.push_back(f.friction.angle_to);
  }
}

}  // namespace

TrackGeometry BuildTrack(const TrackLayout& layout) {
  if (!(layout.step > 0.0 && layout.step <= 10.0)) throw std::invalid_argument("track step must be in (0, 10] m");
  if (!(layout.rail_distance > 0.5 && layout.rail_distance < 3.0))
    throw std::invalid_argument("rail distance must be between 0.5 and 3 m");
  if (layout.horizontal.empty()) throw std::invalid_argument("the layout has no horizontal section");
  TrackGeometry g;
  g.name = layout.name;
  g.rail_distance = layout.rail_distance;
  Horizontal h{layout, g, {}, {}, {}, {}, {}, 0.0};
  for (std::size_t i = 0; i < layout.horizontal.size(); ++i) {
    const double start = h.s;
    SectionFunctions f;
    std::visit([&](const auto& sec) { h.Section(sec, i, start, f); }, layout.horizontal[i]);
    h.fn.push_back(f);
  }
  // zero cant/widening where no section sets them
  for (Ramp* r : {&h.cant_l, &h.cant_r, &h.widen})
    if (r->s.empty()) r->Add(0.0, 0.0);
  const Vertical vertical(layout);
  Place(h.pieces, g);
  Sample(layout, h, vertical, g);
  return g;
}

}  // namespace flange::tracks
