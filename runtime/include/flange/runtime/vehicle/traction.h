// Traction (§1.1.7.1): the tractive effort of a characteristic chosen by
// the throttle position, F_k(v / s_x) s_y for position k (the manual's
// traction_force, throttle_position, n_throttle_positions, with its X and
// Y scale factors), shared by the powered wheelsets, each share acting as
// a torque F_w R_w between the wheelset and its frame in the direction of
// travel. The speed is each wheel's circumferential speed |omega| R_w
// (as a motor's characteristic against its rotor speed: a slipping wheel
// runs up its curve and loses effort) or the controlled body's (run
// conditions' controller body, the car body by default).
//
// Or the PI speed control of §1.5.2 (a cog railway's pinions, or any
// drive): each driven body's torque M = M0 + K (v* - v) + K_I int (v* - v)
// dt, v the controlled body's speed and v* the frame's (the run's speed
// profile), so that v* - v is minus the body's x rate and its integral
// minus its x (from 0 at the start).
#pragma once
#include <cmath>
#include <vector>

#include "flange/runtime/common/curve.h"
#include "flange/runtime/vehicle/brakes.h"

namespace flange::runtime {

struct SpeedControl {
  bool active = false;
  double gain = 0;           // K, N m per m/s
  double integral_gain = 0;  // K_I, N m per m
  // M0, N m per driven body: NaN balances the grade's pull on the whole
  // vehicle at the start (the run's set-up resolves it)
  double start_torque = NAN;
};

struct Traction {
  // per throttle position 1..n: the vehicle's tractive effort (N) against speed (m/s)
  std::vector<Curve> characteristics;
  // the throttle position from each time on (s; a step schedule): 0 off,
  // 1..n a characteristic; before the first time, off
  std::vector<double> throttle_times;
  std::vector<int> throttle_positions;
  double speed_scale = 1.0, force_scale = 1.0;  // s_x, s_y
  double direction = 1.0;                       // +1 drives forward, -1 backward
  bool of_wheel_speed = true;                   // the wheel's speed, else the car body's
  std::vector<WheelsetFrame> wheelsets;
  SpeedControl control;  // instead of the characteristics when active
  bool empty() const { return (characteristics.empty() && !control.active) || wheelsets.empty(); }
  int Position(double t) const;  // the throttle position at t
};

// The vehicle's tractive effort (N, >= 0) at time t and speed (m/s): the
// characteristic of the throttle position there at |speed| / s_x, times
// s_y, never below 0; 0 with the throttle off.
double TractiveEffort(const Traction& tr, double t, double speed);

}  // namespace flange::runtime
