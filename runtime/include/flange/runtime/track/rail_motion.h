// Rails moved by the user: irregularities programmed as expressions of the
// position (the TrackProfile function of §1.4.1.2.2) and rails moved in
// time under the wheels, a shaker rig in the v = 0 mode (§1.4.2.4.3.3).
// Each of the four channels (left and right rail, vertical and lateral) is
// either
// - an expression (muparser syntax, as the spectra of flange irregularities)
//   of t (s), s (the wheelset's arc length, m) and wheelset (its number,
//   1 = the first in the vehicle), with the constants pi and g; the slopes
//   d/ds and rates d/dt are muparser's five-point central differences
//   (steps 1e-4 m and 1e-5 s, relative errors ~1e-9 for waves down to
//   0.1 m and up to 100 Hz), or
// - a point list against time or position, a cubic Hermite spline through
//   the points with three-point slopes (exact for quadratics) and zero
//   slopes at the ends, held at the end values beyond them.
// The displacements add to those of an irregularity file. Copies are
// independent (each compiles its own expressions); one object evaluates
// for one thread at a time. Evaluation never allocates.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "flange/runtime/track/rail_irregularities.h"

namespace flange::runtime {

class RailMotion {
 public:
  // channel order: vertical left, vertical right, lateral left, lateral right
  enum Channel { kLeftZ, kRightZ, kLeftY, kRightY };
  static constexpr std::array<const char*, 4> kNames = {"left_z", "right_z", "left_y", "right_y"};

  RailMotion();  // none
  ~RailMotion();
  RailMotion(const RailMotion& o);
  RailMotion& operator=(const RailMotion& o);
  RailMotion(RailMotion&&) noexcept;
  RailMotion& operator=(RailMotion&&) noexcept;

  // "" leaves a channel still. Throws std::invalid_argument naming the
  // channel and what muparser expected, or an expression that is not finite
  // at t = 0, s = 0, wheelset = 1.
  static RailMotion FromExpressions(const std::array<std::string, 4>& expressions);
  // x: time (s) or position (m), >= 2 points, strictly increasing; one
  // value list per channel (m) of x's length, or empty (still). Throws
  // std::invalid_argument saying what is wrong.
  static RailMotion FromPoints(bool over_time, std::vector<double> x, std::array<std::vector<double>, 4> values);

  bool empty() const;
  bool over_time() const;  // some channel depends on t (the rails move at a fixed place)
  // Adds each rail's displacement, slope d/ds and rate d/dt at time t and
  // arc length s under wheelset number `wheelset` (1-based) to r.
  void AddTo(double t, double s, int wheelset, RailOffsets* r) const;

 private:
  struct Expressions;
  struct Points;
  std::unique_ptr<Expressions> expressions_;
  std::unique_ptr<Points> points_;
};

}  // namespace flange::runtime
