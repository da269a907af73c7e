// A coupling between two vehicles of a train (§1.4.2.2.5, §1.4.2.6): side
// buffers and a draw gear (a screw coupling or an automatic coupler's
// draft gear) acting along the line through a pivot on each vehicle, with
// nonlinear characteristics, slack, the screw coupling's tightening and
// friction in the gear (hysteresis).
//
// The stroke e is the change of the pivots' distance from its nominal value
// (m, > 0 apart). With a slack s and no tightening the buffers touch at
// e = 0 and the draw gear takes up at e = s; tightened to a preload P, the
// buffers are compressed by c0 and the draw gear stretched by d0 at e = 0,
// with F_b(c0) = F_d(d0) = P, so that the coupling carries nothing net:
//   buffer compression c = c0 - e, draw gear extension d = d0 + e - s,
//   tension T = F_d(max(d, 0)) - F_b(max(c, 0)) + friction,
//   friction = mu (F_d + F_b) tanh(e' / v_reg) (Coulomb friction in the
//   gear, proportional to its springs' force: loading above, unloading
//   below the spring's curve, the draft gear model of Cole 2006).
// T > 0 pulls the pivots together (the draw gear in tension), < 0 pushes
// them apart (the buffers).
#pragma once
#include <string>

#include <Eigen/Core>

#include "flange/runtime/common/curve.h"

namespace flange::runtime {

struct Coupling {
  std::string name;                                    // e.g. "car1-car2"
  int body_a = 0, body_b = 1;                          // the front vehicle's body, the rear's
  Eigen::Vector3d point_a{0, 0, 0}, point_b{0, 0, 0};  // the pivots (vehicle frame, m), distinct
  Curve buffer;                                        // buffers' force (N, > 0) against compression (m), from 0 at 0
  Curve draw;                                          // draw gear's force (N, > 0) against extension (m), from 0 at 0
  double slack = 0;                                    // m, free play between buffers and draw gear
  double compression = 0, extension = 0;               // c0, d0 (m): the tightening (Tighten)
  double friction = 0;                                 // mu (1)
  double friction_velocity = 0.01;                     // v_reg (m/s)

  struct Forces {
    double buffer = 0, draw = 0, friction = 0;  // each part's force magnitude (N), friction signed as in T
    double tension = 0;                         // T (N)
  };
  // the parts' forces at stroke e (m) and its rate (m/s)
  Forces At(double stroke, double rate) const;
  // tightens the screw coupling to preload P (N): c0 and d0 from the curves
  // (no slack; P = 0 leaves the buffers just touching)
  void Tighten(double preload);
  // "" when the coupling is well formed: distinct bodies and pivots, both
  // curves starting at (0, 0) with forces that never fall, slack, friction
  // and v_reg within range; else what is wrong
  std::string Problem() const;
};

}  // namespace flange::runtime
