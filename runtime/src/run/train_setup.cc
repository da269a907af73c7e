#include "flange/runtime/run/train_setup.h"

#include <algorithm>

#include "flange/formats/error.h"
#include "flange/runtime/run/train_model.h"

namespace flange::runtime {

// a train: each vehicle on its wheelsets' table (its profiles and centre heights)
VehicleModel BuildTrainModel(const Scenario& s, const WheelsetTables& tables) {
  if (!s.wheelset_tables.empty())
    throw InputError(
        s.file.string(), "contact.wheelset_tables",
        "a train's wheelsets run on their vehicles' tables (train.table): leave contact.wheelset_tables out");
  const std::vector<VehicleModel> vehicles = TrainVehicles(s);
  std::size_t wheelset = 0;
  for (std::size_t k = 0; k < vehicles.size(); ++k) {
    VehicleModel v = vehicles[k];
    if (!s.wheel_profile.empty()) v.wheel_profile = s.wheel_profile;
    if (!s.rail_profile.empty()) v.rail_profile = s.rail_profile;
    const std::filesystem::path& path = s.train[k].table.empty() ? s.table : s.train[k].table;
    if (const std::string why = TableMismatch(v, tables.Of(wheelset)); !why.empty())
      throw InputError(path.string(), "", "train vehicle '" + s.train[k].name + "': " + why);
    wheelset += v.Wheelsets().size();
  }
  VehicleModel train = ComposeTrain(s, vehicles);
  if (const std::string why = tables.Mismatch(train); !why.empty())
    throw InputError(s.file.string(), "train.table", why);
  return train;
}

// a train's vehicles started at their own speeds: each body's x rate and
// each wheelset's spin beyond v / r0 by the vehicle's speed less run.speed
void SetTrainSpeeds(const Scenario& s, const VehicleDynamics& v, std::vector<double>* x) {
  const VehicleModel& m = v.model();
  const std::vector<int> ws = m.Wheelsets();
  for (std::size_t k = 0; k < s.train.size(); ++k) {
    if (!s.train[k].speed) continue;
    if (s.rest())
      throw InputError(s.file.string(), "train.speed", "a run at rest starts every vehicle at v = 0: leave speed out");
    const double dv = *s.train[k].speed - s.speed;
    const TrainMember& member = m.members[k];
    for (int i = member.first_body; i < member.first_body + member.bodies; ++i) {
      const std::size_t body = static_cast<std::size_t>(i);
      (*x)[StateLayout::Index(body, Coordinate::kX, true)] += dv;
      if (m.bodies[body].wheelset)
        (*x)[StateLayout::Index(body, Coordinate::kPitch, true)] +=
            dv / v.contact(static_cast<std::size_t>(std::find(ws.begin(), ws.end(), i) - ws.begin())).r0();
    }
  }
}

}  // namespace flange::runtime
