#include "flange/runtime/creep_force.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flange/runtime/kalker_coefficients.h"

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

namespace {

// FASTSIM's strip loop; visit(x, y, px, py, slipped) sees every element
template <class Visit>
CreepForce FastsimStrips(const PatchInput& p, const Creepage& c, const FastsimOptions& o, Visit&& visit) {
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
  CreepForce f;
  int stick = 0, total = 0;
  for (int j = 0; j < o.strips; ++j) {
    const double y = -b + (j + 0.5) * dy;
    const double ey = 1.0 - (y / b) * (y / b);
    const double ay = a * std::sqrt(std::max(0.0, ey));
    const double dx = 2.0 * ay / o.elements;
    // per element: px -= (xi/L1 - phi y/L3) dx, py -= (eta/L2 + phi x_mid/L3) dx
    const double step_x = (c.xi / l1 - c.phi * y / l3) * dx;
    const double step_y0 = (c.eta / l2) * dx, spin_y = c.phi / l3 * dx;
    double px = 0.0, py = 0.0, sx = 0.0, sy = 0.0;
    for (int i = 0; i < o.elements; ++i) {
      // from the leading edge x = ay backwards; evaluate at the element's trailing end
      const double x = ay - (i + 1) * dx, xm = ay - (i + 0.5) * dx;
      px -= step_x;
      py -= step_y0 + spin_y * xm;
      const double bound = mu_p * std::max(0.0, ey - x * x * inv_a2);
      const double mag2 = px * px + py * py;
      ++total;
      const bool slipped = mag2 > bound * bound;
      if (slipped) {
        const double s = bound / std::sqrt(mag2);
        px *= s;
        py *= s;
      } else {
        ++stick;
      }
      visit(x, y, px, py, slipped);
      sx += px;
      sy += py;
    }
    f.fx += sx * dx * dy;
    f.fy += sy * dx * dy;
  }
  f.adhesion_fraction = total ? static_cast<double>(stick) / total : 1.0;
  return f;
}

}  // namespace

CreepForce Fastsim(const PatchInput& p, const Creepage& c, const FastsimOptions& o) {
  return FastsimStrips(p, c, o, [](double, double, double, double, bool) {});
}

PatchSummary FastsimSummary(const PatchInput& p, const Creepage& c, const FastsimOptions& o) {
  PatchSummary s;
  const double dy = 2.0 * p.b / o.strips;
  FastsimStrips(p, c, o, [&](double, double y, double px, double py, bool slipped) {
    s.traction_max = std::max(s.traction_max, std::hypot(px, py));
    if (slipped) return;
    const double ay = p.a * std::sqrt(std::max(0.0, 1.0 - (y / p.b) * (y / p.b)));
    s.adhesion_area += 2.0 * ay / o.elements * dy;
  });
  return s;
}

PatchTraction FastsimTraction(const PatchInput& p, const Creepage& c, const FastsimOptions& o) {
  PatchTraction t;
  t.strips = o.strips;
  t.elements = o.elements;
  t.force = FastsimStrips(p, c, o, [&](double x, double y, double px, double py, bool slipped) {
    t.x.push_back(x);
    t.y.push_back(y);
    t.px.push_back(px);
    t.py.push_back(py);
    t.slip.push_back(slipped ? 1 : 0);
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
    const double F = 2.0 * qmu / std::numbers::pi *
                     (o.k_a * eps / (1.0 + (o.k_a * eps) * (o.k_a * eps)) + std::atan(o.k_s * eps));
    f.fx = -F * c.xi / s_c;
    f.fy = -F * c.eta / s_c;
  }
  // the lateral force of spin, eq. of Polach (1999) with K_M over the patch
  if (o.spin && c.phi != 0.0) {
    const double ks = 1.0 + 6.3 * (1.0 - std::exp(-a / b));
    const double eps_m = 8.0 * G * b * std::sqrt(a * b) * k.c23 * std::abs(eta_c) / (3.0 * ks * qmu);
    const double d = (eps_m * eps_m - 1.0) / (eps_m * eps_m + 1.0);
    const double km = eps_m * (d * d * d / 3.0 - d * d / 2.0 + 1.0 / 6.0) - std::pow(std::max(0.0, 1.0 - d * d), 1.5) / 3.0;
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

}  // namespace flange::runtime
