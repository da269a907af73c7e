#include "flange/profiles/flange_dimensions.h"

#include <cmath>
#include <cstdio>

#include "flange/formats/error.h"

namespace flange {
namespace {
// y in [lo, hi] where z(y) = level, z(lo) above level and z(hi) below.
double Crossing(const Profile& p, double lo, double hi, double level) {
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (p.Z(mid) > level) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

FlangeDimensions ComputeFlangeDimensions(const Profile& w, const FlangeReference& ref) {
  if (w.kind() != ProfileKind::kWheel) {
    throw InputError(w.name(), "", "flange dimensions need a wheel profile");
  }
  if (!(w.y_min() <= 0.0 && w.y_max() > 0.0)) {
    throw InputError(w.name(), "", "does not span the running circle y = 0");
  }
  const auto& y = w.data().y_mm;
  const auto& z = w.data().z_mm;
  // tip: lowest point toward +y
  std::size_t tip = 0;
  double zmin = INFINITY;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i] > 0.0 && z[i] < zmin) {
      zmin = z[i];
      tip = i;
    }
  }
  const double z0 = w.Z(0.0);
  FlangeDimensions d;
  // refine the tip by golden-section search on the spline
  double a = y[tip > 0 ? tip - 1 : tip], b = y[tip + 1 < y.size() ? tip + 1 : tip];
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 80; ++it) {
    const double c = b - g * (b - a), e = a + g * (b - a);
    if (w.Z(c) < w.Z(e)) b = e;
    else a = c;
  }
  d.tip_y_mm = 0.5 * (a + b);
  d.tip_z_mm = w.Z(d.tip_y_mm);
  d.sh_mm = z0 - d.tip_z_mm;
  if (d.sh_mm < ref.sd_level_mm + 1.0) {
    throw InputError(w.name(), "",
                     "no flange found toward +y (lowest point only " + std::to_string(d.sh_mm) + " mm below z(0))");
  }
  // last crossing of each level on the flank between the tread and the tip
  auto flank_crossing = [&](double level) {
    std::size_t i = tip;
    while (i > 0 && z[i - 1] <= level) --i;
    if (i == 0) {
      throw InputError(w.name(), "", "flank does not reach " + std::to_string(level) + " mm");
    }
    return Crossing(w, y[i - 1], y[i], level);
  };
  const double y_sd = flank_crossing(z0 - ref.sd_level_mm);
  const double y_qr = flank_crossing(d.tip_z_mm + ref.qr_level_mm);
  d.sd_mm = ref.inner_face_y_mm - y_sd;
  d.qr_mm = y_qr - y_sd;
  return d;
}

void AnnotateFlangeDimensions(ProfileData& p) {
  if (p.kind != ProfileKind::kWheel) return;
  try {
    const FlangeDimensions d = ComputeFlangeDimensions(Profile(p));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", d.sd_mm);
    p.meta.Set("flange_sd_mm", buf);
    std::snprintf(buf, sizeof buf, "%.3f", d.sh_mm);
    p.meta.Set("flange_sh_mm", buf);
    std::snprintf(buf, sizeof buf, "%.3f", d.qr_mm);
    p.meta.Set("flange_qr_mm", buf);
  } catch (const InputError& e) {
    p.meta.Set("flange_dimensions", std::string("not found: ") + e.what());
  }
}

}  // namespace flange
