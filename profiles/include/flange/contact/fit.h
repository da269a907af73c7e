// Least-squares fits and small nonlinear systems, solved with Ceres (the
// only Ceres translation unit of flange::contact).
#pragma once
#include <functional>
#include <vector>

namespace flange::contact {

struct LineFit {
  double intercept = 0;
  double slope = 0;
  bool converged = false;
};

// Minimises sum_i w_i (v_i - intercept - slope * x_i)^2. x, v, w: same size
// (>= 2 points with positive weight).
LineFit WeightedLineFit(const std::vector<double>& x, const std::vector<double>& v, const std::vector<double>& w);

// Solves residuals(x) = 0 for two unknowns from the start x (Levenberg-
// Marquardt on numeric derivatives). residuals returns false where it cannot
// be evaluated. True when the residual norm falls below tolerance.
bool SolveTwo(const std::function<bool(const double* x, double* residual)>& residuals, double x[2], double tolerance);

}  // namespace flange::contact
