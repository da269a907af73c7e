// Where each state of a vehicle model lives (vehicle.h): per body, its six
// displacements (dx, dy, dz, roll, pitch, yaw) then their six rates; after
// all bodies the internal states (series dampers' extensions, the
// elasto-plastic friction elements' sliders, then each twisting axle's twist
// and rate). The one place that spells the layout out.
#pragma once
#include <cstddef>

namespace flange::runtime {

// a body's coordinate, in the track-following frame (m, rad); a wheelset's
// pitch is its spin angle beyond v t / r0
enum class Coordinate : int { kX = 0, kY = 1, kZ = 2, kRoll = 3, kPitch = 4, kYaw = 5 };

struct StateLayout {
  static constexpr std::size_t kCoordinates = 6;
  static constexpr std::size_t kPerBody = 2 * kCoordinates;
  std::size_t bodies = 0;

  // body's coordinate c (or its rate)
  static constexpr std::size_t Index(std::size_t body, Coordinate c, bool rate = false) {
    return kPerBody * body + (rate ? kCoordinates : 0) + static_cast<std::size_t>(c);
  }
  // body's k-th displacement (0..5) and k-th rate
  static constexpr std::size_t Displacement(std::size_t body, std::size_t k) { return kPerBody * body + k; }
  static constexpr std::size_t Rate(std::size_t body, std::size_t k) { return Displacement(body, k) + kCoordinates; }
  // the k-th internal state
  constexpr std::size_t Internal(std::size_t k) const { return kPerBody * bodies + k; }
  constexpr std::size_t BodyStates() const { return kPerBody * bodies; }
};

}  // namespace flange::runtime
