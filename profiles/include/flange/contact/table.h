// Prebuilt contact tables (§1.3.1.1.2): for every wheel offset dy and roll
// dalpha on a grid, the running-surface and flange contact candidates of
// each wheel, the critical offset dy*(dalpha) of two-point contact, and the
// profiles themselves, in the layout of flange/formats/contact_table_file.h.
//
// For each dalpha the wheel is swept from the largest dy toward the flange
// (decreasing dy), the jump criteria find two-point contact, dy* is refined
// between the two grid steps, and the sweep continues past it so that wheel
// climb is covered.
#pragma once
#include <array>
#include <functional>
#include <string>

#include "flange/contact/multipoint.h"
#include "flange/contact/nearest.h"
#include "flange/contact/setup.h"
#include "flange/formats/contact_table_file.h"

namespace flange::contact {

struct TableGrid {
  double dy_min_mm = -16.0;  // lowest offset, relative to the SCR-SCW distance (toward the flange)
  double dy_max_mm = 16.0;   // highest offset: the wheel away from its rail while the other one climbs
  double dy_step_mm = 0.1;
  double dalpha_max_rad = 0.025;  // dalpha runs over [-max, max] (the manual's tool: +-1.4 deg)
  int dalpha_count = 21;          // odd, so that dalpha = 0 is a grid line (step 0.0025 rad)
  MultipointOptions multipoint;   // the potential points of §1.3.2 (none by default)
  bool IsValid(std::string* error) const;
};

// A candidate's table fields (ContactFields(), SI) with the wheel's
// nominal radius r0 and the lowest candidate's delta_z at the same wheel
// position (mm).
std::array<double, kContactFieldCount> PointFields(const ContactPoint& p, double lowest_mm, double r0_mm);

// Builds both sides. progress(fraction) is called as the work advances.
// Throws std::invalid_argument naming the side and grid point when the
// profiles do not overlap or the contact leaves their common extent.
ContactTableData BuildContactTable(const WheelsetSetup& setup, const ContactCriteria& criteria, const TableGrid& grid,
                                   const std::function<void(double)>& progress = {});

}  // namespace flange::contact
