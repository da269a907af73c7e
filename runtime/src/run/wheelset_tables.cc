#include "flange/runtime/run/wheelset_tables.h"

#include <algorithm>
#include <cmath>

#include "flange/formats/text_fields.h"
#include "flange/runtime/run/train_model.h"

namespace flange::runtime {

WheelsetTables::WheelsetTables(const Scenario& s) {
  tables_.push_back(std::make_unique<ContactTable>(ContactTable::Load(s.table, s.jump_limit)));
  paths_.push_back(s.table);
  // a train's wheelsets: each its vehicle's table
  const std::vector<std::filesystem::path> own =
      s.vehicle == VehicleKind::kTrain ? TrainWheelsetTables(s) : s.wheelset_tables;
  for (const std::filesystem::path& p : own) {
    if (p.empty()) {
      index_.push_back(0);
      continue;
    }
    const auto known = std::find(paths_.begin(), paths_.end(), p);
    if (known != paths_.end()) {
      index_.push_back(static_cast<std::size_t>(known - paths_.begin()));
      continue;
    }
    tables_.push_back(std::make_unique<ContactTable>(ContactTable::Load(p, s.jump_limit)));
    paths_.push_back(p);
    index_.push_back(tables_.size() - 1);
  }
}

std::vector<const ContactTable*> WheelsetTables::For(const VehicleModel& model) const {
  std::vector<const ContactTable*> out;
  for (std::size_t k = 0; k < model.Wheelsets().size(); ++k) out.push_back(&Of(k));
  return out;
}

std::string WheelsetTables::Mismatch(const VehicleModel& model) const {
  const std::vector<int> ws = model.Wheelsets();
  if (index_.size() > ws.size())
    return "contact.wheelset_tables lists " + std::to_string(index_.size()) + " tables but vehicle '" + model.name +
           "' has " + std::to_string(ws.size()) + " wheelsets";
  const ContactTableData& common = tables_.front()->data();
  for (std::size_t k = 0; k < index_.size(); ++k) {
    if (!Own(k)) continue;
    const ContactTableData& d = Of(k).data();
    const std::string which = "the table of wheelset " + std::to_string(k + 1) + " (" + PathOf(k).string() + ")";
    for (std::size_t side = 0; side < 2; ++side)
      if (ToLower(d.side[side].rail.name) != ToLower(common.side[side].rail.name))
        return which + " is for the " + (side == 0 ? "left" : "right") + " rail '" + d.side[side].rail.name +
               "' but the run's rails are '" + common.side[side].rail.name + "' (contact.table)";
    const double z = model.bodies[static_cast<std::size_t>(ws[k])].position.z();
    if (!(std::abs(z - d.r0_m) <= kMaxRadiusChange))
      return which + " has r0 = " + FormatNumber(d.r0_m, 4) +
             " m but the wheelset's centre is at z = " + FormatNumber(z, 4) + " m (at most " +
             FormatNumber(kMaxRadiusChange, 3) + " m apart)";
  }
  return "";
}

}  // namespace flange::runtime
