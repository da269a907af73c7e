// The ideal track under the vehicle for track-following coordinates
// (DESIGN.md, §1.2.1.4): curvature and cant along the arc length s,
// interpolated linearly between samples (clothoids and linear cant ramps
// are exact). Immutable; lookups never allocate.
//
// The track frame at s has x along the centre line, y to the left and z up,
// rolled by the cant angle phi = asin((h_left - h_right) / Lr) about x
// (+ lifts the left rail). Curvature is + in left curves.
#pragma once
#include <string>
#include <vector>

#include "flange/formats/track_file.h"

namespace flange::runtime {

struct TrackPoint {
  double curvature = 0;       // 1/m
  double curvature_rate = 0;  // d curvature / ds, 1/m^2
  double roll = 0;            // cant angle phi, rad
  double roll_rate = 0;       // d phi / ds, rad/m
  double widening = 0;        // gauge widening, m (half on each rail, outward)
  double widening_rate = 0;   // d widening / ds (1)
};

// Frame at s_b seen from the frame at s_a, to first order in the angles.
struct FrameOffset {
  double yaw = 0, roll = 0;            // rotation of frame b relative to frame a (rad)
  double lateral = 0;                  // y of frame b's origin in frame a (m): the versine
  double yaw_rate = 0, roll_rate = 0;  // d/ds of yaw and roll when both frames move along s (rad/m)
  double lateral_rate = 0;             // d lateral / ds (1)
};

// A simple curve given inline in a scenario: tangent, entry transition
// (clothoid with a linear cant ramp), full curve, exit transition, tangent.
struct SimpleCurve {
  double lead_in = 100;        // m of tangent before the entry transition
  double transition = 100;     // m, each transition
  double length = 500;         // m of full curve
  double radius = 1200;        // m, > 0
  double cant = 0;             // m, elevation of the outer rail
  bool right = false;          // a right-hand curve (curvature < 0)
  double lead_out = 100;       // m of tangent after the exit transition
  double rail_distance = 1.5;  // m between the rails' contact points (cant base)
};

class TrackGeometry {
 public:
  TrackGeometry();  // tangent and level, unbounded
  // s, curvature (1/m) and cant angle (rad) samples, and the gauge
  // widening (m; empty: none); s strictly increasing.
  TrackGeometry(std::string name, std::vector<double> s, std::vector<double> curvature, std::vector<double> roll,
                std::vector<double> widening = {});
  static TrackGeometry FromFile(const TrackFileData& t);
  static TrackGeometry FromCurve(const SimpleCurve& c);

  TrackPoint At(double s) const;
  FrameOffset Relative(double s_a, double s_b) const;
  bool tangent() const { return tangent_; }  // no curvature and no cant (widening may be there)
  double start() const { return s_.empty() ? -1e300 : s_.front(); }
  double end() const { return s_.empty() ? 1e300 : s_.back(); }
  const std::string& name() const { return name_; }

 private:
  std::size_t Segment(double s) const;
  double Curvature(double s) const;
  std::string name_;
  std::vector<double> s_, curvature_, roll_, widening_;
  bool tangent_ = true;
};

}  // namespace flange::runtime
