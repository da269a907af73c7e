// Contact tables from the simplified contact geometry (§1.3.1.1.3.3): the
// equivalent conicity lambda and the contact angle parameter epsilon in
// place of profiles. For a wheel shifted by y toward its rail's outside
// (the flange side):
//   rolling radius r = r0 + lambda y, contact angle beta = beta0 + epsilon y / e0,
//   wheel height h = lambda y (e0 half the running-circle distance);
// beyond the flange clearance y* the flange touches at the point (y_r*,
// z_r*) of the rail with the flange angle beta*, climbing at tan(beta*).
// The runtime reads the result like any table, so every creep model runs
// on it. (The manual's beta formula carries 2 epsilon y / (S/2); with
// E(y) = (beta_l - beta_r) e0 / 2 = epsilon y, as flange pair fits it,
// the slope is epsilon / e0.)
#pragma once
#include <string>

#include "flange/formats/contact_table_file.h"

namespace flange::contact {

struct SimplifiedGeometry {
  double lambda = 0.05;                                      // equivalent conicity
  double epsilon = 0.0;                                      // contact angle parameter
  double beta0_rad = -1.0;                                   // nominal contact angle; < 0: atan(lambda), the cone's
  double flange_clearance_m = 0.0065;                        // y*: two-point contact from this shift on
  double flange_angle_rad = 1.2217304763960306;              // beta*: 70 degrees
  double flange_y_rail_m = 0.035, flange_z_rail_m = -0.012;  // the flange's point on the rail (SCR)
  double r0_m = 0.46;
  double running_circles_m = 1.5;
  double crown_radius_m = 0.3;           // the rail's transverse radius under the tread (Hertz)
  double gauge_corner_radius_m = 0.013;  // and at the flange point
  double flange_height_m = 0.028;        // for the drawn wheel and the wheel-lift reference
  double range_m = 0.016;                // offsets run over +- this
  double step_m = 1e-4;
  bool IsValid(std::string* why) const;
};

// Throws std::invalid_argument with the reason when the geometry is invalid.
ContactTableData BuildSimplifiedTable(const SimplifiedGeometry& g);

}  // namespace flange::contact
