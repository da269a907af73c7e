#include "flange/contact/fit.h"

#include <ceres/ceres.h>

#include <cmath>
#include <stdexcept>

namespace flange::contact {
namespace {

struct LineResidual {
  LineResidual(double x, double v, double sw) : x_(x), v_(v), sw_(sw) {}
  template <typename T>
  bool operator()(const T* const p, T* r) const {
    r[0] = T(sw_) * (T(v_) - p[0] - p[1] * T(x_));
    return true;
  }
  double x_, v_, sw_;
};

struct TwoResidual {
  explicit TwoResidual(const std::function<bool(const double*, double*)>* f) : f_(f) {}
  bool operator()(const double* x, double* r) const { return (*f_)(x, r); }
  const std::function<bool(const double*, double*)>* f_;
};

ceres::Solver::Options QuietOptions() {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.num_threads = 1;
  return o;
}

}  // namespace

LineFit WeightedLineFit(const std::vector<double>& x, const std::vector<double>& v, const std::vector<double>& w) {
  if (x.size() != v.size() || x.size() != w.size()) throw std::invalid_argument("line fit: x, v and w differ in size");
  double p[2] = {0.0, 0.0};
  ceres::Problem problem;
  int used = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(w[i] > 0.0)) continue;
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<LineResidual, 1, 2>(new LineResidual(x[i], v[i], std::sqrt(w[i]))), nullptr, p);
    ++used;
  }
  if (used < 2) throw std::invalid_argument("line fit needs at least two weighted points");
  ceres::Solver::Options o = QuietOptions();
  o.function_tolerance = 1e-16;
  o.gradient_tolerance = 1e-16;
  o.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  return {p[0], p[1], summary.IsSolutionUsable()};
}

bool SolveTwo(const std::function<bool(const double* x, double* residual)>& residuals, double x[2], double tolerance) {
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::NumericDiffCostFunction<TwoResidual, ceres::CENTRAL, 2, 2>(new TwoResidual(&residuals)), nullptr, x);
  ceres::Solver::Options o = QuietOptions();
  o.max_num_iterations = 50;
  o.function_tolerance = 1e-20;
  o.gradient_tolerance = 1e-20;
  o.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  double r[2];
  if (!summary.IsSolutionUsable() || !residuals(x, r)) return false;
  return std::hypot(r[0], r[1]) < tolerance;
}

}  // namespace flange::contact
