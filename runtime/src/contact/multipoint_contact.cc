#include "flange/runtime/contact/multipoint_contact.h"

#include <algorithm>
#include <cmath>

#include "table_cell.h"

namespace flange::runtime {

bool LookupMultipoint(const ContactTable& table, WheelSide side, double dy_m, double dalpha_rad, MultipointLookup* out,
                      double jump_limit_m) {
  const ContactTableSide& s = table.data().side[static_cast<std::size_t>(side)];
  const ContactMultipoint& m = s.multipoint;
  if (m.points == 0) return false;
  double tb = 0.0, ta = 0.0;
  out->clamped = false;
  const std::size_t i = contact_detail::Cell(s.dy_m, dy_m, &tb, &out->clamped);
  const std::size_t j = contact_detail::Cell(s.dalpha_rad, dalpha_rad, &ta, &out->clamped);
  const std::size_t ny = s.dy_m.size(), i1 = std::min(i + 1, ny - 1);
  const std::size_t j1 = s.dalpha_rad.size() > 1 ? j + 1 : j;
  const std::array<std::size_t, 4> entry = {j * ny + i, j * ny + i1, j1 * ny + i, j1 * ny + i1};
  const std::array<double, 4> w = {(1 - tb) * (1 - ta), tb * (1 - ta), (1 - tb) * ta, tb * ta};
  const std::size_t k = static_cast<std::size_t>(m.points), ns = m.s_m.size();
  out->s = m.s_m;
  // the heaviest corner's points, each blended with its match (the
  // nearest on the rail within the jump limit) in the other corners; a
  // corner without a match leaves the blend and the rest take its weight.
  // A point missing in the heaviest corner lies beyond the gap limit there.
  const std::size_t ref = static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin());
  out->count = static_cast<int>(m.count[entry[ref]]);
  out->blended = true;
  for (std::size_t p = 0; p < static_cast<std::size_t>(out->count); ++p) {
    const double y_ref = m.field[kYRail][entry[ref] * k + p];
    std::array<std::size_t, 4> at{};
    std::array<double, 4> weight{};
    double total = 0.0;
    for (std::size_t c = 0; c < 4; ++c) {
      if (!(w[c] > 0.0)) continue;
      std::size_t best = 0;
      double gap = 1e300;
      for (std::size_t q = 0; q < static_cast<std::size_t>(m.count[entry[c]]); ++q) {
        const double d = std::abs(m.field[kYRail][entry[c] * k + q] - y_ref);
        if (d < gap) {
          gap = d;
          best = q;
        }
      }
      if (!(gap <= jump_limit_m)) {
        out->blended = false;
        continue;
      }
      at[c] = entry[c] * k + best;
      weight[c] = w[c];
      total += w[c];
    }
    MultipointCandidate& q = out->point[p];
    q.value.fill(0.0);
    std::fill_n(q.separation.begin(), ns, 0.0);
    for (std::size_t c = 0; c < 4; ++c) {
      if (weight[c] == 0.0) continue;
      const double wc = weight[c] / total;
      for (std::size_t f = 0; f < kContactFieldCount; ++f) q.value[f] += wc * m.field[f][at[c]];
      const double* h = m.separation.data() + at[c] * ns;
      for (std::size_t n = 0; n < ns; ++n) q.separation[n] += wc * h[n];
    }
  }
  return true;
}

namespace {

// The sample index of the ridge of point i's separation between it (s = 0)
// and point j: the largest h between them, j's place taken along i's
// tangent from the rail points (SCR); the curve's end where j is no
// point (-1 or count). zero: the index of s = 0.
std::size_t Ridge(const MultipointLookup& look, std::size_t zero, int i, int j) {
  const std::span<const double> s = look.s;
  const MultipointCandidate& a = look.point[static_cast<std::size_t>(i)];
  const std::size_t n = s.size();
  if (j < 0 || j >= look.count) return j < i ? 0 : n - 1;
  const MultipointCandidate& b = look.point[static_cast<std::size_t>(j)];
  const double along = (b[kYRail] - a[kYRail]) * std::cos(a[kAngle]) + (b[kZRail] - a[kZRail]) * std::sin(a[kAngle]);
  std::size_t best = j < i ? 0 : n - 1;
  double top = -1e300;
  for (std::size_t k = 0; k < n; ++k) {
    const bool between = j < i ? (s[k] >= along && k <= zero) : (s[k] <= along && k >= zero);
    if (between && a.separation[k] > top) {
      top = a.separation[k];
      best = k;
    }
  }
  return best;
}

}  // namespace

int MultipointNormal(const MultipointLookup& lookup, double height, const Material& material,
                     const KikPiotrowskiOptions& options, std::span<MultipointPatch> out) {
  const int count = lookup.count;
  const std::size_t zero =
      static_cast<std::size_t>(std::lower_bound(lookup.s.begin(), lookup.s.end(), 0.0) - lookup.s.begin());
  std::array<double, kMultipointMaxPoints> approach{};
  for (int i = 0; i < count; ++i) {
    const MultipointCandidate& c = lookup.point[static_cast<std::size_t>(i)];
    approach[static_cast<std::size_t>(i)] = (c[kWheelHeight] - height) * std::cos(c[kAngle]);
  }
  // neighbours i, i + 1 share one patch where the virtual interpenetration
  // crosses the ridge between them: the deeper one's k_delta delta beyond
  // the ridge's separation on its curve
  std::array<bool, kMultipointMaxPoints> merged{};  // i with i + 1
  for (int i = 0; i + 1 < count; ++i) {
    const int deep = approach[static_cast<std::size_t>(i)] >= approach[static_cast<std::size_t>(i + 1)] ? i : i + 1;
    const MultipointCandidate& c = lookup.point[static_cast<std::size_t>(deep)];
    const std::size_t ridge = Ridge(lookup, zero, deep, deep == i ? i + 1 : i);
    merged[static_cast<std::size_t>(i)] = options.interpenetration_factor * approach[static_cast<std::size_t>(deep)] >
                                          c.separation[ridge] - c.separation[zero];
  }
  int n = 0;
  for (int first = 0; first < count && static_cast<std::size_t>(n) < out.size();) {
    int last = first;
    while (last + 1 < count && merged[static_cast<std::size_t>(last)]) ++last;
    // the region's deepest point takes it, up to the ridges beyond it
    int i = first;
    for (int k = first + 1; k <= last; ++k)
      if (approach[static_cast<std::size_t>(k)] > approach[static_cast<std::size_t>(i)]) i = k;
    const int lo_side = first - 1, hi_side = last + 1;
    first = last + 1;
    const MultipointCandidate& c = lookup.point[static_cast<std::size_t>(i)];
    MultipointPatch p;
    p.point = i;
    p.angle = c[kAngle];
    p.approach = approach[static_cast<std::size_t>(i)];
    if (!(p.approach > 0.0)) continue;
    const std::size_t lo = Ridge(lookup, zero, i, lo_side), hi = Ridge(lookup, zero, i, hi_side);
    if (!(hi > lo)) continue;
    const SeparationCurve curve{lookup.s.subspan(lo, hi - lo + 1),
                                std::span<const double>(c.separation.data() + lo, hi - lo + 1)};
    if (!(curve.y.front() <= 0.0 && curve.y.back() >= 0.0)) continue;
    p.patch = KikPiotrowskiNormal(curve, 0.0, p.approach, 0.5 * c[kCurvatureRolling], material, options);
    if (p.patch.strips == 0) continue;
    p.normal_force = p.patch.normal_force;
    out[static_cast<std::size_t>(n++)] = p;
  }
  return n;
}

}  // namespace flange::runtime
