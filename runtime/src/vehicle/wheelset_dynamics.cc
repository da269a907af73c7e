#include "flange/runtime/vehicle/wheelset_dynamics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flange::runtime {

using Vec3 = Eigen::Vector3d;

WheelsetDynamics::WheelsetDynamics(const ContactTable& table, const WheelsetParameters& p)
    : p_(p), contact_(table, p.contact) {
  if (!(p.mass > 0.0 && p.ixx > 0.0 && p.iyy > 0.0 && p.izz > 0.0))
    throw std::invalid_argument("wheelset: mass and inertias must be positive");
  if (!(p.speed >= 0.0)) throw std::invalid_argument("wheelset: speed must be >= 0");
}

WheelsetMotion WheelsetDynamics::Motion(const double* x) const {
  WheelsetMotion m;
  m.y = x[0];
  m.z = x[1];
  m.roll = x[2];
  m.yaw = x[3];
  m.vx = p_.speed;
  m.vy = x[4];
  m.vz = x[5];
  m.roll_rate = x[6];
  m.yaw_rate = x[7];
  m.omega = x[8];
  return m;
}

void WheelsetDynamics::Contacts(const double* x, WheelsetContacts* out) const { contact_.Contacts(Motion(x), out); }

int WheelsetDynamics::Rhs(double, const double* x, double* xdot) const {
  WheelsetContacts c;
  contact_.Contacts(Motion(x), &c);
  Vec3 force, moment;
  contact_.Wrench(c, &force, &moment);
  force.z() -= p_.mass * p_.gravity + p_.axle_load;
  const double roll_rate = x[6], yaw_rate = x[7], omega = x[8];
  // the longitudinal force is taken by the constant-speed constraint
  for (int i = 0; i < 4; ++i) xdot[i] = x[4 + i];
  xdot[4] = force.y() / p_.mass;
  xdot[5] = force.z() / p_.mass;
  xdot[6] = (moment.x() + p_.iyy * omega * yaw_rate) / p_.ixx;
  xdot[7] = (moment.z() - p_.iyy * omega * roll_rate) / p_.izz;
  xdot[8] = moment.y() / p_.iyy;
  return 0;
}

std::array<double, WheelsetDynamics::kStates> WheelsetDynamics::InitialState(double y0) const {
  std::array<double, kStates> x{};
  x[0] = y0;
  // both treads on their rails, compressed by the static load
  contact_.RestPosition(0.5 * (p_.mass * p_.gravity + p_.axle_load), y0, &x[1], &x[2]);
  x[8] = p_.speed / contact_.r0();
  return x;
}

}  // namespace flange::runtime
