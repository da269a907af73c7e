// Internal to the contact room: FASTSIM's strip loop (Kalker 1982), shared
// by the elliptic patch (creep_force.cc) and Kik and Piotrowski's
// non-elliptic one (kik_piotrowski.cc).
//
// Each strip j has its centre y (m, from the point the spin turns about),
// its half length a_y (m) and a bound factor e_j: the traction bound at x
// is mu_p max(0, e_j - x^2 inv_x2) (the elliptic patch: e_j = 1 - y^2/b^2,
// inv_x2 = 1/a^2; a general one: e_j = a_y^2, inv_x2 = 1). The traction
// is built from the leading edge x = a_y backwards and taken at each
// element's trailing end.
#pragma once
#include <algorithm>
#include <cmath>

namespace flange::runtime::contact_detail {

// The strips' sums: forces on the wheel (N) and the share of sticking elements.
struct StripForce {
  double fx = 0, fy = 0, adhesion_fraction = 1;
};

// The rigid slip's creepages: xi, eta (1) and spin phi (1/m).
struct StripCreepage {
  double xi = 0, eta = 0, phi = 0;
};

struct StripFlexibility {
  double l1 = 0, l2 = 0, l3 = 0;  // m/Pa: Kalker's simplified theory, L1 (xi), L2 (eta), L3 (phi)
  double mu_p = 0;                // mu times the pressure scale (Pa)
  double inv_x2 = 1;              // 1/m^2, see above
  double dy = 0;                  // strip width (m)
};

// strip(j, &y, &e, &a_y) gives strip j's geometry; visit(index, x, y, px,
// py, slipped) sees every element, index = strip * elements + element. The
// strips run kLanes at a time with the elements outermost, so that the
// blocked strips' recurrences overlap in the processor; each strip's sum
// keeps its element order, so the forces do not depend on the blocking.
// stick_area (optional) receives the sticking elements' area (m^2).
template <class Strip, class Visit>
StripForce FastsimOverStrips(int strips, int elements, const StripFlexibility& s, const StripCreepage& c, Strip&& strip,
                             Visit&& visit, double* stick_area = nullptr) {
  constexpr int kLanes = 5;
  StripForce f;
  int stick = 0;
  for (int j0 = 0; j0 < strips; j0 += kLanes) {
    // per lane (strip j0 + l): the per-element steps
    // px -= (xi/L1 - phi y/L3) dx, py -= (eta/L2 + phi x_mid/L3) dx;
    // lanes past the last strip have zero length and add nothing
    const int lanes = std::min(kLanes, strips - j0);
    double y[kLanes], ey[kLanes], ay[kLanes], dx[kLanes], step_x[kLanes], step_y0[kLanes], spin_y[kLanes];
    double px[kLanes] = {}, py[kLanes] = {}, sx[kLanes] = {}, sy[kLanes] = {};
    int held[kLanes] = {};
    for (int l = 0; l < kLanes; ++l) {
      y[l] = ey[l] = ay[l] = 0.0;
      if (l < lanes) strip(j0 + l, &y[l], &ey[l], &ay[l]);
      dx[l] = 2.0 * ay[l] / elements;
      step_x[l] = (c.xi / s.l1 - c.phi * y[l] / s.l3) * dx[l];
      step_y0[l] = (c.eta / s.l2) * dx[l];
      spin_y[l] = c.phi / s.l3 * dx[l];
    }
    for (int i = 0; i < elements; ++i) {
      for (int l = 0; l < kLanes; ++l) {
        const double x = ay[l] - (i + 1) * dx[l], xm = ay[l] - (i + 0.5) * dx[l];
        px[l] -= step_x[l];
        py[l] -= step_y0[l] + spin_y[l] * xm;
        const double bound = s.mu_p * std::max(0.0, ey[l] - x * x * s.inv_x2);
        const double mag2 = px[l] * px[l] + py[l] * py[l];
        const bool slipped = mag2 > bound * bound;
        if (slipped) {
          const double r = bound / std::sqrt(mag2);
          px[l] *= r;
          py[l] *= r;
        } else {
          ++held[l];
        }
        if (l < lanes) visit((j0 + l) * elements + i, x, y[l], px[l], py[l], slipped);
        sx[l] += px[l];
        sy[l] += py[l];
      }
    }
    for (int l = 0; l < lanes; ++l) {
      f.fx += sx[l] * dx[l] * s.dy;
      f.fy += sy[l] * dx[l] * s.dy;
      stick += held[l];
      if (stick_area != nullptr) *stick_area += held[l] * dx[l] * s.dy;
    }
  }
  f.adhesion_fraction = static_cast<double>(stick) / (strips * elements);
  return f;
}

}  // namespace flange::runtime::contact_detail
