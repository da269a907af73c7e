#include "flange/runtime/vehicle/gear.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "flange/formats/text_fields.h"

namespace flange::runtime {

namespace {
// the line of centres' direction in the x-z plane, from a's axis to b's
Eigen::Vector3d Centres(const Gear& g) {
  Eigen::Vector3d d = g.centre_b - g.centre_a;
  d.y() = 0.0;
  return d;
}
}  // namespace

Gear Gear::Rack(int pinion, const Eigen::Vector3d& centre, double radius) {
  Gear g;
  g.body_a = pinion;
  g.body_b = -1;
  g.rack = true;
  g.tooth_pitch = 0.1;
  g.centre_a = centre;
  g.radius_a = radius;
  // the pitch line under the axis: the line of action along -x, a rolling
  // pinion's pitch point still on the rack at the spin v / radius
  g.centre_b = centre - radius * Eigen::Vector3d::UnitZ();
  return g;
}

Eigen::Vector3d Gear::Point() const {
  const Eigen::Vector3d n = Centres(*this).normalized();
  // an internal wheel touches the pinion on the side away from its centre
  return centre_a + (internal ? -radius_a : radius_a) * n;
}

Eigen::Vector3d Gear::Line() const { return Eigen::Vector3d::UnitY().cross(Centres(*this).normalized()); }

double Gear::Lever(const Eigen::Vector3d& cg) const { return Eigen::Vector3d::UnitY().cross(Point() - cg).dot(Line()); }

double Gear::Force(double delta, double rate) const {
  // without play both flanks touch: a spring and damper both ways
  if (backlash == 0.0) return stiffness * delta + damping * rate;
  const double half = 0.5 * backlash;
  if (std::abs(delta) <= half) return 0.0;
  const double into = delta > 0.0 ? delta - half : delta + half;
  const double f = stiffness * into + damping * rate;
  // the damper does not pull the teeth apart
  return delta > 0.0 ? std::max(f, 0.0) : std::min(f, 0.0);
}

double Gear::Meshed(double delta) const {
  if (!rack || !(tooth_pitch > 0.0)) return delta;
  return delta - tooth_pitch * std::round(delta / tooth_pitch);
}

std::string Gear::Problem() const {
  if (rack) {
    if (body_a < 0 || body_b != -1) return "a rack meshes a pinion with the track";
    if (!(radius_a > 0.0)) return "its pinion's pitch radius must be > 0";
    if (!(tooth_pitch > backlash) || !(tooth_pitch <= 2.0 * std::numbers::pi * radius_a))
      return "its tooth pitch must exceed its backlash and be at most its pinion's pitch circle";
  } else if (body_a == body_b) {
    return "its pinion and its wheel are the same body";
  }
  if (!rack && !(radius_a > 0.0 && radius_b > 0.0)) return "its pitch radii must be > 0";
  if (internal && !(radius_b > radius_a)) return "an internal wheel must be larger than its pinion";
  if (!(stiffness > 0.0) || !(damping >= 0.0) || !(backlash >= 0.0) || !std::isfinite(stiffness))
    return "its stiffness must be > 0 and its damping and backlash >= 0";
  if (rack) return "";
  const double distance = Centres(*this).norm(), expected = internal ? radius_b - radius_a : radius_a + radius_b;
  if (!(std::abs(distance - expected) <= 1e-3))
    return "its centres are " + FormatNumber(distance) + " m apart in the x-z plane but its pitch radii need " +
           FormatNumber(expected) + " m";
  return "";
}

}  // namespace flange::runtime
