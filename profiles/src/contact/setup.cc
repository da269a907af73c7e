#include "flange/contact/setup.h"

#include <algorithm>
#include <cmath>

namespace flange::contact {

const char* SideName(Side side) { return side == Side::kLeft ? "left" : "right"; }

namespace {

bool SideValid(const SideSetup& s, const char* name, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = std::string(name) + " side: " + why;
    return false;
  };
  if (!s.wheel) return fail("no wheel profile");
  if (!s.rail) return fail("no rail profile");
  if (s.wheel->kind() != ProfileKind::kWheel) return fail("profile '" + s.wheel->name() + "' is not a wheel profile");
  if (s.rail->kind() != ProfileKind::kRail) return fail("profile '" + s.rail->name() + "' is not a rail profile");
  if (!std::isfinite(s.inclination_rad) || std::abs(s.inclination_rad) > 0.2)
    return fail("rail inclination must be within +-0.2 rad, got " + std::to_string(s.inclination_rad));
  if (!std::isfinite(s.scr_scw_mm) || std::abs(s.scr_scw_mm) > 50.0)
    return fail("SCR-SCW distance must be within +-50 mm, got " + std::to_string(s.scr_scw_mm));
  return true;
}

}  // namespace

bool WheelsetSetup::IsValid(std::string* error) const {
  if (!SideValid(left, "left", error) || !SideValid(right, "right", error)) return false;
  if (!(r0_m > 0.1 && r0_m < 2.0)) {
    if (error) *error = "nominal rolling radius r0 must be between 0.1 and 2 m, got " + std::to_string(r0_m);
    return false;
  }
  if (!(running_circles_mm > 500.0 && running_circles_mm < 3000.0)) {
    if (error)
      *error =
          "distance between running circles must be between 500 and 3000 mm, got " + std::to_string(running_circles_mm);
    return false;
  }
  return true;
}

bool ContactCriteria::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(eta_y_mm > 0.0)) return fail("eta_y must be positive (mm)");
  if (!(eta_n > 0.0)) return fail("eta_n must be positive");
  if (!(coarse_step_mm > 0.0 && coarse_step_mm <= 5.0)) return fail("coarse step must be in (0, 5] mm");
  if (!(fine_step_mm > 0.0 && fine_step_mm < coarse_step_mm))
    return fail("fine step must be positive and below the coarse step");
  if (!(tolerance_mm > 0.0 && tolerance_mm < fine_step_mm)) return fail("tolerance must be below the fine step");
  return true;
}

double GaugePointMm(const Profile& rail, double inclination_rad) {
  // scan the rail in SCR0 and keep the innermost point within 14 mm of the crown
  const double c = std::cos(inclination_rad), s = std::sin(inclination_rad);
  const auto& ys = rail.data().y_mm;
  const auto& zs = rail.data().z_mm;
  double top = -1e300;
  for (std::size_t i = 0; i < ys.size(); ++i) top = std::max(top, -ys[i] * s + zs[i] * c);
  double best = -1e300;
  for (std::size_t i = 0; i + 1 < ys.size(); ++i) {
    // linear pieces, sampled finely so that the 14 mm level is met exactly
    for (int k = 0; k < 8; ++k) {
      const double t = k / 8.0;
      const double y = ys[i] + t * (ys[i + 1] - ys[i]);
      const double z = zs[i] + t * (zs[i + 1] - zs[i]);
      const double Y = y * c + z * s, Z = -y * s + z * c;
      if (Z >= top - 14.0) best = std::max(best, Y);
    }
  }
  return best;
}

double RunningCirclesFromBackToBack(double back_to_back_mm, double tape_offset_mm) {
  return back_to_back_mm + 2.0 * tape_offset_mm;
}

double ScrScwFromGauge(double gauge_mm, double back_to_back_mm, const Profile& rail, double inclination_rad,
                       double tape_offset_mm) {
  const double lr = gauge_mm + 2.0 * GaugePointMm(rail, inclination_rad);
  return (lr - RunningCirclesFromBackToBack(back_to_back_mm, tape_offset_mm)) / 2.0;
}

WheelsetSetup SymmetricSetup(std::shared_ptr<const Profile> wheel, std::shared_ptr<const Profile> rail,
                             double inclination_rad, double gauge_mm, double back_to_back_mm, double r0_m) {
  WheelsetSetup s;
  s.left.wheel = std::move(wheel);
  s.left.rail = std::move(rail);
  s.left.inclination_rad = inclination_rad;
  s.left.scr_scw_mm = ScrScwFromGauge(gauge_mm, back_to_back_mm, *s.left.rail, inclination_rad);
  s.right = s.left;
  s.r0_m = r0_m;
  s.running_circles_mm = RunningCirclesFromBackToBack(back_to_back_mm);
  return s;
}

}  // namespace flange::contact
