#include "flange/runtime/contact/hertz.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace flange::runtime {

double EllipticK(double k) {
  // K(k) = pi / (2 AGM(1, sqrt(1 - k^2)))
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40 && std::abs(a - b) > 1e-16 * a; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return std::numbers::pi / (2.0 * a);
}

namespace {

// The AGM from (1, b) with the c sequence from c_0 = c: returns
// sum 2^(n-1) c_n^2 and leaves the mean in *a (K = pi / (2 a)).
double AgmSum(double b, double c, double* a_out) {
  double a = 1.0, sum = 0.5 * c * c, p = 0.5;
  for (int i = 0; i < 40 && std::abs(c) > 1e-17; ++i) {
    const double an = 0.5 * (a + b);
    c = 0.5 * (a - b);
    b = std::sqrt(a * b);
    a = an;
    p *= 2.0;
    sum += p * c * c;
  }
  *a_out = a;
  return sum;
}

}  // namespace

double EllipticE(double k) {
  // E(k) = K(k) (1 - sum 2^(n-1) c_n^2), c_0 = k
  double a;
  const double sum = AgmSum(std::sqrt(1.0 - k * k), k, &a);
  return std::numbers::pi / (2.0 * a) * (1.0 - sum);
}

double EllipticKMinusE(double kc) {
  // K - E = K sum 2^(n-1) c_n^2, the AGM started from k' itself
  double a;
  const double sum = AgmSum(kc, std::sqrt(std::max(0.0, 1.0 - kc * kc)), &a);
  return std::numbers::pi / (2.0 * a) * sum;
}

namespace {

// ratio of curvature sums (>= 1) for eccentricity e
double CurvatureRatio(double e) {
  const double g2 = 1.0 - e * e, K = EllipticK(e), E = EllipticE(e);
  return (E / g2 - K) / (K - E);
}

// eccentricity for a curvature ratio r >= 1 (bisection; the ratio grows with e)
double Eccentricity(double r) {
  if (r <= 1.0 + 1e-12) return 0.0;
  double lo = 0.0, hi = 1.0 - 1e-16;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid < 1e-8 || CurvatureRatio(mid) < r ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

void HertzCoefficients(double theta, double* m, double* n) {
  const double c = std::cos(theta);
  if (!(c >= 0.0 && c < 1.0)) throw std::invalid_argument("Hertz: theta must be in (0, pi/2]");
  const double e = Eccentricity((1.0 + c) / (1.0 - c));
  const double g2 = 1.0 - e * e, E = EllipticE(e);
  *m = std::cbrt(2.0 * E / (std::numbers::pi * g2));
  *n = std::cbrt(2.0 * std::sqrt(g2) * E / std::numbers::pi);
}

double HertzPatch::area() const { return std::numbers::pi * a * b; }

namespace {

// m, n and K(e) of the patch's eccentricity e = sqrt(1 - (n/m)^2),
// tabulated against u = log(curvature ratio) in [0, 14] (ratios up to
// 1.2e6), linear interpolation: within 2e-7 relative of the exact solution
// (checked in hertz_test). The entries are filled a block at a time when a
// lookup first needs them (a run's contacts touch a few of its 65 blocks),
// each by the same arithmetic as a table filled whole; safe across threads.
class CoefficientTable {
 public:
  static constexpr int kN = 4096;
  static constexpr double kUMax = 14.0;

  void At(double ratio, double* m, double* n, double* k) {
    const double u = std::clamp(std::log(ratio), 0.0, kUMax) / kUMax * kN;
    const int i = std::min(static_cast<int>(u), kN - 1);
    Need(i / kBlock);
    Need((i + 1) / kBlock);
    const double f = u - i;
    *m = m_[i] + f * (m_[i + 1] - m_[i]);
    *n = n_[i] + f * (n_[i + 1] - n_[i]);
    *k = k_[i] + f * (k_[i + 1] - k_[i]);
  }

 private:
  static constexpr int kBlock = 64, kBlocks = kN / kBlock + 1;

  void Need(int block) {
    if (filled_[block].load(std::memory_order_acquire)) return;
    const std::lock_guard<std::mutex> lock(fill_);
    if (filled_[block].load(std::memory_order_relaxed)) return;
    for (int i = block * kBlock; i < std::min((block + 1) * kBlock, kN + 1); ++i) Fill(i);
    filled_[block].store(true, std::memory_order_release);
  }

  void Fill(int i) {
    const double r = std::exp(kUMax * i / kN);
    // cos(theta) = (r - 1) / (r + 1)
    const double theta = std::acos((r - 1.0) / (r + 1.0));
    if (i == 0) {
      m_[i] = n_[i] = 1.0;
    } else {
      HertzCoefficients(theta, &m_[i], &n_[i]);
    }
    k_[i] = EllipticK(std::sqrt(std::max(0.0, 1.0 - (n_[i] / m_[i]) * (n_[i] / m_[i]))));
  }

  double m_[kN + 1], n_[kN + 1], k_[kN + 1];
  std::array<std::atomic<bool>, kBlocks> filled_{};
  std::mutex fill_;
};

void FastCoefficients(double ratio, double* m, double* n, double* k) {
  static CoefficientTable t;
  t.At(ratio, m, n, k);
}

}  // namespace

void HertzCoefficientsFast(double curvature_ratio, double* m, double* n) {
  double k = 0.0;
  FastCoefficients(curvature_ratio, m, n, &k);
}

HertzPatch Hertz(double A, double B, double N, const Material& mat) {
  if (!(A > 0.0) || !(B > 0.0)) throw std::invalid_argument("Hertz: curvature sums A and B must be positive");
  if (!(N > 0.0)) throw std::invalid_argument("Hertz: normal force must be positive");
  HertzPatch p;
  double elliptic_k = 0.0;  // K(e) of the patch's eccentricity
  FastCoefficients(std::max(A, B) / std::min(A, B), &p.m, &p.n, &elliptic_k);
  const double k = (1.0 - mat.poisson * mat.poisson) / (std::numbers::pi * mat.young);
  const double base = std::cbrt(3.0 * std::numbers::pi * N * 2.0 * k / (4.0 * (A + B)));
  // the major axis lies along the direction of the smaller curvature sum
  const double major = p.m * base, minor = p.n * base;
  p.a = A <= B ? major : minor;
  p.b = A <= B ? minor : major;
  p.max_pressure = 3.0 * N / (2.0 * std::numbers::pi * p.a * p.b);
  // approach delta = p0 b_minor K(e) / E* (Johnson 1985, §4.2), 1/E* = 2 pi k,
  // e = sqrt(1 - (minor/major)^2)
  p.penetration = p.max_pressure * minor * elliptic_k * 2.0 * std::numbers::pi * k;
  return p;
}

}  // namespace flange::runtime
