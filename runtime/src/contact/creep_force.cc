#include "flange/runtime/contact/creep_force.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flange/runtime/contact/kalker_coefficients.h"

namespace flange::runtime {
namespace {

void CheckPatch(const PatchInput& p) {
  if (!(p.a > 0.0 && p.b > 0.0)) throw std::invalid_argument("creep force: semi-axes must be positive");
  if (!(p.normal_force >= 0.0)) throw std::invalid_argument("creep force: normal force must be >= 0");
  if (!(p.friction >= 0.0)) throw std::invalid_argument("creep force: friction must be >= 0");
}

}  // namespace

CreepForce LinearKalker(const PatchInput& p, const Creepage& c) {
  CheckPatch(p);
  const KalkerCoefficients k = Kalker(p.a / p.b, p.material.poisson);
  const double G = p.material.shear(), ab = p.a * p.b;
  return {-G * ab * k.c11 * c.xi, -G * ab * (k.c22 * c.eta + std::sqrt(ab) * k.c23 * c.phi), 1.0};
}

double LinearKalkerMoment(const PatchInput& p, const Creepage& c) {
  CheckPatch(p);
  const KalkerCoefficients k = Kalker(p.a / p.b, p.material.poisson);
  const double G = p.material.shear(), r = std::sqrt(p.a * p.b);
  return G * r * r * r * (k.c23 * c.eta - r * k.c33 * c.phi);
}

namespace {

// FASTSIM's strip loop; visit(index, x, y, px, py, slipped) sees every
// element, index = strip * elements + element. The strips are independent:
// they run kLanes at a time with the elements outermost, so that the
// blocked strips' recurrences overlap in the processor; each strip's sum
// keeps its element order, so the forces do not depend on the blocking.
// stick_area (optional) receives the sticking elements' area (m^2).
template <class Visit>
CreepForce FastsimStrips(const PatchInput& p, const Creepage& c, const FastsimOptions& o, Visit&& visit,
                         double* stick_area = nullptr) {
  CheckPatch(p);
  if (o.strips < 1 || o.elements < 1) throw std::invalid_argument("FASTSIM: strips and elements must be >= 1");
  const KalkerCoefficients k = Kalker(p.a / p.b, p.material.poisson);
  const double G = p.material.shear(), a = p.a, b = p.b;
  const double l1 = 8.0 * a / (3.0 * k.c11 * G);
  const double l2 = 8.0 * a / (3.0 * k.c22 * G);
  const double l3 = std::numbers::pi * a * std::sqrt(a / b) / (4.0 * G * k.c23);
  const double pz0 = 2.0 * p.normal_force / (std::numbers::pi * a * b);
  const double dy = 2.0 * b / o.strips;
  const double mu_p = p.friction * pz0;
  const double inv_a2 = 1.0 / (a * a);
  constexpr int kLanes = 5;
  CreepForce f;
  int stick = 0;
  for (int j0 = 0; j0 < o.strips; j0 += kLanes) {
    // per lane (strip j0 + l): y, 1 - y^2/b^2, the half length a_y, the
    // element length and the per-element steps
    // px -= (xi/L1 - phi y/L3) dx, py -= (eta/L2 + phi x_mid/L3) dx;
    // lanes past the last strip have zero length and add nothing
    const int lanes = std::min(kLanes, o.strips - j0);
    double y[kLanes], ey[kLanes], ay[kLanes], dx[kLanes], step_x[kLanes], step_y0[kLanes], spin_y[kLanes];
    double px[kLanes] = {}, py[kLanes] = {}, sx[kLanes] = {}, sy[kLanes] = {};
    int held[kLanes] = {};
    for (int l = 0; l < kLanes; ++l) {
      y[l] = -b + (j0 + l + 0.5) * dy;
      ey[l] = l < lanes ? 1.0 - (y[l] / b) * (y[l] / b) : 0.0;
      ay[l] = a * std::sqrt(std::max(0.0, ey[l]));
      dx[l] = 2.0 * ay[l] / o.elements;
      step_x[l] = (c.xi / l1 - c.phi * y[l] / l3) * dx[l];
      step_y0[l] = (c.eta / l2) * dx[l];
      spin_y[l] = c.phi / l3 * dx[l];
    }
    for (int i = 0; i < o.elements; ++i) {
      for (int l = 0; l < kLanes; ++l) {
        // from the leading edge x = a_y backwards; the traction is taken at
        // the element's trailing end
        const double x = ay[l] - (i + 1) * dx[l], xm = ay[l] - (i + 0.5) * dx[l];
        px[l] -= step_x[l];
        py[l] -= step_y0[l] + spin_y[l] * xm;
        const double bound = mu_p * std::max(0.0, ey[l] - x * x * inv_a2);
        const double mag2 = px[l] * px[l] + py[l] * py[l];
        const bool slipped = mag2 > bound * bound;
        if (slipped) {
          const double s = bound / std::sqrt(mag2);
          px[l] *= s;
          py[l] *= s;
        } else {
          ++held[l];
        }
        if (l < lanes) visit((j0 + l) * o.elements + i, x, y[l], px[l], py[l], slipped);
        sx[l] += px[l];
        sy[l] += py[l];
      }
    }
    for (int l = 0; l < lanes; ++l) {
      f.fx += sx[l] * dx[l] * dy;
      f.fy += sy[l] * dx[l] * dy;
      stick += held[l];
      if (stick_area != nullptr) *stick_area += held[l] * dx[l] * dy;
    }
  }
  f.adhesion_fraction = static_cast<double>(stick) / (o.strips * o.elements);
  return f;
}

}  // namespace

CreepForce Fastsim(const PatchInput& p, const Creepage& c, const FastsimOptions& o) {
  return FastsimStrips(p, c, o, [](int, double, double, double, double, bool) {});
}

PatchSummary FastsimSummary(const PatchInput& p, const Creepage& c, const FastsimOptions& o) {
  PatchSummary s;
  double traction2 = 0.0;  // the largest |p|^2, one square root at the end
  FastsimStrips(
      p, c, o,
      [&](int, double, double, double px, double py, bool) { traction2 = std::max(traction2, px * px + py * py); },
      &s.adhesion_area);
  s.traction_max = std::sqrt(traction2);
  return s;
}

double FastsimMoment(const PatchInput& p, const Creepage& c, const FastsimOptions& o) {
  double mz = 0.0;
  const double dy = 2.0 * p.b / o.strips;
  FastsimStrips(p, c, o, [&](int, double x, double y, double px, double py, bool) {
    const double dx = 2.0 * p.a * std::sqrt(std::max(0.0, 1.0 - (y / p.b) * (y / p.b))) / o.elements;
    mz += ((x + 0.5 * dx) * py - y * px) * dx * dy;
  });
  return mz;
}

PatchTraction FastsimTraction(const PatchInput& p, const Creepage& c, const FastsimOptions& o) {
  PatchTraction t;
  t.strips = o.strips;
  t.elements = o.elements;
  const std::size_t n =
      static_cast<std::size_t>(std::max(o.strips, 0)) * static_cast<std::size_t>(std::max(o.elements, 0));
  t.x.resize(n);
  t.y.resize(n);
  t.px.resize(n);
  t.py.resize(n);
  t.slip.resize(n);
  t.force = FastsimStrips(p, c, o, [&](int index, double x, double y, double px, double py, bool slipped) {
    const std::size_t i = static_cast<std::size_t>(index);
    t.x[i] = x;
    t.y[i] = y;
    t.px[i] = px;
    t.py[i] = py;
    t.slip[i] = slipped ? 1 : 0;
  });
  return t;
}

CreepForce Polach(const PatchInput& p, const Creepage& c, const PolachOptions& o) {
  CheckPatch(p);
  CreepForce f;
  if (p.normal_force == 0.0 || p.friction == 0.0) return f;
  const KalkerCoefficients k = Kalker(p.a / p.b, p.material.poisson);
  const double G = p.material.shear(), a = p.a, b = p.b, qmu = p.normal_force * p.friction;
  // spin raises the lateral creepage that saturates the patch: s_yC = eta + phi a when larger
  const double eta_c = o.spin && std::abs(c.eta + c.phi * a) > std::abs(c.eta) ? c.eta + c.phi * a : c.eta;
  const double s = std::hypot(c.xi, c.eta), s_c = std::hypot(c.xi, eta_c);
  if (s_c == 0.0) return f;
  // translational part along (xi, eta), with the combined coefficient c_jj
  if (s > 0.0) {
    const double cjj = std::hypot(k.c11 * c.xi, k.c22 * c.eta) / s;
    const double eps = std::numbers::pi * G * a * b * cjj * s_c / (4.0 * qmu);
    const double F =
        2.0 * qmu / std::numbers::pi * (o.k_a * eps / (1.0 + (o.k_a * eps) * (o.k_a * eps)) + std::atan(o.k_s * eps));
    f.fx = -F * c.xi / s_c;
    f.fy = -F * c.eta / s_c;
  }
  // the lateral force of spin, eq. of Polach (1999) with K_M over the patch
  if (o.spin && c.phi != 0.0) {
    const double ks = 1.0 + 6.3 * (1.0 - std::exp(-a / b));
    const double eps_m = 8.0 * G * b * std::sqrt(a * b) * k.c23 * std::abs(eta_c) / (3.0 * ks * qmu);
    const double d = (eps_m * eps_m - 1.0) / (eps_m * eps_m + 1.0);
    const double km =
        eps_m * (d * d * d / 3.0 - d * d / 2.0 + 1.0 / 6.0) - std::pow(std::max(0.0, 1.0 - d * d), 1.5) / 3.0;
    // along the spin's own direction: K_M < 0, so this opposes phi as Kalker's C23 term does
    f.fy += 9.0 / 16.0 * a * qmu * ks * km * c.phi / s_c;
  }
  return f;
}

CreepForce Mueller(double N, double friction, const Creepage& c, double m) {
  CreepForce f;
  const double s = std::hypot(c.xi, c.eta);
  const double P = 0.001 * N;
  if (P <= 0.0 || friction <= 0.0) return f;
  const double kc = (235.0 - (2.4 - 0.01 * P) * P) * P;
  const double fxy = 1000.0 * kc / std::pow(1.0 + std::pow(kc * s / (friction * P), m), 1.0 / m);
  f.fx = -c.xi * fxy;
  f.fy = -c.eta * fxy;
  return f;
}

CreepForce Minov(double N, double friction, const Creepage& c, double speed) {
  CreepForce f;
  const double s = std::hypot(c.xi, c.eta);
  if (s == 0.0) return f;
  const double kmh = std::abs(speed) * 3.6;
  // Table 1.2: chi (s/m) by speed band
  const double chi = kmh < 5.0 ? 0.9 : kmh < 20.0 ? 0.6 : kmh < 40.0 ? 0.5 : 0.35;
  double k;
  if (s <= 0.0014) k = 359.61178 * s;
  else if (s <= 0.025) k = (350.0 * s - 0.155) / (0.195 + 336.0 * s);
  else k = 1.0 / (1.0 - chi * std::abs(speed) * (0.025 - s));
  const double F = friction * N * k;
  f.fx = -F * c.xi / s;
  f.fy = -F * c.eta / s;
  return f;
}

CreepForce ModelCreepForce(CreepModel model, const PatchInput& p, const Creepage& c, const CreepModelOptions& o,
                           double speed) {
  switch (model) {
    case CreepModel::kLinearKalker:
      return LinearKalker(p, c);
    case CreepModel::kFastsim:
      return Fastsim(p, c, o.fastsim);
    case CreepModel::kPolach:
      return Polach(p, c, o.polach);
    case CreepModel::kMueller:
      return Mueller(p.normal_force, p.friction, c, o.mueller_exponent);
    case CreepModel::kMinov:
      return Minov(p.normal_force, p.friction, c, speed);
  }
  return {};
}

}  // namespace flange::runtime
