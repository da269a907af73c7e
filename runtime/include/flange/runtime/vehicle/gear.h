// A gear mesh between two spinning bodies (§1.1.7.1, §1.1.7.2.1): a
// traction motor's pinion on its rotor and the gear wheel on the axle, or
// any two rotors. Both turn about axes along y (a rotor, or a wheelset's
// spin); the mesh is a spring and damper along the line of action at the
// pitch point, with backlash, acting on both bodies there, so that it
// carries the torque and the reaction on the bearings.
//
// A rack (§1.5.3, the manual's rack-and-pinion element of a cog railway)
// is the same mesh with the track as its wheel: a pinion on a rotor meets
// the rack below its axis, whose pitch line runs along the track tangent;
// the force acts at the pinion's pitch point along the tangent.
#pragma once
#include <string>

#include <Eigen/Core>

namespace flange::runtime {

struct Gear {
  std::string name, stage;
  int body_a = 0, body_b = 0;  // the pinion and the wheel (a rotor or a wheelset each; -1: the track's rack)
  // their axes' points in the vehicle frame (m): the line of centres in the
  // x-z plane, the mesh in a's y plane
  Eigen::Vector3d centre_a{0, 0, 0}, centre_b{0, 0, 0};
  double radius_a = 0, radius_b = 0;  // pitch radii (m)
  bool internal = false;              // b is a ring gear around a (the two turn the same way)
  double stiffness = 0;               // mesh stiffness along the line of action (N/m)
  double damping = 0;                 // mesh damping, while the teeth touch (N s/m)
  double backlash = 0;                // total play at the pitch circle (m)
  bool rack = false;                  // b is the track's rack, centre_b its pitch line under a's axis
  double tooth_pitch = 0;             // a rack's tooth pitch (m): its teeth mesh in the nearest gap

  // a rack under the pinion on body `pinion` with its axis at `centre`
  // (vehicle frame, m) and pitch radius `radius` (m)
  static Gear Rack(int pinion, const Eigen::Vector3d& centre, double radius);

  // the pitch point and the line of action's direction there (y x the line
  // of centres), at the nominal position
  Eigen::Vector3d Point() const;
  Eigen::Vector3d Line() const;
  // the pitch point's speed along Line() per unit spin about y of a body
  // whose centre of gravity is at `cg` (vehicle frame, m): (y x (P - cg)) . line
  double Lever(const Eigen::Vector3d& cg) const;
  // the mesh force (N, > 0 pressing a's teeth back against +Line()) at the
  // teeth's approach delta (m, a's tooth along Line() less b's) and its
  // rate: zero inside the backlash, never pulling the teeth together
  // (without backlash both flanks touch: k delta + c rate either way)
  double Force(double delta, double rate) const;
  // a rack's approach measured from the nearest tooth gap, within half a
  // tooth pitch (a pinion enters a rack section with any phase); a gear's as it is
  double Meshed(double delta) const;
  // "" when the gear is well formed, else what is wrong
  std::string Problem() const;
};

}  // namespace flange::runtime
