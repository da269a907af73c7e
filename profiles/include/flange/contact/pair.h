// Analysis of a wheelset's pair of profiles (§1.4.1.1.3): contact type,
// flange clearance per side, contact positions, rolling radius difference
// dr(y), contact angles, E(y), equivalent conicity and contact angle
// parameter (§1.3.1.1.3) and the simplified-contact parameters
// (§1.3.1.1.3.3, Figure 1.201). Lengths in mm, angles in rad.
#pragma once
#include <array>
#include <vector>

#include "flange/contact/conicity.h"
#include "flange/contact/two_point.h"
#include "flange/contact/wheelset.h"

namespace flange::contact {

struct PairOptions {
  double y_max_mm = 10.0;    // curves run over [-y_max, y_max]
  double step_mm = 0.1;      // step of the lateral displacement
  double sigma_mm = 2.5;     // normal weight of the least-squares fits
  double interval_mm = 0.0;  // fit interval; 0 = the smaller flange clearance (or y_max)
  // Roll the rigid wheelset so that both wheels touch (true), or keep it
  // level (false: the textbook dr(y) = 2 lambda y of a cone on any rail).
  bool wheelset_roll = true;
  bool IsValid(std::string* error) const;
};

// Curves of one wheel versus the wheelset displacement.
struct SideCurves {
  std::vector<double> y_rail, z_rail;                   // contact on the rail, SCR
  std::vector<double> y_wheel, z_wheel;                 // contact on the wheel, SCW
  std::vector<double> angle;                            // contact angle beta (rad)
  std::vector<double> rolling_radius;                   // r0 - z_wheel (mm)
  std::vector<double> delta_z;                          // lowest delta_z (mm), see nearest.h
  std::vector<double> curvature_wheel, curvature_rail;  // 1/mm
  std::vector<int> flange_contact;                      // 1 past the flange clearance (two-point side)
};

// Flange (two-point) contact of one side, reached as the wheelset moves
// toward that rail.
struct FlangeContact {
  bool found = false;       // the pair allows two-point contact on this side
  double clearance_mm = 0;  // |y| at two-point contact (flange clearance, y*)
  double roll_rad = 0;      // wheelset roll there
  ContactPoint tread;       // running-surface point at two-point contact
  ContactPoint flange;      // flange point at two-point contact (y_r*, z_r*, beta*)
};

// Simplified-contact parameters (§1.3.1.1.3.3): r = r0 +- lambda y,
// beta = beta0 +- epsilon y / e0, flange contact past y* at (y_r*, z_r*) with
// angle beta*. The manual's E(y) = (beta_l - beta_r)/2 * S/2 ~ epsilon y is
// fitted without its stray factor 2 (Wickens' definition).
struct SimplifiedContact {
  double lambda = 0;                    // equivalent conicity (normal-weighted fit)
  double epsilon = 0;                   // contact angle parameter
  double beta0 = 0;                     // contact angle at y = 0 (mean of the sides), rad
  double e0_mm = 0;                     // half the distance between running circles
  std::array<double, 2> y_star_mm{};    // flange clearance per side (left, right); 0 if none
  std::array<double, 2> beta_star{};    // flange contact angle per side
  std::array<double, 2> y_r_star_mm{};  // flange contact point on the rail, SCR y
  std::array<double, 2> z_r_star_mm{};  // flange contact point on the rail, SCR z
};

struct PairResult {
  std::vector<double> y_mm;             // wheelset displacement (+ left)
  std::vector<double> roll_rad;         // wheelset roll
  std::vector<double> dr_mm;            // r_left - r_right
  std::vector<double> e_mm;             // E(y) = (beta_l - beta_r) / 2 * e0 (mm rad)
  std::array<SideCurves, 2> side;       // left, right
  std::array<FlangeContact, 2> flange;  // left, right
  SimplifiedContact simplified;
  double interval_mm = 0;  // interval used for lambda and epsilon
  double sigma_mm = 0;
  bool two_point() const { return flange[0].found || flange[1].found; }
  RrdCurve Rrd() const { return {y_mm, dr_mm}; }
};

PairResult AnalysePair(const WheelsetSetup& setup, const ContactCriteria& criteria, const PairOptions& options = {});

// Flange contact of one side found by sweeping the wheelset toward that rail
// from y = 0 to y_max (step mm) and refining the critical displacement.
FlangeContact FindFlangeContact(const WheelsetGeometry& geometry, Side side, double y_max_mm, double step_mm,
                                bool wheelset_roll = true);

}  // namespace flange::contact
