// A force element's state at (t, x) as the results record it, and every
// element's states together: what the right-hand side reports beside xdot.
#pragma once
#include <vector>

#include <Eigen/Core>

namespace flange::runtime {

// One force element's state at (t, x), as the results record it (§1.4.3.1):
// the force on body b in the track axes at the element (for a bipolar
// element along its line), a linear element's moment, and its deflection
// (b's point relative to a's; an element along one axis: that component;
// a bipolar element: x = extension) with its rate.
struct ElementState {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();       // N, on b
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();      // N m, on b (linear elements)
  Eigen::Vector3d deflection = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();        // m/s
  double tension = 0;                                    // bipolar: pulls the points together when > 0 (N)
  double series_force = 0;                               // bipolar in series: its spring's force k_s (e - e_d) (N)
  double damper_force = 0;                               // and its damper's g(e_d') (N), the same in the state equation
  bool contact = false;                                  // bump stop beyond its clearance
  double limit = 0;                                      // friction element: its limit F0 + mu |N| (N)
  double engagement = 1;                                 // a rack's pinion: its depth of mesh (0..1)
  // coupling: its buffers', draw gear's and friction's forces (N) and its
  // force on body a and on body b, each in that body's axes (N)
  double buffer = 0, draw = 0, friction = 0;
  Eigen::Vector3d on_a_body = Eigen::Vector3d::Zero(), on_b_body = Eigen::Vector3d::Zero();
};
// Every force element's state, in the model's order of each kind.
// A joint's state (joint.h) uses deflection.x for its coordinate (rad or
// m), rate.x for its rate, and force and moment for its reaction on the
// child and what hangs on it (N, N m about the joint's point, track axes).
struct ElementStates {
  std::vector<ElementState> linear, stops, bipolars, frictions, couplings, joints;
  // a gear's: tension its mesh force (N, > 0 pressing the pinion's teeth
  // back), force that on the wheel along the line of action, deflection.x
  // and rate.x the teeth's approach (m, m/s), contact beyond the backlash
  std::vector<ElementState> gears;
  std::vector<double> scratch;  // the right-hand side the evaluation also fills
};

}  // namespace flange::runtime
