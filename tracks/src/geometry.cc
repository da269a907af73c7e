#include "flange/tracks/geometry.h"
#include "flange/formats/text_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "flange/tracks/cubic_spline.h"

namespace flange::tracks {
namespace {

constexpr double kPi = std::numbers::pi;
// the extent of a layout's point sections: plan coordinates and distances
// (m) and heights (m, beyond any mountain railway's rise)
constexpr double kMaxPlan = 1e6, kMaxHeight = 1e4;

// 8-point Gauss-Legendre nodes and weights on [-1, 1]
constexpr double kGlX[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                            0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr double kGlW[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                            0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

// A plane curve given by a parameter t in [0, t_end], with its arc length.
class ParamCurve {
 public:
  virtual ~ParamCurve() = default;
  virtual void Eval(double t, double p[2], double d1[2], double d2[2]) const = 0;
  double t_end() const { return t_end_; }
  double length() const { return s_.back(); }
  void Tabulate(double t_end) {
    t_end_ = t_end;
    const int n = std::max(200, static_cast<int>(t_end / 0.05));
    t_.resize(static_cast<std::size_t>(n) + 1);
    s_.resize(t_.size());
    s_[0] = 0.0;
    for (int i = 0; i <= n; ++i) t_[static_cast<std::size_t>(i)] = t_end * i / n;
    for (std::size_t i = 1; i < t_.size(); ++i) {
      const double a = t_[i - 1], b = t_[i];
      double sum = 0.0;
      for (int g = 0; g < 8; ++g) {
        double p[2], d1[2], d2[2];
        Eval(0.5 * (a + b) + 0.5 * (b - a) * kGlX[g], p, d1, d2);
        sum += kGlW[g] * std::hypot(d1[0], d1[1]);
      }
      s_[i] = s_[i - 1] + 0.5 * (b - a) * sum;
    }
  }
  // parameter at arc length u (Newton from the tabulated guess)
  double ParamAt(double u) const {
    const auto it = std::upper_bound(s_.begin(), s_.end(), u);
    std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s_.begin(), 1)) - 1;
    i = std::min(i, s_.size() - 2);
    double t = t_[i] + (u - s_[i]) / (s_[i + 1] - s_[i]) * (t_[i + 1] - t_[i]);
    for (int k = 0; k < 3; ++k) {
      // arc length from t_i to t by 8-point Gauss-Legendre
      double sum = 0.0;
      for (int g = 0; g < 8; ++g) {
        double p[2], d1[2], d2[2];
        Eval(0.5 * (t_[i] + t) + 0.5 * (t - t_[i]) * kGlX[g], p, d1, d2);
        sum += kGlW[g] * std::hypot(d1[0], d1[1]);
      }
      const double s = s_[i] + 0.5 * (t - t_[i]) * sum;
      double p[2], d1[2], d2[2];
      Eval(t, p, d1, d2);
      t -= (s - u) / std::hypot(d1[0], d1[1]);
    }
    return std::clamp(t, 0.0, t_end_);
  }

 private:
  double t_end_ = 0;
  std::vector<double> t_, s_;
};

// Cubic parabola y = sigma x^3 / (6 R X) (entry) or its mirror (exit).
class CubicParabola : public ParamCurve {
 public:
  CubicParabola(double radius, double x_len, double sigma, bool exit)
      : c_(sigma / (6.0 * radius * x_len)), x_(x_len), exit_(exit) {
    Tabulate(x_len);
  }
  void Eval(double t, double p[2], double d1[2], double d2[2]) const override {
    p[0] = t;
    d1[0] = 1.0;
    d2[0] = 0.0;
    if (!exit_) {
      p[1] = c_ * t * t * t;
      d1[1] = 3.0 * c_ * t * t;
      d2[1] = 6.0 * c_ * t;
    } else {  // e(t) = diag(1, -1) (q(X) - q(X - t))
      const double w = x_ - t;
      p[1] = -c_ * (x_ * x_ * x_ - w * w * w);
      d1[1] = -3.0 * c_ * w * w;
      d2[1] = 6.0 * c_ * w;
    }
  }

 private:
  double c_, x_;
  bool exit_;
};

// Spline through points, parametrised by chord length.
class PointCurve : public ParamCurve {
 public:
  PointCurve(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<double> t{0.0};
    for (std::size_t i = 1; i < x.size(); ++i) {
      const double c = std::hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
      if (!(c > 0.0))
        throw std::invalid_argument("point curve: points " + std::to_string(i) + " and " + std::to_string(i + 1) +
                                    " coincide");
      t.push_back(t.back() + c);
    }
    sx_ = CubicSpline(t, x);
    sy_ = CubicSpline(t, y);
    Tabulate(t.back());
  }
  void Eval(double t, double p[2], double d1[2], double d2[2]) const override {
    p[0] = sx_.Value(t);
    p[1] = sy_.Value(t);
    d1[0] = sx_.Slope(t);
    d1[1] = sy_.Slope(t);
    d2[0] = sx_.Second(t);
    d2[1] = sy_.Second(t);
  }

 private:
  CubicSpline sx_, sy_;
};

struct Piece {
  enum Kind { kLine, kArc, kClothoid, kParametric, kKink } kind = kLine;
  double length = 0;
  double k0 = 0, k1 = 0;  // curvature at start / end (analytic pieces)
  double kink = 0;        // heading jump (kKink)
  std::shared_ptr<const ParamCurve> curve;
  std::size_t section = 0;
  // placement, filled while sampling
  double s0 = 0, x0 = 0, y0 = 0, psi0 = 0, rot = 0, cx = 0, cy = 0;
};

struct State {
  double x = 0, y = 0, psi = 0, kappa = 0;
};

// State at arc length u into piece p, from its start placement.
State PieceState(const Piece& p, double u) {
  State st;
  switch (p.kind) {
    case Piece::kLine:
      st = {p.x0 + u * std::cos(p.psi0), p.y0 + u * std::sin(p.psi0), p.psi0, 0.0};
      break;
    case Piece::kArc: {
      const double k = p.k0;
      st.psi = p.psi0 + k * u;
      st.x = p.x0 + (std::sin(st.psi) - std::sin(p.psi0)) / k;
      st.y = p.y0 - (std::cos(st.psi) - std::cos(p.psi0)) / k;
      st.kappa = k;
      break;
    }
    case Piece::kClothoid: {
      const double dk = (p.k1 - p.k0) / p.length;
      auto psi = [&](double v) { return p.psi0 + p.k0 * v + 0.5 * dk * v * v; };
      // composite Gauss-Legendre over sub-intervals of at most 1 m
      const int n = std::max(1, static_cast<int>(std::ceil(u / 1.0)));
      double sx = 0.0, sy = 0.0;
      for (int i = 0; i < n; ++i) {
        const double a = u * i / n, b = u * (i + 1) / n;
        for (int g = 0; g < 8; ++g) {
          const double v = 0.5 * (a + b) + 0.5 * (b - a) * kGlX[g];
          sx += 0.5 * (b - a) * kGlW[g] * std::cos(psi(v));
          sy += 0.5 * (b - a) * kGlW[g] * std::sin(psi(v));
        }
      }
      st = {p.x0 + sx, p.y0 + sy, psi(u), p.k0 + dk * u};
      break;
    }
    case Piece::kParametric: {
      double q[2], d1[2], d2[2];
      p.curve->Eval(p.curve->ParamAt(u), q, d1, d2);
      const double c = std::cos(p.rot), s = std::sin(p.rot);
      const double lx = q[0] - p.cx, ly = q[1] - p.cy;
      st.x = p.x0 + c * lx - s * ly;
      st.y = p.y0 + s * lx + c * ly;
      st.psi = p.rot + std::atan2(d1[1], d1[0]);
      st.kappa = (d1[0] * d2[1] - d1[1] * d2[0]) / std::pow(std::hypot(d1[0], d1[1]), 3);
      break;
    }
    case Piece::kKink:
      st = {p.x0, p.y0, p.psi0 + p.kink, 0.0};
      break;
  }
  return st;
}

// Piecewise linear function of s with quadratic blends at chosen kinks.
struct Blend {
  double s = 0, m1 = 0, m2 = 0, length = 0;
};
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
      Require(std::abs(sec.x[k]) <= kMaxPlan && std::abs(sec.y[k]) <= kMaxPlan, i,
              "point " + std::to_string(k + 1) + " lies beyond " + FormatNumber(kMaxPlan) + " m");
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

// The vertical profile: slopes joined by smoothing arcs, and point sections
// (cubic splines), one after another from z = 0.
class Vertical {
 public:
  explicit Vertical(const TrackLayout& layout) {
    double vs = 0.0, vz = 0.0, last_grade = 0.0;
    for (std::size_t i = 0; i < layout.vertical.size(); ++i) {
      const std::string name = "vertical section " + std::to_string(i + 1);
      std::visit(
          [&](const auto& sec) {
            using T = std::decay_t<decltype(sec)>;
            VPiece p;
            p.s0 = vs;
            p.z0 = vz;
            if constexpr (std::is_same_v<T, SlopeSection>) {
              if (!(sec.length > 0.0)) throw std::invalid_argument(name + ": length must be positive");
              if (!(std::abs(sec.grade) < 0.1)) throw std::invalid_argument(name + ": grade beyond 100 ppt");
              if (sec.radius < 0.0) throw std::invalid_argument(name + ": smoothing radius must be >= 0");
              p.length = sec.length;
              p.grade = sec.grade;
              if (i > 0 && sec.radius > 0.0 && sec.grade != last_grade) {
                const double lb = sec.radius * std::abs(sec.grade - last_grade);
                if (lb > std::min(sec.length, vp_.back().length))
                  throw std::invalid_argument(name + ": the smoothing arc (" + FormatNumber(lb) +
                                              " m) is longer than the sections it joins");
                blends_.push_back({vs, last_grade, sec.grade, lb});
              }
              last_grade = sec.grade;
              vz += sec.grade * sec.length;
            } else {
              if (sec.s.size() < 2 || sec.s.size() != sec.z.size())
                throw std::invalid_argument(name + ": a point section needs >= 2 (s, z) points");
              if (sec.s.front() != 0.0) throw std::invalid_argument(name + ": the first distance must be 0");
              for (std::size_t k = 0; k < sec.s.size(); ++k)
                if (!(std::abs(sec.s[k]) <= kMaxPlan && std::abs(sec.z[k]) <= kMaxHeight))
                  throw std::invalid_argument(name + ": point " + std::to_string(k + 1) + " lies beyond " +
                                              FormatNumber(kMaxPlan) + " m along or " + FormatNumber(kMaxHeight) +
                                              " m in height");
              try {
                p.spline = std::make_shared<CubicSpline>(sec.s, sec.z);
              } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(name + ": " + e.what());
              }
              p.length = sec.s.back();
              p.z0 = vz - sec.z.front();
              vz = p.z0 + sec.z.back();
              last_grade = p.spline->Slope(p.length);
            }
            vs += p.length;
            vp_.push_back(p);
          },
          layout.vertical[i]);
    }
  }
  // the height at q (m) and the grade there
  double At(double q, double* grade) const {
    *grade = 0.0;
    if (vp_.empty()) return 0.0;
    const VPiece* p = &vp_.back();
    for (const VPiece& v : vp_)
      if (q < v.s0 + v.length) {
        p = &v;
        break;
      }
    double z;
    const double u = std::min(q - p->s0, p->length);
    if (p->spline) {
      z = p->z0 + p->spline->Value(u);
      *grade = q <= p->s0 + p->length ? p->spline->Slope(u) : 0.0;
    } else {
      z = p->z0 + p->grade * u;
      *grade = q <= p->s0 + p->length ? p->grade : 0.0;
    }
    for (const Blend& b : blends_) {
      const double t = q - b.s + 0.5 * b.length;
      if (t <= 0.0 || t >= b.length) continue;
      z += (b.m2 - b.m1) * t * t / (2.0 * b.length) - (q >= b.s ? (b.m2 - b.m1) * (q - b.s) : 0.0);
      *grade = b.m1 + (b.m2 - b.m1) * t / b.length;
    }
    return z;
  }

 private:
  struct VPiece {
    double s0 = 0, z0 = 0, length = 0, grade = 0;
    std::shared_ptr<CubicSpline> spline;
  };
  std::vector<VPiece> vp_;
  std::vector<Blend> blends_;
};

// each piece's start point, heading and (parametric pieces) frame; the kinks
void Place(std::vector<Piece>& pieces, TrackGeometry& g) {
  State st;
  for (Piece& p : pieces) {
    p.x0 = st.x;
    p.y0 = st.y;
    p.psi0 = st.psi;
    if (p.kind == Piece::kParametric) {
      double q[2], d1[2], d2[2];
      p.curve->Eval(0.0, q, d1, d2);
      p.cx = q[0];
      p.cy = q[1];
      p.rot = st.psi - std::atan2(d1[1], d1[0]);
    }
    if (p.kind == Piece::kKink) {
      g.kink_s.push_back(p.s0);
      g.kink_angle.push_back(p.kink);
    }
    st = PieceState(p, p.length);
  }
}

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
