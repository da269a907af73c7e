// Internal to the contact room: one wheel over its rail at a trial (or,
// on the inertial rail, the given) deflection, shared by the massless and
// the inertial rail's contact (wheel_rail_contact.cc,
// inertial_rail_contact.cc).
#pragma once
#include <array>
#include <limits>

#include "flange/runtime/contact/contact_table.h"
#include "flange/runtime/contact/kik_piotrowski.h"

namespace flange::runtime {

inline constexpr double kReferenceLoad = 1.0e4;  // N, for the Hertz constants (delta ~ N^(2/3) exactly)

namespace contact_detail {

struct RailState {
  // the rail's tables here: the profile before and, blended in with
  // `weight`, the one after (rail_tables.h), each at its own SCR-SCW
  // distance (the shifts of dy from the contact's table)
  const ContactTable* table = nullptr;
  const ContactTable* next = nullptr;
  double weight = 0.0, shift = 0.0, next_shift = 0.0;
  ContactLookup look;
  std::array<double, 2> cos_angle{}, sin_angle{};  // of look's contact angles (tread, flange)
  ContactTable::Cache cache, next_cache;           // the lookups' cells, for the next trial
  // where look was taken (the wheel's offset over the rail, its roll), so
  // that a trial at the same lateral deflection reuses it
  double look_dy = std::numeric_limits<double>::quiet_NaN(), look_dalpha = 0.0;
  double u = 0.0, dz = 0.0;                    // lateral (outward) and vertical (down) rail deflection, m
  std::array<double, 2> hertz{};               // K of N = K delta^(3/2), N/m^1.5 (0: no candidate)
  std::array<double, 2> patch_a{}, patch_b{};  // semi-axes at the reference load, m
  std::array<double, 2> normal{}, approach{};  // N, m
  double outward = 0.0;                        // the wheel's load on the rail toward its outside, N
  double pitch = 0.0;                          // rad: on a roller, the contact frame's turn about y
  // the Kik-Piotrowski patches of the candidates (NormalModel::kKikPiotrowski)
  bool kik_piotrowski = false;
  std::array<KikPiotrowskiPatch, 2> kp;
};

}  // namespace contact_detail

}  // namespace flange::runtime
