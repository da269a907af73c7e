// The horizontal alignment's pieces (BuildTrack, geometry.cc): lines, arcs
// and clothoids in closed form, and parametric plane curves (the cubic
// parabola of §1.4.2.4.2.3, splines through points) by their arc length;
// each piece placed after the one before it. Internal to tracks/.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

#include "flange/tracks/cubic_spline.h"
#include "flange/tracks/geometry.h"

namespace flange::tracks::plan {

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
State PieceState(const Piece& p, double u);

// each piece's start point, heading and (parametric pieces) frame, one after
// another from the origin along +x; the kinks into g
void Place(std::vector<Piece>& pieces, TrackGeometry& g);

}  // namespace flange::tracks::plan
