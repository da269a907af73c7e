#include "flange/runtime/vehicle/force_elements.h"

#include <algorithm>
#include <cmath>

namespace flange::runtime {

double BumpStop::At(double d) const {
  const double a = std::abs(d);
  if (a <= clearance || displacement.empty()) return 0.0;
  double f;
  if (a >= displacement.back()) {
    // continue the last segment's slope
    const std::size_t n = displacement.size();
    const double slope = n > 1 ? (force[n - 1] - force[n - 2]) / (displacement[n - 1] - displacement[n - 2]) : 0.0;
    f = force.back() + slope * (a - displacement.back());
  } else {
    std::size_t i = 0;
    while (i + 1 < displacement.size() && displacement[i + 1] < a) ++i;
    const double x0 = i == 0 && a < displacement[0] ? clearance : displacement[i];
    const double f0 = i == 0 && a < displacement[0] ? 0.0 : force[i];
    const double x1 = a < displacement[0] ? displacement[0] : displacement[i + 1];
    const double f1 = a < displacement[0] ? force[0] : force[i + 1];
    f = f0 + (f1 - f0) * (a - x0) / (x1 - x0);
  }
  return d > 0.0 ? -f : f;
}

Eigen::Vector3d ExternalForce::At(double t, double distance) const {
  const double arg = of_distance ? distance : t;
  return sign * Eigen::Vector3d(x.At(arg), y.At(arg), z.At(arg));
}

double FrictionElement::At(double v) const { return -force * std::tanh(v / velocity); }

double StaticVerticalForce(const LinearElement& e) { return e.preload.z(); }

bool LinearElement::general() const {
  if (coupled || (rotational_damping.array() != 0.0).any()) return true;
  for (const Curve& c : characteristic)
    if (!c.empty()) return true;
  return false;
}

bool LinearElement::carries_vertically() const {
  return (coupled ? stiffness_matrix(2, 2) : stiffness.z()) > 0.0 || !characteristic[2].empty();
}

// the force on b is -tension along the line from a's point to b's
double StaticVerticalForce(const BipolarElement& e) { return -e.preload * (e.point_b - e.point_a).normalized().z(); }

}  // namespace flange::runtime
