// A wheelset running at constant speed on a tangent track over massless
// rails (§1.1.3.2, §1.3.1.2): the first dynamic model of the runtime.
//
// State (track frame, X ahead, Y left, Z up; SI):
//   x[0..3] = y, z, roll, yaw        lateral and vertical displacement of
//             the centre (z = 0 with the running circles at rail level),
//             roll about X (+ lifts the left wheel), yaw about Z
//   x[4..7] = their rates
//   x[8]    = spin omega about the axle (rolling forward: v / r0)
// Contact per wheel from the prebuilt table (tread and flange candidates):
// the table gives the wheel height at which each candidate touches; the
// overlap with the actual height compresses the rail (vertical stiffness
// and damping, the massless rail of §1.3.1.2.1 without lateral
// deflection); the normal force lies along the contact normal. Creepages
// follow from the velocity of the wheel's contact point (§1.3.1.2.2, with
// the v0* regularisation) and the creep force model of creep_force.h; the
// contact patch from Hertz with the tabulated curvatures. Newton-Euler
// equations with small angles and the gyroscopic coupling of the spin.
#pragma once
#include <array>
#include <vector>

#include "flange/runtime/contact/wheel_rail_contact.h"

namespace flange::runtime {

struct WheelsetParameters {
  // Manchester benchmark Vehicle 1 wheelset (Iwnicki 1998)
  double mass = 1813.0;                            // kg
  double ixx = 1120.0, iyy = 112.0, izz = 1120.0;  // kg m^2
  double axle_load = 0.0;                          // N, vertical load carried at the centre (the vehicle's share)
  double speed = 10.0;                             // m/s, constant
  double gravity = 9.81;
  ContactSettings contact;  // rails, friction, creep model, material
};

class WheelsetDynamics {
 public:
  static constexpr int kStates = 9;
  WheelsetDynamics(const ContactTable& table, const WheelsetParameters& p);

  // xdot = f(x); never allocates. Returns 0 (CVODE convention).
  int Rhs(double t, const double* x, double* xdot) const;

  // Contacts at state x.
  void Contacts(const double* x, WheelsetContacts* out) const;

  // A state at rest on the rails at lateral offset y0 (static rail
  // compression for the total load, spin v / r0).
  std::array<double, kStates> InitialState(double y0) const;
  // The state layout for the integrator (UseMechanicalLayout): y, z, roll,
  // yaw have their rates at 4..7; the spin has no displacement.
  static std::vector<int> VelocityOf() { return {4, 5, 6, 7, -1, -1, -1, -1, -1}; }

  const WheelsetParameters& parameters() const { return p_; }

 private:
  WheelsetMotion Motion(const double* x) const;
  WheelsetParameters p_;
  WheelRailContact contact_;
};

}  // namespace flange::runtime
