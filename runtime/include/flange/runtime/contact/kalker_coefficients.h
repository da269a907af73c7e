// Kalker's creepage coefficients C11, C22, C23 of the linear theory of
// rolling contact for elliptic patches (Kalker 1967, "On the rolling
// contact of two elastic bodies in the presence of dry friction", Table
// E.3): with c = sqrt(a b),
//   Fx = -G c^2 C11 xi, Fy = -G c^2 (C22 eta + c C23 phi),
//   Mz = G c^3 C23 eta - G c^4 C33 phi   (spin moment about the normal).
//
// Tabulated for g = a/b (a <= b) and g = b/a (a > b) in steps of 0.1 and
// for nu = 0, 0.25, 0.5. Between rows: linear in g; between Poisson ratios:
// quadratic (Lagrange) interpolation in nu, exact at the three tabulated
// ratios (steel's 0.28 is interpolated). Below g = 0.1: Kalker's asymptotic
// expressions for slender ellipses (C33 for b/a < 0.1: held at b/a = 0.1).
// a: semi-axis along the rolling direction.
#pragma once

namespace flange::runtime {

struct KalkerCoefficients {
  double c11 = 0, c22 = 0, c23 = 0, c33 = 0;
};

// a_over_b > 0, nu in [0, 0.5]; throws std::invalid_argument otherwise.
KalkerCoefficients Kalker(double a_over_b, double nu);

}  // namespace flange::runtime
