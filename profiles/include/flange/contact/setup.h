// Wheelset and track set-up for contact geometry: which profiles touch, how
// the rails are inclined and where the wheel frames sit over the rail frames.
//
// Units: mm for lengths (profiles are in mm), rad for angles, except r0 in m
// as on the command line. Frames: SCW for wheels (§1.1.3.5), SCR for rails
// (§1.2.1.1), SCR0 = SCR turned back upright by the rail inclination.
#pragma once
#include <memory>
#include <string>

#include "flange/profiles/profile.h"

namespace flange::contact {

enum class Side { kLeft = 0, kRight = 1 };
const char* SideName(Side side);  // "left" / "right"

// One wheel over one rail.
struct SideSetup {
  std::shared_ptr<const Profile> wheel;  // SCW, mm
  std::shared_ptr<const Profile> rail;   // SCR, mm
  double inclination_rad = 0.025;        // rail cant toward the track inside (§1.2.1.1)
  double scr_scw_mm = 3.0;               // SCR-SCW distance Δy (§1.2.1.1)
};

struct WheelsetSetup {
  SideSetup left;
  SideSetup right;
  double r0_m = 0.46;                  // nominal rolling radius
  double running_circles_mm = 1500.0;  // L, distance between the running circles
  // Checks the set-up; on failure returns false and says why in *error.
  bool IsValid(std::string* error) const;
  const SideSetup& side(Side s) const { return s == Side::kLeft ? left : right; }
};

// Criteria of the two-point contact search (§1.3.1.1.2, §1.4.2.7.3) and the
// step sizes of the nearest-point search (§1.3.1.1.1).
//
// The manual's example values are eta_y = 20 mm, eta_n = 0.5. S1002 on 60E1
// at 1:40 jumps 11 mm onto the gauge corner at a contact angle of 0.29 rad
// (n_y/n_z = 0.30), the classic two-point case, which those values would
// miss; the defaults here are 5 mm and 0.25, and both can be set.
struct ContactCriteria {
  double eta_y_mm = 5.0;        // minimum jump of the rail contact coordinate
  double eta_n = 0.25;          // minimum n_y/n_z (tan of the contact angle) after the jump
  double coarse_step_mm = 1.0;  // first scan of the rail profile
  double fine_step_mm = 0.1;    // second scan around each minimum
  double tolerance_mm = 1e-6;   // final polish of each minimum (golden section)
  bool IsValid(std::string* error) const;
};

// Lateral y (mm, SCR0) of the gauge point: the rail point furthest toward
// the track inside within 14 mm below the crown, as gauge is measured
// (EN 13848-1), with the rail turned by its inclination.
double GaugePointMm(const Profile& rail, double inclination_rad);

// SCR-SCW distance from gauge and back-to-back distance (§1.2.1.1):
// Δy = (S + 2 y_g - L) / 2 with L = back-to-back + 2 * tape offset, the tape
// circle lying tape_offset_mm from the wheel's inner face (70 mm for
// EN 13715 profiles) and y_g the gauge point above.
double ScrScwFromGauge(double gauge_mm, double back_to_back_mm, const Profile& rail, double inclination_rad,
                       double tape_offset_mm = 70.0);

// The same wheel and rail on both sides of a standard-gauge track
// (defaults: 1435 mm gauge, 1360 mm back-to-back, r0 0.46 m), the SCR-SCW
// distance from the gauge point.
WheelsetSetup SymmetricSetup(std::shared_ptr<const Profile> wheel, std::shared_ptr<const Profile> rail,
                             double inclination_rad, double gauge_mm = 1435.0, double back_to_back_mm = 1360.0,
                             double r0_m = 0.46);

// Distance between running circles from the back-to-back distance.
double RunningCirclesFromBackToBack(double back_to_back_mm, double tape_offset_mm = 70.0);

}  // namespace flange::contact
