#include "flange/runtime/vehicle/coupling.h"

#include <algorithm>
#include <cmath>

namespace flange::runtime {
namespace {

// F(v) of a curve through (0, 0), zero for v <= 0 (the part is not engaged)
double Engaged(const Curve& c, double v) { return v > 0.0 ? c.At(v) : 0.0; }

// the stroke at which a curve's force reaches p (its inverse on rising parts)
double StrokeAt(const Curve& c, double p) {
  if (p <= 0.0) return 0.0;
  for (std::size_t i = 1; i < c.x.size(); ++i)
    if (c.y[i] >= p && c.y[i] > c.y[i - 1])
      return c.x[i - 1] + (c.x[i] - c.x[i - 1]) * (p - c.y[i - 1]) / (c.y[i] - c.y[i - 1]);
  // beyond the last point: its segment continued
  const std::size_t n = c.x.size();
  return c.x[n - 1] + (p - c.y[n - 1]) * (c.x[n - 1] - c.x[n - 2]) / (c.y[n - 1] - c.y[n - 2]);
}

std::string CurveProblem(const Curve& c, const char* what) {
  const std::string w(what);
  if (c.x.size() < 2 || c.x.size() != c.y.size()) return w + " needs two points or more, one force per stroke";
  if (c.x.front() != 0.0 || c.y.front() != 0.0) return w + " must start at stroke 0 with force 0";
  for (std::size_t i = 1; i < c.x.size(); ++i) {
    if (!(c.x[i] > c.x[i - 1]) || !std::isfinite(c.x[i])) return w + "'s strokes must increase";
    if (!(c.y[i] >= c.y[i - 1]) || !std::isfinite(c.y[i])) return w + "'s forces must not fall";
  }
  if (!(c.y.back() > c.y[c.y.size() - 2])) return w + "'s last segment must rise (it is continued beyond its end)";
  return "";
}

}  // namespace

Coupling::Forces Coupling::At(double stroke, double rate) const {
  Forces f;
  f.buffer = Engaged(buffer, compression - stroke);
  f.draw = Engaged(draw, extension + stroke - slack);
  f.friction = friction * (f.buffer + f.draw) * std::tanh(rate / friction_velocity);
  f.tension = f.draw - f.buffer + f.friction;
  return f;
}

void Coupling::Tighten(double preload) {
  compression = StrokeAt(buffer, preload);
  extension = StrokeAt(draw, preload);
}

std::string Coupling::Problem() const {
  if (body_a == body_b || body_a < 0 || body_b < 0) return "it must join two bodies";
  if (!((point_b - point_a).norm() > 1e-3)) return "its pivots must lie apart (at least 1 mm)";
  if (std::string p = CurveProblem(buffer, "the buffers' characteristic"); !p.empty()) return p;
  if (std::string p = CurveProblem(draw, "the draw gear's characteristic"); !p.empty()) return p;
  if (!(slack >= 0.0 && slack <= 1.0)) return "its slack must be in [0, 1] m";
  if (!(compression >= 0.0 && extension >= 0.0) || (slack > 0.0 && (compression > 0.0 || extension > 0.0)))
    return "a tightened coupling has no slack";
  if (!(friction >= 0.0 && friction <= 1.0)) return "its friction coefficient must be in [0, 1]";
  if (!(friction_velocity > 0.0 && friction_velocity <= 1.0)) return "its friction velocity must be in (0, 1] m/s";
  return "";
}

}  // namespace flange::runtime
