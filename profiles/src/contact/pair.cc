#include "flange/contact/pair.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flange::contact {

bool PairOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(y_max_mm > 0.0 && y_max_mm <= 40.0)) return fail("y range must be in (0, 40] mm");
  if (!(step_mm > 0.0 && step_mm <= y_max_mm / 4.0)) return fail("y step must be positive and at most y_max/4");
  if (!(sigma_mm > 0.0)) return fail("sigma must be positive (mm)");
  if (!(interval_mm >= 0.0 && interval_mm <= y_max_mm)) return fail("fit interval must be in [0, y_max] mm");
  return true;
}

FlangeContact FindFlangeContact(const WheelsetGeometry& g, Side side, double y_max, double step, bool roll) {
  const double sign = side == Side::kLeft ? 1.0 : -1.0;
  const int n = static_cast<int>(std::floor(y_max / step + 1e-9)) + 1;
  std::vector<std::vector<ContactPoint>> steps;
  steps.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) steps.push_back(g.SideMinima(side, sign * i * step, roll));
  FlangeContact f;
  const TwoPointTrack t = TrackTwoPoint(steps, g.side(side).criteria());
  if (t.jump < 0) return f;
  const std::size_t before = static_cast<std::size_t>(t.jump - 1), after = static_cast<std::size_t>(t.jump);
  const ContactPoint& tread = steps[before][static_cast<std::size_t>(t.tread[before])];
  const ContactPoint& flange = steps[after][static_cast<std::size_t>(t.flange[after])];
  const CriticalPosition c =
      RefineCritical([&](double s) { return g.SideMinima(side, sign * s, roll); }, static_cast<double>(before) * step,
                     static_cast<double>(after) * step, tread, flange, 1e-6);
  f.found = true;
  f.clearance_mm = c.s;
  f.tread = c.tread;
  f.flange = c.flange;
  f.roll_rad = g.Solve(sign * c.s, roll).roll_rad;
  return f;
}

PairResult AnalysePair(const WheelsetSetup& setup, const ContactCriteria& criteria, const PairOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument(why);
  const WheelsetGeometry g(setup, criteria);
  PairResult r;
  r.sigma_mm = o.sigma_mm;
  r.flange[0] = FindFlangeContact(g, Side::kLeft, o.y_max_mm, o.step_mm, o.wheelset_roll);
  r.flange[1] = FindFlangeContact(g, Side::kRight, o.y_max_mm, o.step_mm, o.wheelset_roll);
  const double e0 = 0.5 * setup.running_circles_mm;
  const int n = static_cast<int>(std::lround(o.y_max_mm / o.step_mm));
  for (int k = -n; k <= n; ++k) {
    const double y = k * o.step_mm;
    const WheelsetPosition p = g.Solve(y, o.wheelset_roll);
    r.y_mm.push_back(y);
    r.roll_rad.push_back(p.roll_rad);
    for (int s = 0; s < 2; ++s) {
      const ContactPoint& c = s == 0 ? p.left : p.right;
      SideCurves& sc = r.side[static_cast<std::size_t>(s)];
      sc.y_rail.push_back(c.y_rail);
      sc.z_rail.push_back(c.z_rail);
      sc.y_wheel.push_back(c.y_wheel);
      sc.z_wheel.push_back(c.z_wheel);
      sc.angle.push_back(c.angle);
      sc.rolling_radius.push_back(g.RollingRadiusMm(c));
      sc.delta_z.push_back(c.delta_z);
      sc.curvature_wheel.push_back(c.curvature_wheel);
      sc.curvature_rail.push_back(c.curvature_rail);
      const FlangeContact& f = r.flange[static_cast<std::size_t>(s)];
      const double toward = s == 0 ? y : -y;
      sc.flange_contact.push_back(f.found && toward >= f.clearance_mm ? 1 : 0);
    }
    r.dr_mm.push_back(r.side[0].rolling_radius.back() - r.side[1].rolling_radius.back());
    r.e_mm.push_back(0.5 * (r.side[0].angle.back() - r.side[1].angle.back()) * e0);
  }
  // fit interval: the flange clearance by default (§1.3.1.1.3.1)
  double interval = o.interval_mm;
  if (interval <= 0.0) {
    interval = o.y_max_mm;
    for (const FlangeContact& f : r.flange)
      if (f.found) interval = std::min(interval, f.clearance_mm);
  }
  r.interval_mm = interval;
  SimplifiedContact& sc = r.simplified;
  sc.e0_mm = e0;
  sc.lambda = 0.5 * GaussSlope(r.y_mm, r.dr_mm, interval, o.sigma_mm);
  sc.epsilon = GaussSlope(r.y_mm, r.e_mm, interval, o.sigma_mm);
  const std::size_t mid = static_cast<std::size_t>(n);
  sc.beta0 = 0.5 * (r.side[0].angle[mid] + r.side[1].angle[mid]);
  for (std::size_t s = 0; s < 2; ++s) {
    const FlangeContact& f = r.flange[s];
    if (!f.found) continue;
    sc.y_star_mm[s] = f.clearance_mm;
    sc.beta_star[s] = f.flange.angle;
    sc.y_r_star_mm[s] = f.flange.y_rail;
    sc.z_r_star_mm[s] = f.flange.z_rail;
  }
  return r;
}

}  // namespace flange::contact
