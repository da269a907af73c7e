// The speed of the vehicle's moving frame over time (§1.4.2.2.3): constant,
// or a profile given against time or against distance, piecewise linear in
// its own variable and constant beyond its ends. Bodies move relative to
// this frame; in controller mode the controller holds the car body on it.
//
// Against time, v is linear in t on each segment (constant acceleration).
// Against distance, v is linear in s, so dv/ds = c and the segment runs as
// v = v_k e^(c tau), s = s_k + v_k (e^(c tau) - 1) / c, a = c v (exact).
#pragma once
#include <vector>

namespace flange::runtime {

class SpeedProfile {
 public:
  struct Point {
    double s = 0, v = 0, a = 0;  // frame distance (m), speed (m/s), acceleration (m/s^2)
  };
  explicit SpeedProfile(double speed = 0.0);
  // time (s, increasing, from 0) and speed (m/s, >= 0)
  static SpeedProfile OverTime(const std::vector<double>& t, const std::vector<double>& v);
  // distance from the start (m, increasing, from 0) and speed (m/s, > 0)
  static SpeedProfile OverDistance(const std::vector<double>& s, const std::vector<double>& v);
  Point At(double t) const;
  bool constant() const { return knots_.size() == 1; }

 private:
  struct Knot {
    double t, s, v;
    double rate;       // dv/dt (over time) or dv/ds (over distance) up to the next knot
    bool exponential;  // over distance
  };
  std::vector<Knot> knots_;
};

}  // namespace flange::runtime
