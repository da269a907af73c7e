// Wheel-rail friction varying along the track or in time (§1.3.3: the
// coefficients of each rail as functions f_r(x), f_s(x) of the distance
// along the track, or f_r(t), f_s(t) of time): per rail the running-surface
// and rail-side coefficients, linear between the points and held beyond
// them. They replace the friction law's f_r and f_s (friction.h); its
// transition in the contact angle and its sliding-velocity decrease still
// apply.
#pragma once
#include <array>
#include <filesystem>

#include "flange/formats/track_file.h"
#include "flange/runtime/common/curve.h"

namespace flange::runtime {

struct RailFriction {
  enum Axis { kDistance, kTime } axis = kDistance;
  std::array<Curve, 2> running, side;  // [left, right]: coefficient (1) against m or s; empty: the law's
  Curve angle_from, angle_to;          // the transition's contact angles (rad); empty: the law's
  bool empty() const { return running[0].empty(); }
  // rail `rail` (0 left, 1 right) at arc length s (m) and time t (s)
  double Running(int rail, double s, double t) const;
  double Side(int rail, double s, double t) const;
};

// Five columns: s (m) or t (s) by axis, running left, running right, side
// left, side right (>= 0). Throws InputError naming the file and line.
RailFriction ReadRailFrictionFile(const std::filesystem::path& file, RailFriction::Axis axis);

// The friction a track file carries along the track (flange track:
// /friction/{left,right}_{running,flange} and the angle transition).
RailFriction FrictionOfTrack(const TrackFileData& track);

}  // namespace flange::runtime
