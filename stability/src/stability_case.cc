#include "flange/stability/stability_case.h"

#include <stdexcept>

#include "flange/formats/error.h"

namespace flange::stability {

StabilityCase::StabilityCase(runtime::Scenario s, double length) : s_(std::move(s)) {
  s_.irregularity_file.clear();
  s_.initial_state.clear();
  s_.save_state.clear();
  s_.initial_lateral = 0.0;
  s_.profile.reset();
  if (s_.speed_mode != runtime::SpeedMode::kController) s_.speed_mode = runtime::SpeedMode::kNeutral;
  tables_ = std::make_unique<runtime::WheelsetTables>(s_);
  // the track's coverage for a run of `length` metres
  runtime::Scenario cover = s_;
  cover.speed = std::max(length, 1.0);
  cover.duration = 1.0;
  track_ = runtime::LoadTrack(cover, runtime::BuildVehicleModel(cover, *tables_));
}

runtime::VehicleModel StabilityCase::Model(double speed, runtime::SpeedMode mode) const {
  runtime::Scenario s = s_;
  s.speed = speed;
  s.speed_mode = mode;
  return runtime::BuildVehicleModel(s, *tables_);
}

std::unique_ptr<runtime::VehicleDynamics> StabilityCase::Dynamics(const runtime::VehicleModel& model,
                                                                  runtime::RailIrregularities irregularities,
                                                                  std::optional<runtime::SpeedProfile> profile) const {
  runtime::TrackInput track = track_;
  track.irregularities = std::move(irregularities);
  try {
    return std::make_unique<runtime::VehicleDynamics>(model, tables_->For(model), std::move(track), std::move(profile));
  } catch (const std::invalid_argument& e) {
    throw InputError(s_.file.string(), "", e.what());
  }
}

}  // namespace flange::stability
