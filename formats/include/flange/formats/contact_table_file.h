// Contact-table HDF5 layout ("contact-table", version 1): the prebuilt
// wheel-rail contact points that the runtime interpolates (§1.3.1.1.2).
//
//   /                      attrs r0_m, running_circles_m, eta_y_m, eta_n, created_by;
//                          roller_radius_m when built for a roller rig (the
//                          rollers' radius at the rail profile's origin, m)
//   /<side>/dy             [n_dy] m      wheel offset over the rail (SCR0, toward the track inside)
//   /<side>/dalpha         [n_da] rad    wheel roll relative to the rail (lifts the flange side)
//   /<side>/dy_star        [n_da] m      critical offset of two-point contact per dalpha
//   /<side>/has_two_point  [n_da] 1      1 where the pair reaches two-point contact
//   /<side>/<slot>/<field> [n_da, n_dy]  slot "tread" (running surface) and "flange"
//   /<side>/<slot>/valid   [n_da, n_dy]  1 where the candidate exists; elsewhere the
//                                        fields repeat the nearest valid entry
//   /<side>/wheel_profile  [n, 2] mm     the profiles the table was built from
//   /<side>/rail_profile   [n, 2] mm
//   <side> attrs inclination_rad, scr_scw_m, wheel_name, rail_name
//   /<side>/multipoint/...  optional (`flange contact-table --multipoint`), the
//                          potential contact points of §1.3.2 at each grid entry:
//     s                    [n_s] m      offsets along each point's tangent (toward +y at angle 0)
//     count                [n_da, n_dy] 1  points at the entry (<= the group's attr points)
//     <field>              [n_da, n_dy, points]  ContactFields() of each point,
//                                        numbered from the field side; unused slots
//                                        repeat the entry's last point
//     separation           [n_da, n_dy, points, n_s] m  the undeformed profiles'
//                                        separation along the point's normal at the
//                                        offsets s, with the wheel at the point's own
//                                        touching height; kMultipointFar beyond
//                                        where a profile turns away or ends
// Side is "left" or "right". Every dataset has `units` and `description`.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "flange/formats/profile_file.h"

namespace flange {

inline constexpr const char* kContactTableKind = "contact-table";
inline constexpr int kContactTableVersion = 1;

enum ContactField : int {
  kYRail = 0,         // contact point on the rail, SCR y (m)
  kZRail,             // SCR z (m)
  kYWheel,            // contact point on the wheel, SCW y (m)
  kZWheel,            // SCW z (m)
  kAngle,             // contact angle in SCR0 (rad)
  kRollingRadius,     // r0 - z_wheel (m)
  kCurvatureWheel,    // lateral curvature of the wheel, convex > 0 (1/m)
  kCurvatureRail,     // lateral curvature of the rail, convex > 0 (1/m)
  kCurvatureRolling,  // wheel curvature along the rolling direction, cos(angle) / r (1/m)
  kWheelHeight,       // height of the wheel origin over SCR0 at which this point touches (m)
  kGap,               // vertical gap to the lowest point at the same position (m), >= 0
  kOverswing,         // flange overswing per unit yaw angle, r tan(angle) (m/rad), §1.3.1.1.2
  kContactFieldCount
};

// A roller of radius `radius` (m) at the rail profile's origin: its radius
// at a contact candidate, R plus the candidate's height over that origin
// (its wheel origin's height, kWheelHeight, plus its SCW z, kZWheel).
inline double RollerRadiusAt(double radius, double wheel_height, double z_wheel) {
  return radius + wheel_height + z_wheel;
}

struct ContactFieldInfo {
  const char* name;
  const char* units;
  const char* description;
};
const std::array<ContactFieldInfo, kContactFieldCount>& ContactFields();

struct ContactSlot {
  std::array<std::vector<double>, kContactFieldCount> field;  // each [n_da x n_dy], dalpha major
  std::vector<double> valid;                                  // [n_da x n_dy], 0 / 1
};

// The separation written where a profile turns away from a point's
// tangent or ends (m): beyond any approach.
inline constexpr double kMultipointFar = 0.01;
// At most this many points per entry and offsets per separation.
inline constexpr int kMultipointMaxPoints = 8;
inline constexpr int kMultipointMaxOffsets = 257;

struct ContactMultipoint {
  int points = 0;                                             // points per entry; 0: the table has none
  std::vector<double> s_m;                                    // [n_s], increasing
  std::vector<double> count;                                  // [n_da x n_dy]
  std::array<std::vector<double>, kContactFieldCount> field;  // each [n_da x n_dy x points]
  std::vector<double> separation;                             // [n_da x n_dy x points x n_s]
};

struct ContactTableSide {
  std::vector<double> dy_m;        // [n_dy], increasing
  std::vector<double> dalpha_rad;  // [n_da], increasing
  ContactSlot tread;
  ContactSlot flange;
  std::vector<double> dy_star_m;      // [n_da]
  std::vector<double> has_two_point;  // [n_da]
  double inclination_rad = 0;
  double scr_scw_m = 0;
  ProfileData wheel;  // mm
  ProfileData rail;   // mm
  ContactMultipoint multipoint;
};

struct ContactTableData {
  double r0_m = 0;
  double running_circles_m = 0;
  double eta_y_m = 0;
  double eta_n = 0;
  // > 0: the "rails" are rollers of this radius at the rail profile's
  // origin (m), and kCurvatureRolling holds the roller's curvature too
  double roller_radius_m = 0;
  std::string created_by;
  std::array<ContactTableSide, 2> side;  // left, right
};

void WriteContactTable(const std::filesystem::path& path, const ContactTableData& table);
// Throws InputError naming the file and dataset on any missing dataset,
// wrong shape, non-finite value or non-increasing grid.
ContactTableData ReadContactTable(const std::filesystem::path& path);

}  // namespace flange
