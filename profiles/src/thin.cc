#include "flange/profiles/thin.h"

#include <cmath>
#include <stdexcept>

namespace flange {

ProfileData ThinToStep(const ProfileData& in, double step_mm) {
  if (!(step_mm > 0.0)) throw std::invalid_argument("ThinToStep: step must be > 0 mm");
  ProfileData out = in;
  out.y_mm.clear();
  out.z_mm.clear();
  const std::size_t n = in.y_mm.size();
  if (n == 0) return out;
  out.y_mm.push_back(in.y_mm[0]);
  out.z_mm.push_back(in.z_mm[0]);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double d = std::hypot(in.y_mm[i] - out.y_mm.back(), in.z_mm[i] - out.z_mm.back());
    const double to_end = std::hypot(in.y_mm[n - 1] - in.y_mm[i], in.z_mm[n - 1] - in.z_mm[i]);
    if (d >= step_mm && to_end >= 0.5 * step_mm) {
      out.y_mm.push_back(in.y_mm[i]);
      out.z_mm.push_back(in.z_mm[i]);
    }
  }
  if (n > 1) {
    out.y_mm.push_back(in.y_mm[n - 1]);
    out.z_mm.push_back(in.z_mm[n - 1]);
  }
  out.meta.Set("thinned_step_mm", std::to_string(step_mm));
  return out;
}

}  // namespace flange
