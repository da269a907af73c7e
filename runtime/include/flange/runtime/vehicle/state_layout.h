// Where each state of a vehicle model lives (vehicle.h): per body, its six
// displacements (dx, dy, dz, roll, pitch, yaw) then their six rates; after
// all bodies the internal states (series dampers' extensions, the
// elasto-plastic friction elements' sliders, then each twisting axle's twist
// and rate). The one place that spells the layout out.
#pragma once
#include <array>
#include <cstddef>

namespace flange::runtime {

// a body's coordinate, in the track-following frame (m, rad); a wheelset's
// pitch is its spin angle beyond v t / r0
enum class Coordinate : int { kX = 0, kY = 1, kZ = 2, kRoll = 3, kPitch = 4, kYaw = 5 };
inline constexpr std::array<Coordinate, 6> kAllCoordinates = {Coordinate::kX,    Coordinate::kY,     Coordinate::kZ,
                                                              Coordinate::kRoll, Coordinate::kPitch, Coordinate::kYaw};

// One body's twelve states by name: its displacement in coordinate c and
// that displacement's rate. On a state (const double) it reads; on a
// state derivative (double) it writes.
template <class T>
struct BodyView {
  T* q;  // the body's first state
  T& at(Coordinate c) const { return q[static_cast<std::size_t>(c)]; }
  T& rate(Coordinate c) const { return q[6 + static_cast<std::size_t>(c)]; }
};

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
  // body's states in x (a state vector or its derivative)
  static BodyView<const double> Body(const double* x, std::size_t body) { return {x + kPerBody * body}; }
  static BodyView<double> Body(double* x, std::size_t body) { return {x + kPerBody * body}; }
  // the k-th internal state
  constexpr std::size_t Internal(std::size_t k) const { return kPerBody * bodies + k; }
  constexpr std::size_t BodyStates() const { return kPerBody * bodies; }
};

}  // namespace flange::runtime
