// Multi-point contact of one wheel over its rail (§1.3.2), from a contact
// table with multi-point data (`flange contact-table --multipoint`): the
// potential contact points at the wheel's offset and roll, and at the
// wheel's height the Kik-Piotrowski patch of each point that the
// profiles' interpenetration reaches (kik_piotrowski.h).
//
// Lookup: bilinear in (dy, dalpha) over the four table entries around the
// wheel, point by point: the heaviest entry's points, each with its match
// in the others (the nearest on the rail within the jump limit); an entry
// without a match leaves that point's blend (a point appearing at the
// gap limit, or jumping), and the others take its weight.
//
// Normal problem: a point touches at its tabulated wheel height; the
// wheel lower by d (m) approaches it by d cos(angle) along its normal,
// which the patch of its separation curve (the offsets s, the point at
// s = 0) takes, over its own stretch of the curve, between the ridges
// (the largest separation) toward its neighbours. The patches are the
// virtual interpenetration's, as the method finds them: where the deeper
// of two neighbours' k_delta delta passes the ridge between them, their
// patches join into one, which the deeper point's patch covers; until
// then each point's patch is its own (the method's patches do not act on
// each other). At the joining the force steps: the joined patch's
// displacement condition takes the whole area.
// Small angles of the wheel over the rail, as in the table; SI.
#pragma once
#include <array>
#include <span>

#include "flange/runtime/contact/contact_table.h"
#include "flange/runtime/contact/kik_piotrowski.h"

namespace flange::runtime {

struct MultipointCandidate {
  std::array<double, kContactFieldCount> value{};
  // h at the table's offsets (m); only the table's n_s set (left
  // uninitialised by construction: a lookup fills what it uses)
  std::array<double, kMultipointMaxOffsets> separation;
  double operator[](ContactField f) const { return value[static_cast<std::size_t>(f)]; }
};

struct MultipointLookup {
  int count = 0;              // the potential points, from the field side
  bool blended = false;       // every point matched in every entry around
  bool clamped = false;       // (dy, dalpha) lay outside the grid
  std::span<const double> s;  // the table's offsets (m)
  std::array<MultipointCandidate, kMultipointMaxPoints> point;
};

// false when the table holds no multi-point data for the side.
bool LookupMultipoint(const ContactTable& table, WheelSide side, double dy_m, double dalpha_rad, MultipointLookup* out,
                      double jump_limit_m = 2.0e-3);

struct MultipointPatch {
  int point = -1;           // the lookup's point
  double approach = 0;      // along its normal (m)
  double normal_force = 0;  // N along the normal
  double angle = 0;         // contact angle (rad)
  KikPiotrowskiPatch patch;
};

// The patches at the wheel height `height` (the table's wheel-height
// frame, m), the touching points' in field-side order; returns how many.
// No allocation.
int MultipointNormal(const MultipointLookup& lookup, double height, const Material& material,
                     const KikPiotrowskiOptions& options, std::span<MultipointPatch> out);

}  // namespace flange::runtime
