// Force elements between the bodies of a vehicle (§1.1.5-1.1.6): linear
// bushings, bump stops, bipolar elements with nonlinear characteristics and
// regularised Coulomb friction. Body a = -1 is the track-following
// reference; points are in the vehicle frame (x ahead, y left, z above rail
// top, m); forces act on b, and their reaction on a.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flange/runtime/common/curve.h"

namespace flange::runtime {

// Linear spring-damper (bushing) between bodies a and b at a point; a = -1
// is the track-following reference. Force on b: preload - K d - C d', with
// d the displacement of b's material point relative to a's (track axes);
// rotational stiffness on the relative rotation.
//
// As a general bushing (§1.1.5) it may also have, on the generalised
// deflection q = (dx, dy, dz, rx, ry, rz) of b relative to a (m, rad) and
// its rate q': full 6x6 stiffness and damping matrices instead of the
// diagonal ones (coupled: (f, m) = (preload, 0) - K q - C q'), rotational
// damping, and nonlinear characteristics per direction added to the
// linear terms (force in N or moment in N m against q_j, through 0 at 0:
// a clearance is a flat part, a bilinear spring two slopes).
struct LinearElement {
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  std::string name;
  int body_a = -1, body_b = 0;
  Eigen::Vector3d point{0, 0, 0};               // vehicle frame (m)
  Eigen::Vector3d stiffness{0, 0, 0};           // N/m along x, y, z
  Eigen::Vector3d damping{0, 0, 0};             // N s/m
  Eigen::Vector3d rotational{0, 0, 0};          // N m/rad about x, y, z
  Eigen::Vector3d rotational_damping{0, 0, 0};  // N m s/rad about x, y, z
  bool coupled = false;                         // the matrices below replace the four vectors above
  Matrix6 stiffness_matrix = Matrix6::Zero();   // N/m, N/rad, N m/m, N m/rad
  Matrix6 damping_matrix = Matrix6::Zero();     // the same per m/s and rad/s
  std::array<Curve, 6> characteristic;          // per direction of q (empty: none)
  Eigen::Vector3d preload{0, 0, 0};             // N on b at the nominal position (see ComputePreloads)
  std::string stage;  // suspension stage for the dynamic factors, e.g. "primary", "secondary" (may be empty)
  // beyond the diagonal translational law and rotational stiffness
  bool general() const;
  // stiff vertically: it takes a share of the preloads
  bool carries_vertically() const;
};

// Bump stop along one axis with a clearance and a symmetric force curve
// (force in N against total displacement in m, beyond the clearance).
struct BumpStop {
  std::string name;
  int body_a = -1, body_b = 0;
  Eigen::Vector3d point{0, 0, 0};
  int axis = 1;          // 0 x, 1 y, 2 z
  double clearance = 0;  // m
  std::vector<double> displacement, force;
  std::string stage;
  double At(double d) const;  // signed force on b for displacement d
};

// Bipolar element (§1.1.5): a spring and damper along the line through a
// point of body a and a point of body b, with nonlinear characteristics:
// tension T = preload + f(extension) + g(extension rate), pulling the
// points together when positive (springs, dampers, traction rods).
// With a series stiffness k_s the damper sits in series with that spring
// (a damper on its end bushes, §1.1.6): T = preload + f(e) + k_s (e - e_d),
// the damper's own extension e_d a state with g(e_d') = k_s (e - e_d).
struct BipolarElement {
  std::string name;
  int body_a = -1, body_b = 0;
  Eigen::Vector3d point_a{0, 0, 0}, point_b{0, 0, 0};  // vehicle frame (m), distinct
  Curve force_of_extension;                            // N against m (empty: none)
  Curve force_of_rate;                                 // N against m/s (empty: none)
  double preload = 0;                                  // tension at the nominal length (N)
  double series_stiffness = 0;                         // N/m; > 0: the damper g in series with it
  std::string stage;
  bool series() const { return series_stiffness > 0.0; }
};

// The vertical force on body b at the nominal position (N): a linear
// element's preload, a bipolar element's preload tension along its line.
double StaticVerticalForce(const LinearElement& e);
double StaticVerticalForce(const BipolarElement& e);

// Another element whose force a friction element's limit follows: a
// linear element's force component along `axis`, a bump stop's force, or
// a bipolar element's tension (not one in series with a damper).
struct ForceSource {
  enum Kind { kNone, kLinear, kStop, kBipolar };
  Kind kind = kNone;
  int index = -1;  // into the model's list of that kind
  int axis = 2;    // kLinear: 0 x, 1 y, 2 z
};

// Coulomb friction (friction dampers, friction wedges, friction-damped
// axle guides, §1.1.7.2.1.1, §1.4.4.3) at a point, along one axis or in
// the plane of two (the limit then bounds the resultant). Its limit is
// F_lim = F0 + mu |N|, N the force of another element (none: F0 alone).
// Two laws:
// - regularised (stiffness 0): force on b = -F_lim tanh(|v| / v_reg) v / |v|,
//   v the sliding velocity of b's point relative to a's;
// - elasto-plastic, Dahl's model with exponent 1 (stiffness k > 0): a
//   slider state z (m, one per axis); the element carries F = k (d - z),
//   d the displacement of b's point relative to a's, the force on b is -F,
//   and z' = |v| F / F_lim, so F' = k (v - |v| F / F_lim): |F| stays below
//   F_lim, a static load P < F_lim holds (sticks) at d = -(F_lim / k)
//   ln(1 - P / F_lim), and above the limit the element slides at F_lim.
struct FrictionElement {
  std::string name;
  int body_a = -1, body_b = 0;
  Eigen::Vector3d point{0, 0, 0};
  int axis = 1;            // 0 x, 1 y, 2 z
  int axis2 = -1;          // a second axis (friction in a plane), -1: none
  double force = 0;        // F0 (N)
  double velocity = 1e-3;  // v_reg (m/s), regularised law
  double coefficient = 0;  // mu (1) on the source's force
  ForceSource normal;      // the limit's normal force (kNone: F0 alone)
  double stiffness = 0;    // k (N/m); > 0: the elasto-plastic law with its slider states
  std::string stage;
  // the smallest limit the elasto-plastic law divides by (N): an unloaded
  // element's slider follows it at once
  static constexpr double kMinLimit = 1.0;
  int Axes() const { return axis2 >= 0 ? 2 : 1; }
  bool elastic() const { return stiffness > 0.0; }
  double Limit(double normal_force) const { return force + coefficient * std::abs(normal_force); }
  double At(double v) const;  // regularised, one axis, F0 alone: signed force on b
};

// A dead load on a body, constant in the body's axes (N): what a body not
// modelled rests on it with, e.g. a car body's share on a bogie studied
// alone. The preloads carry it (ComputePreloads).
struct StaticLoad {
  std::string name;
  int body = 0;
  Eigen::Vector3d point{0, 0, 0};  // vehicle frame (m)
  Eigen::Vector3d force{0, 0, 0};  // N, body axes (a weight is (0, 0, -m g))
};

// An external force on a body (§1.4.2.6: in-train forces at the front and
// rear couplers), its components in the body's axes given as histories
// against time or against the distance run, held beyond their ends.
struct ExternalForce {
  std::string name;  // e.g. "front coupler"
  int body = 0;
  Eigen::Vector3d point{0, 0, 0};  // vehicle frame (m)
  Curve x, y, z;                   // N against s or m (hold = true)
  bool of_distance = false;
  double sign = 1.0;  // -1: the file's forces act the other way (change sign)
  Eigen::Vector3d At(double t, double distance) const;
};

}  // namespace flange::runtime
