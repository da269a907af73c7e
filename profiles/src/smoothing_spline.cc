#include "flange/profiles/smoothing_spline.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace flange {

SmoothingSpline::SmoothingSpline(const std::vector<double>& y, const std::vector<double>& z, double lambda,
                                 const std::vector<double>& weights)
    : knots_(y), values_(z), second_(y.size(), 0.0) {
  const std::size_t n = y.size();
  if (n != z.size() || n < 3) {
    throw std::invalid_argument("SmoothingSpline: expected >= 3 points with equal y/z sizes, got " + std::to_string(n) +
                                " and " + std::to_string(z.size()));
  }
  if (!weights.empty() && weights.size() != n) {
    throw std::invalid_argument("SmoothingSpline: expected " + std::to_string(n) + " weights, got " +
                                std::to_string(weights.size()));
  }
  if (lambda < 0.0) throw std::invalid_argument("SmoothingSpline: lambda must be >= 0");
  std::vector<double> h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = y[i + 1] - y[i];
    if (!(h[i] > 0.0)) throw std::invalid_argument("SmoothingSpline: y must strictly increase");
  }
  const Eigen::Index m = static_cast<Eigen::Index>(n - 2);  // interior knots
  // Q: n x (n-2) second-difference operator, R: (n-2) tridiagonal.
  using Sparse = Eigen::SparseMatrix<double>;
  std::vector<Eigen::Triplet<double>> tq, tr;
  for (Eigen::Index j = 0; j < m; ++j) {
    const std::size_t i = static_cast<std::size_t>(j) + 1;
    tq.emplace_back(j, j, 1.0 / h[i - 1]);
    tq.emplace_back(j + 1, j, -1.0 / h[i - 1] - 1.0 / h[i]);
    tq.emplace_back(j + 2, j, 1.0 / h[i]);
    tr.emplace_back(j, j, (h[i - 1] + h[i]) / 3.0);
    if (j + 1 < m) {
      tr.emplace_back(j, j + 1, h[i] / 6.0);
      tr.emplace_back(j + 1, j, h[i] / 6.0);
    }
  }
  Sparse Q(static_cast<Eigen::Index>(n), m), R(m, m);
  Q.setFromTriplets(tq.begin(), tq.end());
  R.setFromTriplets(tr.begin(), tr.end());
  Eigen::VectorXd zv = Eigen::Map<const Eigen::VectorXd>(z.data(), static_cast<Eigen::Index>(n));
  Eigen::VectorXd winv = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!(weights[i] > 0.0)) throw std::invalid_argument("SmoothingSpline: weights must be > 0");
    winv[static_cast<Eigen::Index>(i)] = 1.0 / weights[i];
  }
  // (R + lambda Q^T W^-1 Q) gamma = Q^T z ;  f = z - lambda W^-1 Q gamma
  Sparse A = R;
  if (lambda > 0.0) A += lambda * Sparse(Q.transpose() * winv.asDiagonal() * Q);
  Eigen::SimplicialLDLT<Sparse> solver(A);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("SmoothingSpline: factorisation failed");
  }
  const Eigen::VectorXd gamma = solver.solve(Q.transpose() * zv);
  if (lambda > 0.0) {
    const Eigen::VectorXd f = zv - lambda * (winv.asDiagonal() * (Q * gamma));
    for (std::size_t i = 0; i < n; ++i) values_[i] = f[static_cast<Eigen::Index>(i)];
  }
  for (Eigen::Index j = 0; j < m; ++j) second_[static_cast<std::size_t>(j) + 1] = gamma[j];
}

SplineValue SmoothingSpline::Evaluate(double y) const {
  const std::size_t n = knots_.size();
  if (n == 0) return {};
  if (y <= knots_.front() || y >= knots_.back()) {
    // linear continuation with the end slope
    const bool lo = y <= knots_.front();
    const std::size_t i = lo ? 0 : n - 2;
    const double h = knots_[i + 1] - knots_[i];
    const double slope_lo = (values_[i + 1] - values_[i]) / h - h * (2.0 * second_[i] + second_[i + 1]) / 6.0;
    const double slope_hi = (values_[i + 1] - values_[i]) / h + h * (second_[i] + 2.0 * second_[i + 1]) / 6.0;
    const double y0 = lo ? knots_.front() : knots_.back();
    const double f0 = lo ? values_.front() : values_.back();
    const double s = lo ? slope_lo : slope_hi;
    return {f0 + s * (y - y0), s, 0.0};
  }
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), y);
  const std::size_t i = static_cast<std::size_t>(it - knots_.begin()) - 1;
  const double h = knots_[i + 1] - knots_[i];
  const double a = (knots_[i + 1] - y) / h;
  const double b = 1.0 - a;
  const double gi = second_[i], gj = second_[i + 1];
  SplineValue v;
  v.f = a * values_[i] + b * values_[i + 1] + ((a * a * a - a) * gi + (b * b * b - b) * gj) * h * h / 6.0;
  v.df = (values_[i + 1] - values_[i]) / h - (3.0 * a * a - 1.0) / 6.0 * h * gi + (3.0 * b * b - 1.0) / 6.0 * h * gj;
  v.d2f = a * gi + b * gj;
  return v;
}

}  // namespace flange
