#include "flange/runtime/track/rail_motion.h"

#include <muParser.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flange::runtime {

namespace {
constexpr double kStepS = 1e-4;  // m: d/ds's five-point step
constexpr double kStepT = 1e-5;  // s: d/dt's
}  // namespace

// The compiled expressions and the variables they read (bound by address,
// hence on the heap and rebuilt on copy).
struct RailMotion::Expressions {
  std::array<std::string, 4> text;
  std::array<std::unique_ptr<mu::Parser>, 4> parser;
  std::array<bool, 4> uses_t{}, uses_s{};
  mutable double t = 0, s = 0, wheelset = 1;

  explicit Expressions(const std::array<std::string, 4>& given) : text(given) {
    for (std::size_t c = 0; c < 4; ++c) {
      if (text[c].empty()) continue;
      auto p = std::make_unique<mu::Parser>();
      try {
        p->DefineVar("t", &t);
        p->DefineVar("s", &s);
        p->DefineVar("wheelset", &wheelset);
        p->DefineConst("pi", std::numbers::pi);
        p->DefineConst("g", 9.81);
        p->SetExpr(text[c]);
        const mu::varmap_type& used = p->GetUsedVar();
        uses_t[c] = used.count("t") > 0;
        uses_s[c] = used.count("s") > 0;
        // compiles to bytecode: later evaluations never allocate
        const double v = p->Eval();
        if (!std::isfinite(v)) throw std::invalid_argument("is not finite at t = 0, s = 0, wheelset = 1");
      } catch (const mu::Parser::exception_type& e) {
        throw std::invalid_argument(std::string(kNames[c]) + " = '" + text[c] + "': " + e.GetMsg());
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string(kNames[c]) + " = '" + text[c] + "' " + e.what());
      }
      parser[c] = std::move(p);
    }
  }

  void AddTo(double at_t, double at_s, int ws, RailOffsets* r) const {
    t = at_t, s = at_s, wheelset = ws;
    for (std::size_t c = 0; c < 4; ++c) {
      if (!parser[c]) continue;
      const mu::Parser& p = *parser[c];
      const double v = p.Eval();
      const double slope = uses_s[c] ? p.Diff(&s, at_s, kStepS) : 0.0;
      const double rate = uses_t[c] ? p.Diff(&t, at_t, kStepT) : 0.0;
      const std::size_t side = c % 2;
      if (c < 2) {
        r->z[side] += v, r->z_slope[side] += slope, r->z_rate[side] += rate;
      } else {
        r->y[side] += v, r->y_slope[side] += slope, r->y_rate[side] += rate;
      }
    }
  }
};

// A cubic Hermite spline per channel through the points.
struct RailMotion::Points {
  bool over_time = false;
  std::vector<double> x;
  std::array<std::vector<double>, 4> v, m;  // values and slopes at the points

  Points(bool time, std::vector<double> at, std::array<std::vector<double>, 4> values)
      : over_time(time), x(std::move(at)), v(std::move(values)) {
    const std::size_t n = x.size();
    if (n < 2) throw std::invalid_argument("needs at least 2 points");
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1])))
        throw std::invalid_argument("the points' " + std::string(time ? "times" : "positions") +
                                    " must increase strictly (point " + std::to_string(i + 1) + ")");
    for (std::size_t c = 0; c < 4; ++c) {
      if (v[c].empty()) continue;
      if (v[c].size() != n)
        throw std::invalid_argument(std::string(kNames[c]) + " has " + std::to_string(v[c].size()) + " values for " +
                                    std::to_string(n) + " points");
      m[c].assign(n, 0.0);  // zero at the ends: held beyond them
      for (std::size_t i = 1; i + 1 < n; ++i) {
        // the slope of the parabola through points i-1, i, i+1
        const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
        const double d0 = (v[c][i] - v[c][i - 1]) / h0, d1 = (v[c][i + 1] - v[c][i]) / h1;
        m[c][i] = (d0 * h1 + d1 * h0) / (h0 + h1);
      }
    }
  }

  void AddTo(double at_t, double at_s, RailOffsets* r) const {
    const double q = over_time ? at_t : at_s;
    const std::size_t n = x.size();
    if (q <= x.front() || q >= x.back()) {
      // held at the end values, no slope
      for (std::size_t c = 0; c < 4; ++c)
        if (!v[c].empty()) (c < 2 ? r->z : r->y)[c % 2] += q <= x.front() ? v[c].front() : v[c].back();
      return;
    }
    // the interval holding q (bisection)
    std::size_t i = 0, hi = n - 1;
    while (hi - i > 1) {
      const std::size_t mid = (i + hi) / 2;
      (x[mid] <= q ? i : hi) = mid;
    }
    const double h = x[i + 1] - x[i], u = (q - x[i]) / h;
    const double h00 = (1.0 + 2.0 * u) * (1.0 - u) * (1.0 - u), h10 = u * (1.0 - u) * (1.0 - u);
    const double h01 = u * u * (3.0 - 2.0 * u), h11 = u * u * (u - 1.0);
    const double d00 = 6.0 * u * (u - 1.0), d10 = (1.0 - u) * (1.0 - 3.0 * u);
    const double d01 = -d00, d11 = u * (3.0 * u - 2.0);
    for (std::size_t c = 0; c < 4; ++c) {
      if (v[c].empty()) continue;
      const std::size_t side = c % 2;
      (c < 2 ? r->z : r->y)[side] += h00 * v[c][i] + h10 * h * m[c][i] + h01 * v[c][i + 1] + h11 * h * m[c][i + 1];
      std::array<double, 2>& d = over_time ? (c < 2 ? r->z_rate : r->y_rate) : (c < 2 ? r->z_slope : r->y_slope);
      d[side] += d00 * v[c][i] / h + d10 * m[c][i] + d01 * v[c][i + 1] / h + d11 * m[c][i + 1];
    }
  }
};

RailMotion::RailMotion() = default;
RailMotion::~RailMotion() = default;
RailMotion::RailMotion(RailMotion&&) noexcept = default;
RailMotion& RailMotion::operator=(RailMotion&&) noexcept = default;

RailMotion::RailMotion(const RailMotion& o)
    : expressions_(o.expressions_ ? std::make_unique<Expressions>(o.expressions_->text) : nullptr),
      points_(o.points_ ? std::make_unique<Points>(*o.points_) : nullptr) {}

RailMotion& RailMotion::operator=(const RailMotion& o) {
  if (this != &o) *this = RailMotion(o);
  return *this;
}

RailMotion RailMotion::FromExpressions(const std::array<std::string, 4>& expressions) {
  RailMotion r;
  for (const std::string& e : expressions)
    if (!e.empty()) {
      r.expressions_ = std::make_unique<Expressions>(expressions);
      break;
    }
  return r;
}

RailMotion RailMotion::FromPoints(bool over_time, std::vector<double> x, std::array<std::vector<double>, 4> values) {
  RailMotion r;
  r.points_ = std::make_unique<Points>(over_time, std::move(x), std::move(values));
  return r;
}

bool RailMotion::empty() const { return !expressions_ && !points_; }

bool RailMotion::over_time() const {
  if (points_ && points_->over_time) return true;
  if (expressions_)
    for (bool u : expressions_->uses_t)
      if (u) return true;
  return false;
}

void RailMotion::AddTo(double t, double s, int wheelset, RailOffsets* r) const {
  if (expressions_) expressions_->AddTo(t, s, wheelset, r);
  if (points_) points_->AddTo(t, s, r);
}

}  // namespace flange::runtime
