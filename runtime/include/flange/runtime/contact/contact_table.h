// Run-time lookup in a prebuilt contact table (§1.3.1.1.2): bilinear
// interpolation over (dy, dalpha), never a search. Immutable once loaded.
//
// Where neighbouring grid entries of a candidate differ on the rail by more
// than the jump limit (a contact jump inside a cell), the nearest entry is
// used instead of a blend (the manual's "contact jump limit", §1.4.2.7.3).
#pragma once
#include <array>
#include <filesystem>

#include "flange/formats/contact_table_file.h"

namespace flange::runtime {

enum class WheelSide { kLeft = 0, kRight = 1 };

// One interpolated contact candidate; fields as in ContactFields() (SI).
struct ContactCandidate {
  std::array<double, kContactFieldCount> value{};
  bool valid = false;
  double operator[](ContactField f) const { return value[static_cast<std::size_t>(f)]; }
};

struct ContactLookup {
  ContactCandidate tread;   // running-surface candidate
  ContactCandidate flange;  // flange candidate
  bool clamped = false;     // (dy, dalpha) lay outside the grid and was clamped to it
};

// Entries further apart on the rail than the jump limit are not blended
// (the nearer one is taken). The default blends across every jump: over a
// laterally compliant rail the equilibrium can sit on a jump, where an
// unblended lookup would switch between its branches.
inline constexpr double kBlendAcrossJumps = 1.0;  // m

// How close to the flange angle the contact angle must come for the
// critical position (rad): the tabulated flank's scatter, 0.25 degrees.
inline constexpr double kCriticalAngleTolerance = 0.25 * 3.14159265358979323846 / 180.0;

class ContactTable;

// (1 - w) a + w b, field by field, for each candidate valid in both; a
// candidate valid in one only is taken from it
ContactLookup BlendLookups(const ContactLookup& a, const ContactLookup& b, double w);

class ContactTable {
 public:
  explicit ContactTable(ContactTableData data, double jump_limit_m = kBlendAcrossJumps);
  static ContactTable Load(const std::filesystem::path& path, double jump_limit_m = kBlendAcrossJumps) {
    return ContactTable(ReadContactTable(path), jump_limit_m);
  }

  // dy in m (SCR0 offset of the wheel over the rail), dalpha in rad.
  ContactLookup Lookup(WheelSide side, double dy_m, double dalpha_rad) const;

  // The table entries around the last lookup's cell, kept by the caller: a
  // lookup at the same side and dalpha whose dy falls inside the same cell
  // of the grid (the rail's trial deflections of one wheel) blends them
  // again without finding and gathering them, with the same arithmetic and
  // so the same values as Lookup without it.
  struct Cache {
    int side = -1;
    double dalpha = 0.0, ta = 0.0;
    bool clamped_dalpha = false, two_rows = false;
    double dy_lo = 0.0, dy_hi = -1.0;  // the cell [dy_lo, dy_hi), inside the grid
    // [candidate: 0 tread, 1 flange][(row j, i), (j, i + 1), (j + 1, i), (j + 1, i + 1)]
    std::array<std::array<ContactCandidate, 4>, 2> entry{};
  };
  ContactLookup Lookup(WheelSide side, double dy_m, double dalpha_rad, Cache* cache) const;

  // The flange angle delta0 of a side: the steepest contact angle of any
  // valid entry in the row nearest dalpha = 0 (rad).
  double FlangeAngle(WheelSide side) const;

  // Critical offset of two-point contact at dalpha (linear in dalpha); false
  // when this side has no two-point contact there.
  bool CriticalOffset(WheelSide side, double dalpha_rad, double* dy_star_m) const;

  // The critical position of a side at dalpha = 0 (Figure 1.233, the
  // position where the wheel "starts to climb"): moving the wheel from
  // centred toward its flange, the first offset at which its steepest
  // contact reaches the flange angle (within kCriticalAngleTolerance,
  // linear between the table's offsets); and the wheel's height over the
  // rail there (m). For every pair of profiles the flange contact at the
  // flange angle, not an earlier jump of the contact onto the gauge corner
  // (S1002/60E1 at 1:40 jumps at about 18 degrees).
  void CriticalPosition(WheelSide side, double* dy_m, double* height_m) const;

  const ContactTableData& data() const { return data_; }

 private:
  ContactTableData data_;
  double jump_limit_m_;
};

}  // namespace flange::runtime
