#include "flange/runtime/track/rail_stiffness.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "flange/formats/column_file.h"
#include "flange/formats/error.h"

namespace flange::runtime {
namespace {

double Value(const Curve& c, double s, double fallback) {
  if (c.empty()) return fallback;
  const double v = c.At(s);
  return std::isfinite(v) && v > 0.0 ? v : fallback;
}

}  // namespace

double RailStiffness::Vertical(int side, double s, double fallback) const {
  return Value(vertical[side == 0 ? 0 : 1], s, fallback);
}

double RailStiffness::Lateral(int side, double s, double fallback) const {
  return Value(lateral[side == 0 ? 0 : 1], s, fallback);
}

RailStiffness ReadRailStiffnessFile(const std::filesystem::path& file) {
  const std::vector<std::vector<double>> c = ReadColumnFile(file, 5);
  RailStiffness r;
  std::array<Curve*, 4> out{&r.vertical[0], &r.vertical[1], &r.lateral[0], &r.lateral[1]};
  for (std::size_t k = 0; k < 4; ++k) {
    out[k]->x = c[0];
    out[k]->hold = true;
    for (std::size_t i = 0; i < c[0].size(); ++i) {
      const double v = c[k + 1][i];
      if (v < 0.0)
        throw InputError(file.string(), "row " + std::to_string(i + 1),
                         "stiffness must be >= 0 N/m (0 stands for the run's constant), got " + std::to_string(v));
      out[k]->y.push_back(v > 0.0 ? v : std::numeric_limits<double>::quiet_NaN());
    }
  }
  return r;
}

}  // namespace flange::runtime
