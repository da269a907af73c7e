// Rail profiles changing along the track (§1.2.1.1, §1.4.2.3.3): new to
// worn rails through a curve, a switch blade, a crossing nose. Each rail
// has stations s_i at which its profile is that of a prebuilt contact
// table (the same wheels and wheelset as the run's table, another rail);
// between two stations the wheel's contact geometry is the linear blend of
// the two tables' lookups, (1 - w) T_i + w T_i+1 with w = (s - s_i) /
// (s_i+1 - s_i), so the contact moves continuously as the profile changes;
// before the first station and after the last their tables hold.
//
// A rail-tables file (TOML, written by `flange contact-table --rail-at`):
//   [[left]]            # one per station of the left rail, s increasing
//   s = 0.0             # m along the track
//   table = "a.h5"      # relative to this file
//   [[right]]           # the same for the right rail
// Each table's side of that rail is used.
#pragma once
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "flange/runtime/contact/contact_table.h"

namespace flange::runtime {

class RailTables {
 public:
  struct Station {
    double s = 0;           // m
    std::size_t table = 0;  // into tables()
  };
  // a rail's profile at one place: the table before, the one after and its weight
  struct Here {
    const ContactTable* table = nullptr;
    const ContactTable* next = nullptr;
    double weight = 0;
  };
  RailTables() = default;
  // Throws InputError naming the file and the station.
  static RailTables Read(const std::filesystem::path& file, double jump_limit_m = kBlendAcrossJumps);
  bool empty() const { return tables_.empty(); }
  // side 0 left, 1 right; s in m
  Here At(int side, double s) const;
  // Why the tables do not fit `table` (empty: they do): other wheels,
  // another nominal rolling radius, running-circle distance or rail
  // inclination.
  std::string Mismatch(const ContactTable& table) const;
  const std::vector<Station>& stations(int side) const { return side_[static_cast<std::size_t>(side)]; }
  const ContactTable& table(std::size_t i) const { return *tables_[i]; }
  const std::filesystem::path& path(std::size_t i) const { return paths_[i]; }

 private:
  std::vector<std::shared_ptr<const ContactTable>> tables_;  // shared: a TrackInput copies cheaply
  std::vector<std::filesystem::path> paths_;
  std::array<std::vector<Station>, 2> side_;
};

}  // namespace flange::runtime
