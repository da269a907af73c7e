// Shared set-ups for the contact-geometry tests.
#pragma once
#include <cmath>
#include <memory>

#include "flange/contact/setup.h"
#include "flange/contact/table.h"
#include "flange/profiles/standard.h"

namespace flange::contact::testing {

inline std::shared_ptr<const Profile> Standard(const char* name) {
  return std::make_shared<Profile>(MakeStandardProfile(name));
}

// A cylinder (z = 0) from y = -half_width to half_width mm, every 0.5 mm.
inline std::shared_ptr<const Profile> Cylinder(int half_width_mm = 60) {
  ProfileData d;
  d.name = "cylinder";
  d.kind = ProfileKind::kWheel;
  for (int i = -2 * half_width_mm; i <= 2 * half_width_mm; ++i) {
    d.y_mm.push_back(0.5 * i);
    d.z_mm.push_back(0.0);
  }
  return std::make_shared<Profile>(d);
}

// Same wheel and rail on both sides, gauge 1435, back-to-back 1360.
inline WheelsetSetup Symmetric(std::shared_ptr<const Profile> wheel, std::shared_ptr<const Profile> rail,
                               double inclination) {
  return SymmetricSetup(std::move(wheel), std::move(rail), inclination);
}

// Standard profiles by name, e.g. Pair("s1002", "60e1", atan(1/40)).
inline WheelsetSetup Pair(const char* wheel, const char* rail, double inclination) {
  return Symmetric(Standard(wheel), Standard(rail), inclination);
}

// The runtime tests' table: S1002 on 60E1 at 1:40, the default dy grid,
// 11 roll steps over +-0.01 rad.
inline ContactTableData S1002On60E1Table() {
  TableGrid g;
  g.dalpha_count = 11;
  g.dalpha_max_rad = 0.01;
  return BuildContactTable(Pair("s1002", "60e1", std::atan(1.0 / 40.0)), {}, g);
}

}  // namespace flange::contact::testing
