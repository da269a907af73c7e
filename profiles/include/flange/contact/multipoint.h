// Multi-point contact tables (§1.3.2): at each grid entry (dy, dalpha) the
// potential contact points of a wheel over its rail, the local minima of
// the vertical gap delta_z within a gap limit of the lowest, numbered from
// the field side, and for each the separation of the undeformed profiles
// along its normal, which the runtime's Kik-Piotrowski patches take.
//
// The separation at offset s: the line through the rail point P + s T
// along the normal N (T the rail's unit tangent at P, toward +y; N turned
// a quarter from it, up at angle 0) meets the rail at P + s T + t_r N and
// the wheel, at the point's own touching height, at P + s T + t_w N;
// h(s) = t_w - t_r (Newton on each profile's spline). Where a profile turns
// away from T (its tangent within 5 degrees of N) or ends, h is
// kMultipointFar.
#pragma once
#include <string>
#include <vector>

#include "flange/contact/nearest.h"
#include "flange/formats/contact_table_file.h"

namespace flange::contact {

struct MultipointOptions {
  int points = 0;               // potential points kept per entry (0: no multi-point data)
  double gap_max_mm = 1.0;      // minima further than this above the lowest are left out
  double half_width_mm = 20.0;  // the separation's offsets s over [-w, w] (S1002 on 60E1 centred: a 19 mm patch)
  double step_mm = 0.5;
  bool IsValid(std::string* error) const;
};

// The separation h (m) along the normal of candidate c at the offsets s (mm).
std::vector<double> NormalSeparation(const NearestPoints& np, const ContactPoint& c, double dy_mm, double dalpha,
                                     const std::vector<double>& s_mm);

// Sizes *m for a grid of na rolls by ny offsets (options.points = 0: none).
void InitMultipoint(const MultipointOptions& options, std::size_t na, std::size_t ny, ContactMultipoint* m);

// Stores the grid entry `entry` (dalpha row major) from the candidates
// `minima` of np at (dy, dalpha) (mm, rad); r0 in mm.
void StoreMultipoint(const NearestPoints& np, const MultipointOptions& options, double r0_mm, std::size_t entry,
                     double dy_mm, double dalpha, std::vector<ContactPoint> minima, ContactMultipoint* m);

}  // namespace flange::contact
