// Cubic smoothing spline (Reinsch 1967, "Smoothing by spline functions").
//
// Minimises  sum_i w_i (z_i - f(y_i))^2 + lambda * integral f''(y)^2 dy
// over natural cubic splines f. lambda = 0 interpolates. Units follow the
// data: with y, z in mm, lambda is in mm^3.
#pragma once

#include <vector>

namespace flange {

struct SplineValue {
  double f{};    // value
  double df{};   // first derivative
  double d2f{};  // second derivative
};

class SmoothingSpline {
 public:
  SmoothingSpline() = default;
  // y strictly increasing, same size as z (>= 3 points); weights empty = 1.
  SmoothingSpline(const std::vector<double>& y, const std::vector<double>& z, double lambda,
                  const std::vector<double>& weights = {});

  // Value and derivatives at y. Outside [y_min, y_max] the spline continues
  // as the straight line of its end slope (f'' = 0 at natural ends).
  SplineValue Evaluate(double y) const;

  double y_min() const { return knots_.front(); }
  double y_max() const { return knots_.back(); }
  const std::vector<double>& knots() const { return knots_; }
  // Fitted values at the knots (equal to the data when lambda = 0).
  const std::vector<double>& values() const { return values_; }

 private:
  std::vector<double> knots_;   // y_i (n)
  std::vector<double> values_;  // f(y_i) (n)
  std::vector<double> second_;  // f''(y_i) (n), zero at both ends
};

}  // namespace flange
