#include "flange/profiles/validate.h"
#include "flange/formats/text_fields.h"

#include <cmath>
#include <cstdio>

#include "flange/formats/error.h"

namespace flange {
void ValidateProfilePoints(const std::vector<double>& y, const std::vector<double>& z, const std::string& source,
                           const ValidationOptions& opt) {
  if (y.size() != z.size()) {
    throw InputError(
        source, "",
        "y and z have different lengths (" + std::to_string(y.size()) + " vs " + std::to_string(z.size()) + ")");
  }
  if (y.size() < opt.min_points) {
    throw InputError(
        source, "",
        "has " + std::to_string(y.size()) + " points (expected at least " + std::to_string(opt.min_points) + ")");
  }
  for (std::size_t i = 0; i < y.size(); ++i) {
    const std::string where = "point " + std::to_string(i + 1);
    if (!std::isfinite(y[i]) || !std::isfinite(z[i])) {
      throw InputError(source, where, "non-finite coordinate (expected finite y, z in mm)");
    }
    if (i > 0 && y[i] == y[i - 1]) {
      throw InputError(source, where, "duplicate y = " + FormatNumber(y[i], 4) + " (expected strictly increasing y)");
    }
    if (i > 0 && y[i] < y[i - 1]) {
      throw InputError(
          source, where,
          "y = " + FormatNumber(y[i], 4) + " after " + FormatNumber(y[i - 1], 4) + " (expected strictly increasing y)");
    }
  }
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    const double cy = y[i + 1] - y[i - 1], cz = z[i + 1] - z[i - 1];
    const double chord = std::hypot(cy, cz);
    const double dist = std::abs((y[i] - y[i - 1]) * cz - (z[i] - z[i - 1]) * cy) / chord;
    if (dist > opt.spike_mm && dist > 0.5 * chord) {
      throw InputError(source, "point " + std::to_string(i + 1),
                       "spike of " + FormatNumber(dist, 4) + " mm at y = " + FormatNumber(y[i], 4) +
                           " (neighbours are " + FormatNumber(chord, 4) + " mm apart)");
    }
  }
}

}  // namespace flange
