// The vehicle model linearised about its steady motion (§1.7, linear
// stability): the equilibrium of the runtime's own right-hand side at a
// constant speed (centred on tangent track, curving in a steady curve),
// and its Jacobian there by central differences of the full right-hand
// side (the contact through its tables and creep model as it runs).
//
// Some coordinates may be held at their equilibrium values and condensed
// out (their states and equations dropped): the longitudinal motion of
// every body (the vehicle guided along the track at exactly the speed) and
// the wheelsets' spin (each turning at exactly its steady rate), as in the
// classic analyses (Wickens; Knothe & Stichel, Rail Vehicle Dynamics, ch. 7).
// Kept free, a wheelset's spin angle and the vehicle's longitudinal
// position are cyclic: they give eigenvalues at 0, reported as rigid-body
// modes (modes.h).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flange/runtime/vehicle/vehicle.h"

namespace flange::stability {

struct Hold {
  bool longitudinal = true;  // every body's dx and its rate
  bool spin = true;          // every wheelset's pitch (spin beyond v / r0) and its rate
};
// "longitudinal,spin" (any of them, comma separated) or "none"; throws
// std::invalid_argument naming what was expected.
Hold ParseHold(const std::string& text);
std::string HoldName(const Hold& h);  // "longitudinal,spin", "none", ...

struct EquilibriumOptions {
  // converged when every kept equation's residual is below this: the
  // displacement rows are velocities (m/s, rad/s), the rate rows
  // accelerations (m/s^2, rad/s^2)
  double tolerance = 1e-7;
  int max_iterations = 40;
  // central-difference step of every state (m, rad, m/s, rad/s): small
  // against the Hertz approach (about 1e-4 m), large against rounding
  double step = 1e-7;
};

struct LinearModel {
  std::vector<double> x;  // the equilibrium, full state (state_layout.h)
  std::vector<int> kept;  // the states of the linear model, indices into x
  Eigen::MatrixXd a;      // d f_kept / d x_kept at x [kept x kept] (1/s)
  double residual = 0;    // largest |f| over the kept equations at x, the wheelsets' spin angles excepted
  int iterations = 0;     // Newton iterations taken
};

// The states of `v` kept under `hold`, in state order.
std::vector<int> KeptStates(const runtime::VehicleDynamics& v, const Hold& hold);

// The Jacobian d f_kept / d x_kept at (t = 0, x) by central differences
// with `step`. Throws std::runtime_error when the right-hand side fails.
Eigen::MatrixXd KeptJacobian(const runtime::VehicleDynamics& v, const std::vector<double>& x,
                             const std::vector<int>& kept, double step);

// Newton's method (line search, least-squares steps where the Jacobian is
// singular) on f_kept(x) = 0 from x0 with the held states fixed, then the
// Jacobian there. Throws std::runtime_error ("no equilibrium: ...") when it
// does not converge or the state leaves the contact table.
LinearModel Linearise(const runtime::VehicleDynamics& v, std::vector<double> x0, const Hold& hold,
                      const EquilibriumOptions& options = {});

}  // namespace flange::stability
