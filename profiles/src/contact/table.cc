#include "flange/contact/table.h"
#include "flange/formats/text_fields.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flange/contact/nearest.h"
#include "flange/contact/two_point.h"

namespace flange::contact {

bool TableGrid::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(dy_max_mm > dy_min_mm)) return fail("dy max must exceed dy min");
  if (!(dy_step_mm >= 0.005 && dy_step_mm <= 1.0)) return fail("dy step must be in [0.005, 1] mm");
  if ((dy_max_mm - dy_min_mm) / dy_step_mm > 20000) return fail("dy grid too fine (more than 20000 steps)");
  if (!(dalpha_max_rad > 0.0 && dalpha_max_rad <= 0.1)) return fail("dalpha max must be in (0, 0.1] rad");
  if (!multipoint.IsValid(error)) return false;
  if (dalpha_count < 1 || dalpha_count > 201 || dalpha_count % 2 == 0)
    return fail("dalpha count must be odd, 1 to 201");
  return true;
}

std::array<double, kContactFieldCount> PointFields(const ContactPoint& p, double lowest_mm, double r0_mm) {
  std::array<double, kContactFieldCount> f{};
  const double r = r0_mm - p.z_wheel;
  f[kYRail] = p.y_rail * 1e-3;
  f[kZRail] = p.z_rail * 1e-3;
  f[kYWheel] = p.y_wheel * 1e-3;
  f[kZWheel] = p.z_wheel * 1e-3;
  f[kAngle] = p.angle;
  f[kRollingRadius] = r * 1e-3;
  f[kCurvatureWheel] = p.curvature_wheel * 1e3;
  f[kCurvatureRail] = p.curvature_rail * 1e3;
  f[kCurvatureRolling] = std::cos(p.angle) / (r * 1e-3);
  f[kWheelHeight] = -p.delta_z * 1e-3;
  f[kGap] = (p.delta_z - lowest_mm) * 1e-3;
  f[kOverswing] = r * 1e-3 * std::tan(p.angle);
  return f;
}

namespace {

void Store(ContactSlot& slot, std::size_t k, const ContactPoint& p, double lowest, double r0_mm) {
  const std::array<double, kContactFieldCount> f = PointFields(p, lowest, r0_mm);
  for (std::size_t i = 0; i < f.size(); ++i) slot.field[i][k] = f[i];
  slot.valid[k] = 1.0;
}

// Copies the nearest valid entry of the row into invalid entries (or the
// fallback slot where the whole row is invalid), so that no NaN is written.
void FillRow(ContactSlot& slot, const ContactSlot& fallback, std::size_t row, std::size_t ny) {
  const std::size_t base = row * ny;
  int last = -1;
  std::vector<int> nearest(ny, -1);
  for (std::size_t i = 0; i < ny; ++i) {
    if (slot.valid[base + i] > 0.5) last = static_cast<int>(i);
    nearest[i] = last;
  }
  last = -1;
  for (std::size_t j = ny; j-- > 0;) {
    if (slot.valid[base + j] > 0.5) last = static_cast<int>(j);
    if (nearest[j] < 0 || (last >= 0 && last - static_cast<int>(j) < static_cast<int>(j) - nearest[j]))
      nearest[j] = last;
  }
  for (std::size_t i = 0; i < ny; ++i) {
    if (slot.valid[base + i] > 0.5) continue;
    for (int f = 0; f < kContactFieldCount; ++f) {
      auto& v = slot.field[static_cast<std::size_t>(f)];
      v[base + i] = nearest[i] >= 0 ? v[base + static_cast<std::size_t>(nearest[i])]
                                    : fallback.field[static_cast<std::size_t>(f)][base + i];
    }
  }
}

ContactTableSide BuildSide(Side s, const WheelsetSetup& setup, const ContactCriteria& criteria, const TableGrid& grid,
                           const std::function<void(double)>& tick) {
  const SideSetup& ss = setup.side(s);
  const NearestPoints np(ss, criteria);
  ContactTableSide out;
  const int ny = static_cast<int>(std::lround((grid.dy_max_mm - grid.dy_min_mm) / grid.dy_step_mm)) + 1;
  for (int i = 0; i < ny; ++i) out.dy_m.push_back((ss.scr_scw_mm + grid.dy_min_mm + i * grid.dy_step_mm) * 1e-3);
  for (int j = 0; j < grid.dalpha_count; ++j)
    out.dalpha_rad.push_back(
        grid.dalpha_count == 1 ? 0.0 : -grid.dalpha_max_rad + 2.0 * grid.dalpha_max_rad * j / (grid.dalpha_count - 1));
  const std::size_t na = out.dalpha_rad.size(), n = static_cast<std::size_t>(ny);
  for (ContactSlot* slot : {&out.tread, &out.flange}) {
    for (auto& f : slot->field) f.assign(na * n, 0.0);
    slot->valid.assign(na * n, 0.0);
  }
  out.dy_star_m.assign(na, out.dy_m.front());
  out.has_two_point.assign(na, 0.0);
  InitMultipoint(grid.multipoint, na, n, &out.multipoint);
  const double r0_mm = setup.r0_m * 1e3;
  const std::string side_name = SideName(s);
  // flange tip (the wheel's lowest point) over the rail head: derailed
  const ProfileData& wd = ss.wheel->data();
  const std::size_t tip = static_cast<std::size_t>(std::min_element(wd.z_mm.begin(), wd.z_mm.end()) - wd.z_mm.begin());
  const double tip_y = wd.y_mm[tip], tip_z = wd.z_mm[tip];
  const double gauge_y = GaugePointMm(*ss.rail, ss.inclination_rad);
  for (std::size_t j = 0; j < na; ++j) {
    const double da = out.dalpha_rad[j];
    // sweep toward the flange: step k is grid index n-1-k
    std::vector<std::vector<ContactPoint>> steps(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double dy = out.dy_m[n - 1 - k] * 1e3;
      try {
        steps[k] = np.Minima(dy, da);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(side_name + " side, dy = " + FormatNumber(dy, 4) + " mm, dalpha = " +
                                    FormatNumber(da, 4) + " rad: " + e.what() + " (narrow the dy grid)");
      }
      double lowest = 1e300;
      bool edge = false;
      for (const ContactPoint& c : steps[k])
        if (c.delta_z < lowest) {
          lowest = c.delta_z;
          edge = c.at_edge;
        }
      const double tip_y0 = dy + tip_y * std::cos(da) - tip_z * std::sin(da);
      if (tip_y0 < gauge_y)
        throw std::invalid_argument(side_name + " side, dy = " + FormatNumber(dy, 4) + " mm, dalpha = " +
                                    FormatNumber(da, 4) + " rad: the flange tip (SCR0 y = " + FormatNumber(tip_y0, 4) +
                                    " mm) is over the rail head (gauge point at " + FormatNumber(gauge_y, 4) +
                                    " mm): the wheel is derailed there; raise --dy-min");
      if (edge)
        throw std::invalid_argument(side_name + " side, dy = " + FormatNumber(dy, 4) +
                                    " mm, dalpha = " + FormatNumber(da, 4) +
                                    " rad: the contact lies at the end of the common extent of the wheel and rail "
                                    "profiles; the grid exceeds the profiles (narrow --dy-min/--dy-max)");
    }
    const TwoPointTrack t = TrackTwoPoint(steps, criteria);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t idx = j * n + (n - 1 - k);
      double lowest = 1e300;
      for (const ContactPoint& c : steps[k]) lowest = std::min(lowest, c.delta_z);
      if (t.tread[k] >= 0) Store(out.tread, idx, steps[k][static_cast<std::size_t>(t.tread[k])], lowest, r0_mm);
      if (t.flange[k] >= 0) Store(out.flange, idx, steps[k][static_cast<std::size_t>(t.flange[k])], lowest, r0_mm);
      StoreMultipoint(np, grid.multipoint, r0_mm, idx, out.dy_m[n - 1 - k] * 1e3, da, steps[k], &out.multipoint);
    }
    if (t.jump > 0) {
      const std::size_t b = static_cast<std::size_t>(t.jump - 1), a = static_cast<std::size_t>(t.jump);
      const CriticalPosition c = RefineCritical(
          [&](double dy) { return np.Minima(dy, da); }, out.dy_m[n - 1 - b] * 1e3, out.dy_m[n - 1 - a] * 1e3,
          steps[b][static_cast<std::size_t>(t.tread[b])], steps[a][static_cast<std::size_t>(t.flange[a])], 1e-6);
      out.dy_star_m[j] = c.s * 1e-3;
      out.has_two_point[j] = 1.0;
    }
    FillRow(out.tread, out.flange, j, n);
    FillRow(out.flange, out.tread, j, n);
    if (tick) tick(1.0 / static_cast<double>(na));
  }
  out.inclination_rad = ss.inclination_rad;
  out.scr_scw_m = ss.scr_scw_mm * 1e-3;
  out.wheel = ss.wheel->data();
  out.rail = ss.rail->data();
  return out;
}

}  // namespace

ContactTableData BuildContactTable(const WheelsetSetup& setup, const ContactCriteria& criteria, const TableGrid& grid,
                                   const std::function<void(double)>& progress) {
  std::string why;
  if (!setup.IsValid(&why)) throw std::invalid_argument(why);
  if (!criteria.IsValid(&why)) throw std::invalid_argument(why);
  if (!grid.IsValid(&why)) throw std::invalid_argument(why);
  ContactTableData t;
  t.r0_m = setup.r0_m;
  t.running_circles_m = setup.running_circles_mm * 1e-3;
  t.eta_y_m = criteria.eta_y_mm * 1e-3;
  t.eta_n = criteria.eta_n;
  double done = 0.0;
  auto tick = [&](double part) {
    done += 0.5 * part;
    if (progress) progress(done);
  };
  t.side[0] = BuildSide(Side::kLeft, setup, criteria, grid, tick);
  t.side[1] = BuildSide(Side::kRight, setup, criteria, grid, tick);
  return t;
}

}  // namespace flange::contact
