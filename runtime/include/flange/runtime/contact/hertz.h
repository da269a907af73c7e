// Hertz contact of the wheel and rail (Hertz 1882; Johnson, Contact
// Mechanics, ch. 4): the elliptic contact patch from the principal relative
// curvatures and the normal force.
//
// With A, B the half sums of principal curvatures along the rolling (x)
// and lateral (y) directions, the patch semi-axes follow
//   a = m (3 pi N (k1 + k2) / (4 (A + B)))^(1/3), b = n (...)^(1/3),
//   k_i = (1 - nu_i^2) / (pi E_i),
// where the ratio g = min(a,b)/max(a,b) and eccentricity e = sqrt(1 - g^2)
// solve  (B'/A') = ((1/g^2) E(e) - K(e)) / (K(e) - E(e))  with A' <= B', and
// m = (2 E(e) / (pi g^2))^(1/3), n = (2 g E(e) / pi)^(1/3) for the major
// and minor semi-axis. K, E: complete elliptic integrals of modulus e.
#pragma once

namespace flange::runtime {

// Complete elliptic integrals of the first and second kind, modulus k in
// [0, 1), by the arithmetic-geometric mean (exact to rounding).
double EllipticK(double k);
double EllipticE(double k);
// K(k) - E(k) from the complementary modulus k' = sqrt(1 - k^2) in [0, 1]:
// exact to rounding near k = 1, where K grows without bound.
double EllipticKMinusE(double complementary);

struct Material {
  double young = 2.1e11;  // Pa (both bodies)
  double poisson = 0.28;
  double shear() const { return young / (2.0 * (1.0 + poisson)); }
};

struct HertzPatch {
  double a = 0;             // semi-axis along the rolling direction (m)
  double b = 0;             // semi-axis across it (m)
  double penetration = 0;   // approach of the bodies (m)
  double max_pressure = 0;  // p0 = 3 N / (2 pi a b) (Pa)
  double m = 1, n = 1;      // Hertz coefficients of the major / minor axis
  double area() const;      // pi a b
};

// a_curvature, b_curvature: A and B (1/m, half sums of the principal
// curvatures of both bodies, both > 0); normal force N > 0.
// Throws std::invalid_argument otherwise.
HertzPatch Hertz(double a_curvature, double b_curvature, double normal_force, const Material& material = {});

// Hertz coefficients m, n for the angle theta with cos(theta) = |B - A| / (A + B)
// (exact: bisection on the elliptic integrals).
void HertzCoefficients(double theta, double* m, double* n);
// The same from the curvature ratio max(A,B)/min(A,B) >= 1 by a table built
// once (what Hertz() uses; no allocation, ~30 ns).
void HertzCoefficientsFast(double curvature_ratio, double* m, double* n);

}  // namespace flange::runtime
