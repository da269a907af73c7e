#include "flange/runtime/contact/contact_table.h"

#include <algorithm>
#include <cmath>

#include "table_cell.h"

namespace flange::runtime {
namespace {

// Linear blend of entries a and b of a slot with weight t on b; where they
// differ on the rail by more than `limit` (a jump between them) or one is
// invalid, the nearer entry is taken.
ContactCandidate Pair(const ContactCandidate& a, const ContactCandidate& b, double t, double limit) {
  if (a.valid && b.valid && std::abs(a.value[kYRail] - b.value[kYRail]) <= limit) {
    ContactCandidate c;
    c.valid = true;
    for (std::size_t f = 0; f < kContactFieldCount; ++f) c.value[f] = (1 - t) * a.value[f] + t * b.value[f];
    return c;
  }
  return t < 0.5 ? a : b;
}

ContactCandidate Entry(const ContactSlot& s, std::size_t k) {
  ContactCandidate c;
  c.valid = s.valid[k] > 0.5;
  for (std::size_t f = 0; f < kContactFieldCount; ++f) c.value[f] = s.field[f][k];
  return c;
}

// the four entries of a slot around cell (i, j) with its next row j1
std::array<ContactCandidate, 4> Around(const ContactSlot& s, std::size_t ny, std::size_t i, std::size_t j,
                                       std::size_t j1) {
  const std::size_t i1 = i + 1 < ny ? i + 1 : i;
  return {Entry(s, j * ny + i), Entry(s, j * ny + i1), Entry(s, j1 * ny + i), Entry(s, j1 * ny + i1)};
}

// along dy within the two dalpha rows first (where the contact jumps), then
// across dalpha (where it moves smoothly, roughly R * dalpha per step)
ContactCandidate Blend(const std::array<ContactCandidate, 4>& e, bool two_rows, double tb, double ta, double jump_dy,
                       double jump_da) {
  const ContactCandidate r0 = Pair(e[0], e[1], tb, jump_dy);
  if (!two_rows) return r0;
  const ContactCandidate r1 = Pair(e[2], e[3], tb, jump_dy);
  return Pair(r0, r1, ta, jump_da);
}

// the dalpha row nearest zero relative roll
std::size_t RowNearestZero(const ContactTableSide& s) {
  std::size_t j = 0;
  for (std::size_t k = 1; k < s.dalpha_rad.size(); ++k)
    if (std::abs(s.dalpha_rad[k]) < std::abs(s.dalpha_rad[j])) j = k;
  return j;
}

}  // namespace

ContactTable::ContactTable(ContactTableData data, double jump_limit_m)
    : data_(std::move(data)), jump_limit_m_(jump_limit_m) {}

namespace {
ContactCandidate BlendCandidates(const ContactCandidate& a, const ContactCandidate& b, double w) {
  if (!a.valid) return b;
  if (!b.valid) return a;
  ContactCandidate out;
  out.valid = true;
  for (std::size_t f = 0; f < out.value.size(); ++f) out.value[f] = (1.0 - w) * a.value[f] + w * b.value[f];
  return out;
}
}  // namespace

ContactLookup BlendLookups(const ContactLookup& a, const ContactLookup& b, double w) {
  ContactLookup out;
  out.tread = BlendCandidates(a.tread, b.tread, w);
  out.flange = BlendCandidates(a.flange, b.flange, w);
  out.clamped = a.clamped || b.clamped;
  return out;
}

ContactLookup ContactTable::Lookup(WheelSide side, double dy_m, double dalpha_rad) const {
  Cache once;
  return Lookup(side, dy_m, dalpha_rad, &once);
}

ContactLookup ContactTable::Lookup(WheelSide side, double dy_m, double dalpha_rad, Cache* cache) const {
  const ContactTableSide& s = data_.side[static_cast<std::size_t>(side)];
  ContactLookup out;
  double tb = 0.0;
  Cache& c = *cache;
  const bool same_cell =
      c.side == static_cast<int>(side) && c.dalpha == dalpha_rad && dy_m >= c.dy_lo && dy_m < c.dy_hi;
  if (same_cell) {
    tb = (dy_m - c.dy_lo) / (c.dy_hi - c.dy_lo);  // as Cell computes it inside the grid
  } else {
    const std::size_t i = contact_detail::Cell(s.dy_m, dy_m, &tb, &out.clamped);
    c.clamped_dalpha = false;
    const std::size_t j = contact_detail::Cell(s.dalpha_rad, dalpha_rad, &c.ta, &c.clamped_dalpha);
    const std::size_t ny = s.dy_m.size();
    const std::size_t j1 = s.dalpha_rad.size() > 1 ? j + 1 : j;
    c.two_rows = j1 != j;
    c.entry[0] = Around(s.tread, ny, i, j, j1);
    c.entry[1] = Around(s.flange, ny, i, j, j1);
    c.side = static_cast<int>(side);
    c.dalpha = dalpha_rad;
    // kept for a dy in this cell (Cell's i and t for any dy in [g_i, g_i+1)
    // of a grid of at least two points, clamped or not)
    c.dy_lo = ny > 1 ? s.dy_m[i] : 0.0;
    c.dy_hi = ny > 1 ? s.dy_m[i + 1] : -1.0;
  }
  out.clamped = out.clamped || c.clamped_dalpha;
  out.tread = Blend(c.entry[0], c.two_rows, tb, c.ta, jump_limit_m_, jump_limit_m_);
  out.flange = Blend(c.entry[1], c.two_rows, tb, c.ta, jump_limit_m_, jump_limit_m_);
  return out;
}

double ContactTable::FlangeAngle(WheelSide side) const {
  const ContactTableSide& s = data_.side[static_cast<std::size_t>(side)];
  const std::size_t j = RowNearestZero(s);
  const std::size_t ny = s.dy_m.size();
  double steepest = 0.0;
  for (const ContactSlot* slot : {&s.tread, &s.flange})
    for (std::size_t i = 0; i < ny; ++i)
      if (slot->valid[j * ny + i] > 0.5) steepest = std::max(steepest, slot->field[kAngle][j * ny + i]);
  return steepest;
}

void ContactTable::CriticalPosition(WheelSide side, double* dy_m, double* height_m) const {
  const ContactTableSide& s = data_.side[static_cast<std::size_t>(side)];
  const std::size_t j = RowNearestZero(s);
  const std::size_t ny = s.dy_m.size();
  // the steepest contact angle at each offset of the row
  std::vector<double> angle(ny, -1e300);
  for (const ContactSlot* slot : {&s.tread, &s.flange})
    for (std::size_t i = 0; i < ny; ++i)
      if (slot->valid[j * ny + i] > 0.5) angle[i] = std::max(angle[i], slot->field[kAngle][j * ny + i]);
  // from the centred wheel (dy = SCR-SCW distance) toward the flange
  // (smaller dy): the first offset where the angle reaches the flange angle
  const double reach = FlangeAngle(side) - kCriticalAngleTolerance;
  std::size_t start = 0;
  while (start + 1 < ny && s.dy_m[start + 1] <= s.scr_scw_m) ++start;
  *dy_m = s.dy_m.front();
  for (std::size_t i = start + 1; i-- > 0;) {
    if (angle[i] < reach) continue;
    *dy_m = s.dy_m[i];
    if (i + 1 < ny && angle[i + 1] > -1e299 && angle[i + 1] < angle[i])
      *dy_m = s.dy_m[i + 1] + (reach - angle[i + 1]) / (angle[i] - angle[i + 1]) * (s.dy_m[i] - s.dy_m[i + 1]);
    break;
  }
  const ContactLookup at = Lookup(side, *dy_m, 0.0);
  *height_m = -1e300;
  for (const ContactCandidate* c : {&at.tread, &at.flange})
    if (c->valid) *height_m = std::max(*height_m, (*c)[kWheelHeight]);
}

bool ContactTable::CriticalOffset(WheelSide side, double dalpha_rad, double* dy_star_m) const {
  const ContactTableSide& s = data_.side[static_cast<std::size_t>(side)];
  double t = 0.0;
  bool clamped = false;
  const std::size_t j = contact_detail::Cell(s.dalpha_rad, dalpha_rad, &t, &clamped);
  const std::size_t j1 = s.dalpha_rad.size() > 1 ? j + 1 : j;
  if (s.has_two_point[j] < 0.5 || s.has_two_point[j1] < 0.5) return false;
  *dy_star_m = (1 - t) * s.dy_star_m[j] + t * s.dy_star_m[j1];
  return true;
}

}  // namespace flange::runtime
