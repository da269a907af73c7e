// The contact tables a run's wheelsets roll on: the scenario's
// `contact.table` and the wheelsets' own (`contact.wheelset_tables`, worn
// and new wheels in one vehicle, a fleet of measured wheels), each file
// read once. All of them are for the same rails: a wheelset's own table may
// have other wheels (and another nominal rolling radius r0, up to
// kMaxRadiusChange from the wheelset's centre height) but the rails of the
// scenario's table.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "flange/runtime/contact/contact_table.h"
#include "flange/runtime/run/scenario.h"
#include "flange/runtime/vehicle/vehicle_model.h"

namespace flange::runtime {

class WheelsetTables {
 public:
  // how far (m) a wheelset's own table's r0 may lie from its centre height:
  // a new wheel of 920 mm worn to its last turning, 840 mm
  static constexpr double kMaxRadiusChange = 0.05;
  // Reads s.table and every distinct file of s.wheelset_tables. Throws
  // InputError naming the file.
  explicit WheelsetTables(const Scenario& s);
  // wheelset k's (from the front, from 0) table: its own, else the scenario's
  const ContactTable& Of(std::size_t k) const { return *tables_[Index(k)]; }
  const std::filesystem::path& PathOf(std::size_t k) const { return paths_[Index(k)]; }
  bool Own(std::size_t k) const { return Index(k) != 0; }
  // the scenario's table
  const ContactTable& common() const { return *tables_.front(); }
  // one per wheelset of `model`, for VehicleDynamics (they live as long as this)
  std::vector<const ContactTable*> For(const VehicleModel& model) const;
  // Why the tables do not fit model (empty: they do): more tables listed
  // than wheelsets, an own table for other rails than the scenario's, or an
  // r0 further than kMaxRadiusChange from its wheelset's centre height.
  std::string Mismatch(const VehicleModel& model) const;

 private:
  std::size_t Index(std::size_t k) const { return k < index_.size() ? index_[k] : 0; }
  std::vector<std::unique_ptr<ContactTable>> tables_;  // [0]: the scenario's; on the heap, so a move keeps them
  std::vector<std::filesystem::path> paths_;           // per entry of tables_
  std::vector<std::size_t> index_;                     // per listed wheelset: its entry in tables_
};

}  // namespace flange::runtime
