// Rail profile generator (§1.4.1.1.4): a new rail head from its design
// parameters. The half head is the crown arc R1 (chord d), the arc R2, the
// corner arc R3 and the flank line inclined by alpha to the vertical, ending
// at point D on the underside of the head (inclined by beta), mirrored about
// the symmetry axis. Frame SCR (§1.2.1.1), mm.
#pragma once

#include <string>

#include "flange/profiles/piecewise.h"

namespace flange {

struct RailParameters {
  double r1_mm = 300.0;  // crown radius R1
  double r2_mm = 80.0;   // intermediate radius R2
  double r3_mm = 13.0;   // gauge corner radius R3
  double d_mm = 20.0;    // chord of the R1 arc (crown width)
  double alpha = 0.05;   // flank angle to the vertical, rad
  double beta = 0.0;     // underside of head to the horizontal, rad
  double D_mm = 74.35;   // head width at point D (end of the flank)
  double H_mm = 37.5;    // head height at the axis down to the underside line
  bool IsValid(std::string* error) const;
};

// Solved geometry: the unknowns alpha2 and h of §1.4.1.1.4 and the points
// A (R1/R2), B (R2/R3), C (R3/flank), D (flank/underside) on the +y side.
struct RailGeometry {
  double alpha1{}, alpha2{}, alpha3{};  // rad, measured from the vertical
  double h_mm{};                        // vertical length of the flank
  double yA{}, zA{}, yB{}, zB{}, yC{}, zC{}, yD{}, zD{};
  double c2y{}, c2z{}, c3y{}, c3z{};  // centres of R2 and R3
};

// Solves the two projection equations of §1.4.1.1.4. Throws
// std::invalid_argument naming the parameter when no rail exists.
RailGeometry SolveRail(const RailParameters& p);

// The symmetric head from -yD to +yD as analytic sections.
PiecewiseProfile BuildRail(const RailParameters& p);

// Parses an angle given in rad ("0.05") or as 1:n ("1:20" -> atan(1/20)).
double ParseAngle(const std::string& text, const std::string& what);

}  // namespace flange
