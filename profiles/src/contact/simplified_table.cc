#include "flange/contact/simplified_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flange::contact {
namespace {

// a candidate's fields at wheel height h, contact point (yr, zr) on the
// rail and angle beta, with the wheel origin shifted y toward the rail's outside
void Fill(ContactSlot* slot, std::size_t i, double y, double h, double yr, double zr, double beta, double r0,
          double rail_curvature) {
  auto& f = slot->field;
  const double zw = zr - h, r = r0 - zw;
  f[kYRail][i] = yr;
  f[kZRail][i] = zr;
  f[kYWheel][i] = yr + y;
  f[kZWheel][i] = zw;
  f[kAngle][i] = beta;
  f[kRollingRadius][i] = r;
  f[kCurvatureWheel][i] = 0.0;  // a cone across the rolling direction
  f[kCurvatureRail][i] = rail_curvature;
  f[kCurvatureRolling][i] = std::cos(beta) / r;
  f[kWheelHeight][i] = h;
  f[kOverswing][i] = r * std::tan(beta);
  slot->valid[i] = 1.0;
}

}  // namespace

bool SimplifiedGeometry::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    *why = m;
    return false;
  };
  if (!(lambda > 0.0 && lambda < 1.0)) return fail("lambda (equivalent conicity) must lie in (0, 1)");
  if (!std::isfinite(epsilon)) return fail("epsilon must be finite");
  if (!(flange_clearance_m > 0.0 && flange_clearance_m < range_m))
    return fail("the flange clearance must lie in (0, range)");
  if (!(flange_angle_rad > std::atan(lambda) && flange_angle_rad < 1.5))
    return fail("the flange angle must lie between the tread's and 86 degrees");
  if (!(r0_m > 0.0 && running_circles_m > 0.0 && crown_radius_m > 0.0 && gauge_corner_radius_m > 0.0 &&
        flange_height_m > 0.0))
    return fail("radii, running-circle distance and flange height must be positive");
  if (!(step_m > 0.0 && range_m > 10.0 * step_m))
    return fail("the offset step must be positive and well below the range");
  return true;
}

ContactTableData BuildSimplifiedTable(const SimplifiedGeometry& g) {
  std::string why;
  if (!g.IsValid(&why)) throw std::invalid_argument("simplified contact geometry: " + why);
  const double e0 = 0.5 * g.running_circles_m, beta0 = g.beta0_rad >= 0.0 ? g.beta0_rad : std::atan(g.lambda);
  const double tan_flange = std::tan(g.flange_angle_rad), y_star = g.flange_clearance_m;
  ContactTableData t;
  t.r0_m = g.r0_m;
  t.running_circles_m = g.running_circles_m;
  t.created_by = "flange simplified-table";
  for (ContactTableSide& s : t.side) {
    s.scr_scw_m = 0.0;  // dy = -y: the shift toward the rail's outside
    s.inclination_rad = 0.0;
    s.dalpha_rad = {0.0};  // the simplified geometry does not depend on roll
    const int n = static_cast<int>(std::lround(2.0 * g.range_m / g.step_m)) + 1;
    for (int i = 0; i < n; ++i) s.dy_m.push_back(-g.range_m + i * g.step_m);
    const std::size_t ny = s.dy_m.size();
    for (ContactSlot* slot : {&s.tread, &s.flange}) {
      for (auto& f : slot->field) f.assign(ny, 0.0);
      slot->valid.assign(ny, 0.0);
    }
    for (std::size_t i = 0; i < ny; ++i) {
      const double y = s.scr_scw_m - s.dy_m[i];
      const double ht = g.lambda * y, hf = g.lambda * y_star + tan_flange * (y - y_star);
      Fill(&s.tread, i, y, ht, 0.0, 0.0, beta0 + g.epsilon * y / e0, g.r0_m, 1.0 / g.crown_radius_m);
      Fill(&s.flange, i, y, hf, g.flange_y_rail_m, g.flange_z_rail_m, g.flange_angle_rad, g.r0_m,
           1.0 / g.gauge_corner_radius_m);
      // the gap of each to the one touching first (the higher wheel position)
      const double top = std::max(ht, hf);
      s.tread.field[kGap][i] = top - ht;
      s.flange.field[kGap][i] = top - hf;
    }
    s.dy_star_m = {s.scr_scw_m - y_star};
    s.has_two_point = {1.0};
    // drawn profiles: a cone with a straight flank at the flange angle
    // through the flange point, and a rail head with the crown radius
    ProfileData& w = s.wheel;
    w.name = "simplified wheel (lambda " + std::to_string(g.lambda).substr(0, 6) + ")";
    w.kind = ProfileKind::kWheel;
    const double yc = (g.flange_y_rail_m + y_star) * 1e3, zc = (g.flange_z_rail_m - g.lambda * y_star) * 1e3;
    const double root = (zc + tan_flange * yc) / (tan_flange - g.lambda);  // tread meets flank
    const double tip = yc + (zc + g.flange_height_m * 1e3) / tan_flange;
    for (double y = -60.0; y < root; y += 5.0) {
      w.y_mm.push_back(y);
      w.z_mm.push_back(-g.lambda * y);
    }
    for (auto [y, z] : {std::pair{root, -g.lambda * root},
                        {tip, -g.flange_height_m * 1e3},
                        {tip + 3.0, -g.flange_height_m * 1e3},
                        {tip + 10.0, 0.0}}) {
      w.y_mm.push_back(y);
      w.z_mm.push_back(z);
    }
    ProfileData& r = s.rail;
    r.name = "simplified rail head";
    r.kind = ProfileKind::kRail;
    const double crown = g.crown_radius_m * 1e3, ys = g.flange_y_rail_m * 1e3, zs = g.flange_z_rail_m * 1e3;
    r.y_mm = {-ys - 1.5, -ys};
    r.z_mm = {-40.0, zs};
    for (double y = -25.0; y <= 25.0 + 1e-9; y += 2.5) {
      r.y_mm.push_back(y);
      r.z_mm.push_back(-y * y / (2.0 * crown));
    }
    r.y_mm.insert(r.y_mm.end(), {ys, ys + 1.5});
    r.z_mm.insert(r.z_mm.end(), {zs, -40.0});
  }
  return t;
}

}  // namespace flange::contact
