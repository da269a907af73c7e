// Deviations of a wheel from its ideal circle (§1.4.2.7): flats (newly
// formed and rounded), ellipse, harmonic, a radius curve by points, and a
// constant radius difference (§1.4.2.7.2).
//
// A form is the wheel's radius r(phi) = R + dr(phi) against the material
// angle phi. Rolling on a straight rail, the wheel centre stands at the
// support function h(theta) = max over psi of r(theta + psi) cos psi above
// the rail, theta the wheel's rotation (plus the form's phase): the lowest
// point of the contour carries it, so a new flat rolls on its chord and its
// edges. The lift h - R is tabulated once over a revolution (4096 steps,
// linear between them) and added to the wheel's height over the rail.
#pragma once
#include <string>
#include <vector>

namespace flange::runtime {

class WheelForm {
 public:
  WheelForm() = default;  // round, no radius difference
  // SI units: radius R and lengths in m, angles in rad.
  static WheelForm NewFlat(double radius, double depth, double phase);
  // z = d/2 (1 + cos(2 pi x / L1)) over |x| <= L1/2 of arc; L1 >= pi L0 / 2 keeps it convex
  static WheelForm RoundedFlat(double radius, double depth, double length, double phase);
  static WheelForm Ellipse(double radius, double da, double db, double phase);
  static WheelForm Harmonic(double radius, double amplitude, int humps, double phase);
  // dr against phi over [0, 2 pi) (periodic cubic interpolation between the points)
  static WheelForm Points(double radius, const std::vector<double>& phi, const std::vector<double>& dr, double phase);
  // a constant change of the radius (m), on top of any form
  WheelForm& WithRadiusDifference(double dr) {
    radius_difference_ = dr;
    return *this;
  }

  bool round() const { return lift_.empty() && radius_difference_ == 0.0; }
  // centre lift over the rail (m) and its derivative (m/rad) at rotation theta (rad)
  double Lift(double theta) const;
  double LiftSlope(double theta) const;
  const std::string& kind() const { return kind_; }

 private:
  template <class R>
  static WheelForm FromRadius(const std::string& kind, double radius, double phase, R r);
  std::string kind_ = "round";
  std::vector<double> lift_;  // h - R over one revolution
  double phase_ = 0.0, radius_difference_ = 0.0;
};

}  // namespace flange::runtime
