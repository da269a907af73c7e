// Track layout: the sections of the horizontal and vertical macrogeometry
// (§1.2.1.2-1.2.1.3, §1.4.1.3, §1.4.2.4.2) in the order they are run
// through. SI units: m, rad, cant and widening in m.
#pragma once
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "flange/tracks/switch_geometry.h"

namespace flange::tracks {

// Friction coefficients of a section (§1.3.3): running surfaces of the outer
// and inner rail, the flange side of the outer rail, and the contact angles
// over which the running value passes into the flange value.
struct Friction {
  double outer = 0.25;
  double inner = 0.25;
  double flange = 0.25;
  double angle_from = 30.0 * 3.14159265358979323846 / 180.0;  // rad
  double angle_to = 40.0 * 3.14159265358979323846 / 180.0;    // rad
};

enum class Transition { kClothoid, kCubicParabola };

struct TangentSection {
  double length = 0;
  Friction friction;
};

struct CurveSection {
  bool right = true;  // right curve (curvature < 0, outer rail = left)
  double entry = 0;   // entry transition length
  double steady = 0;  // steady curve length
  double exit = 0;    // exit transition length
  double radius = 0;
  double cant = 0;                 // outer rail cant in the steady curve
  std::optional<double> widening;  // gauge widening; empty: automatic rule of §1.2.1.2
  Transition transition = Transition::kClothoid;
  double smoothing = 0;  // length of the arc smoothing each cant kink (0: none)
  Friction friction;
};

struct SwitchSection {
  SwitchParameters parameters;
  bool facing = true;
  bool left = false;
  Friction friction;
};

// Curve through points (§1.4.1.3.1.4): XY (m), placed at the current
// position and turned to the current heading; cant of each rail and
// widening as functions of the distance along the curve (m, m).
struct PointSection {
  std::vector<double> x, y;
  std::vector<double> cant_s, cant_left, cant_right;
  std::vector<double> widening_s, widening;
  Friction friction;
};

using HorizontalSection = std::variant<TangentSection, CurveSection, SwitchSection, PointSection>;

struct SlopeSection {
  double length = 0;
  double grade = 0;   // dz/ds (a ppt value / 1000)
  double radius = 0;  // radius of the vertical arc smoothing the change into this grade (0: none)
};

struct VerticalPointSection {
  std::vector<double> s, z;  // distance and height relative to the section start
};

using VerticalSection = std::variant<SlopeSection, VerticalPointSection>;

// the extent of a layout's point sections: plan coordinates and distances
// (m), and heights (m, beyond any mountain railway's rise)
inline constexpr double kMaxLayoutPlan = 1e6, kMaxLayoutHeight = 1e4;

struct TrackLayout {
  std::string name = "track";
  double step = 0.25;          // output step along the track
  double rail_distance = 1.5;  // L_r, distance between rail head centres (cant angle asin(h / L_r))
  std::vector<HorizontalSection> horizontal;
  std::vector<VerticalSection> vertical;
};

// Automatic gauge widening of §1.2.1.2: 15 mm below R 300 m, 10 mm for
// R in [300, 350] m, none above.
double AutomaticWidening(double radius);

// Balance speed V' (m/s) with zero uncompensated acceleration:
// v^2 / R = g tan(asin(h / L_r)).
double BalanceSpeed(double radius, double cant, double rail_distance);

// The manual's S-curve (§1.2.1.2): tangent l0, right curve (p11, s1, r1,
// h1, p12), tangent l, left curve (p21, s2, r2, h2, p22), tangent l_after.
struct SCurveParameters {
  double l0 = 0, p11 = 0, s1 = 0, r1 = 0, h1 = 0, p12 = 0;
  double l = 0, p21 = 0, s2 = 0, r2 = 0, h2 = 0, p22 = 0;
  double l_after = 0;
  Transition transition = Transition::kClothoid;
};
std::vector<HorizontalSection> SCurve(const SCurveParameters& p);

}  // namespace flange::tracks
