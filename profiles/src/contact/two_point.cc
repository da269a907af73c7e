#include "flange/contact/two_point.h"

#include <cmath>
#include <limits>

namespace flange::contact {
namespace {

int Lowest(const std::vector<ContactPoint>& m) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(m.size()); ++i)
    if (best < 0 || m[static_cast<std::size_t>(i)].delta_z < m[static_cast<std::size_t>(best)].delta_z) best = i;
  return best;
}

// candidate nearest to y_rail on the rail, other than `skip`, within max_dist
int NearestTo(const std::vector<ContactPoint>& m, double y_rail, int skip, double max_dist) {
  int best = -1;
  double dist = max_dist;
  for (int i = 0; i < static_cast<int>(m.size()); ++i) {
    if (i == skip) continue;
    const double d = std::abs(m[static_cast<std::size_t>(i)].y_rail - y_rail);
    if (d < dist) {
      dist = d;
      best = i;
    }
  }
  return best;
}

}  // namespace

TwoPointTrack TrackTwoPoint(const std::vector<std::vector<ContactPoint>>& steps, const ContactCriteria& criteria) {
  const int n = static_cast<int>(steps.size());
  TwoPointTrack t;
  t.tread.assign(static_cast<std::size_t>(n), -1);
  t.flange.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> low(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) low[static_cast<std::size_t>(i)] = Lowest(steps[static_cast<std::size_t>(i)]);
  // jump criterion: y_r,i - y_r,i-1 > eta_y and n_y / n_z > eta_n
  for (int i = 1; i < n && t.jump < 0; ++i) {
    const ContactPoint& prev =
        steps[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(low[static_cast<std::size_t>(i - 1)])];
    const ContactPoint& cur =
        steps[static_cast<std::size_t>(i)][static_cast<std::size_t>(low[static_cast<std::size_t>(i)])];
    if (cur.y_rail - prev.y_rail > criteria.eta_y_mm && std::tan(cur.angle) > criteria.eta_n) t.jump = i;
  }
  const int split = t.jump < 0 ? n : t.jump;
  for (int i = 0; i < split; ++i) t.tread[static_cast<std::size_t>(i)] = low[static_cast<std::size_t>(i)];
  if (t.jump < 0) return t;
  for (int i = t.jump; i < n; ++i) t.flange[static_cast<std::size_t>(i)] = low[static_cast<std::size_t>(i)];
  // candidates move continuously between steps; half the jump criterion
  // separates them from the other candidate
  const double reach = 0.5 * criteria.eta_y_mm;
  for (int i = t.jump; i < n; ++i) {
    const int prev = t.tread[static_cast<std::size_t>(i - 1)];
    if (prev < 0) break;
    const double y = steps[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(prev)].y_rail;
    t.tread[static_cast<std::size_t>(i)] =
        NearestTo(steps[static_cast<std::size_t>(i)], y, low[static_cast<std::size_t>(i)], reach);
  }
  for (int i = t.jump - 1; i >= 0; --i) {
    const int next = t.flange[static_cast<std::size_t>(i + 1)];
    if (next < 0) break;
    const double y = steps[static_cast<std::size_t>(i + 1)][static_cast<std::size_t>(next)].y_rail;
    const int k = NearestTo(steps[static_cast<std::size_t>(i)], y, low[static_cast<std::size_t>(i)], reach);
    if (k >= 0 && std::tan(steps[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].angle) <= criteria.eta_n)
      break;
    t.flange[static_cast<std::size_t>(i)] = k;
  }
  return t;
}

CriticalPosition RefineCritical(const std::function<std::vector<ContactPoint>(double)>& minima, double s_before,
                                double s_after, const ContactPoint& tread, const ContactPoint& flange,
                                double tolerance) {
  CriticalPosition c;
  c.tread = tread;
  c.flange = flange;
  double a = s_before, b = s_after;
  ContactPoint ta = tread, fb = flange;
  const double reach = 0.5 * std::abs(flange.y_rail - tread.y_rail);
  for (int it = 0; it < 200 && std::abs(b - a) > tolerance; ++it) {
    const double mid = 0.5 * (a + b);
    const std::vector<ContactPoint> m = minima(mid);
    const int ti = NearestTo(m, ta.y_rail, -1, reach);
    const int fi = NearestTo(m, fb.y_rail, ti, reach);
    bool tread_lower;
    if (ti < 0) tread_lower = false;
    else if (fi < 0) tread_lower = true;
    else tread_lower = m[static_cast<std::size_t>(ti)].delta_z < m[static_cast<std::size_t>(fi)].delta_z;
    if (ti >= 0) c.tread = m[static_cast<std::size_t>(ti)];
    if (fi >= 0) c.flange = m[static_cast<std::size_t>(fi)];
    if (tread_lower) {
      a = mid;
      if (ti >= 0) ta = m[static_cast<std::size_t>(ti)];
    } else {
      b = mid;
      if (fi >= 0) fb = m[static_cast<std::size_t>(fi)];
    }
  }
  c.s = 0.5 * (a + b);
  return c;
}

}  // namespace flange::contact
