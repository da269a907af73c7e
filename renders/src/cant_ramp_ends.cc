// The ends of a track's cant ramps, for the marks of `flange plot results
// --mark-ramps` (figures.h).
#include <algorithm>
#include <cmath>
#include <vector>

#include "flange/renders/figures.h"

namespace flange::renders {

std::vector<double> CantRampEnds(const std::vector<double>& s, const std::vector<double>& cant_left,
                                 const std::vector<double>& cant_right) {
  std::vector<double> ends;
  for (const std::vector<double>* cant : {&cant_left, &cant_right}) {
    const std::vector<double>& c = *cant;
    if (c.size() != s.size() || s.size() < 3) continue;
    std::vector<double> slope(s.size() - 1);
    double steepest = 0.0;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      slope[i] = s[i + 1] > s[i] ? (c[i + 1] - c[i]) / (s[i + 1] - s[i]) : 0.0;
      steepest = std::max(steepest, std::abs(slope[i]));
    }
    if (!(steepest > 0.0)) continue;
    // stretches of changing slope: their total change and their middle
    const double quiet = 1e-3 * steepest;
    for (std::size_t i = 1; i < slope.size();) {
      if (std::abs(slope[i] - slope[i - 1]) <= quiet) {
        ++i;
        continue;
      }
      const std::size_t first = i;
      while (i < slope.size() && std::abs(slope[i] - slope[i - 1]) > quiet) ++i;
      if (std::abs(slope[i - 1] - slope[first - 1]) >= 0.5 * steepest) ends.push_back(0.5 * (s[first] + s[i - 1]));
    }
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end(), [](double a, double b) { return std::abs(a - b) < 1e-6; }),
             ends.end());
  return ends;
}

}  // namespace flange::renders
