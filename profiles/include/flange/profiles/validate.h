// Checks on profile point lists before they become a Profile.
#pragma once

#include <string>
#include <vector>

namespace flange {

struct ValidationOptions {
  std::size_t min_points = 4;
  // A point is a spike when its distance to the chord of its neighbours
  // exceeds spike_mm and also half that chord's length (a sharp, isolated
  // excursion, not a steep but smooth flank).
  double spike_mm = 0.5;
};

// Throws InputError("<source>: point N: ...") on fewer than min_points,
// NaN/inf, duplicate or decreasing y, or a spike.
void ValidateProfilePoints(const std::vector<double>& y_mm, const std::vector<double>& z_mm, const std::string& source,
                           const ValidationOptions& options = {});

}  // namespace flange
