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
  model_ = runtime::BuildVehicleModel(s_, *tables_);
  // the track's coverage for a run of `length` metres
  runtime::Scenario cover = s_;
  cover.speed = std::max(length, 1.0);
  cover.duration = 1.0;
  track_ = runtime::LoadTrack(cover, model_);
}

runtime::RunConditions StabilityCase::Conditions(double speed, runtime::SpeedMode mode) const {
  runtime::Scenario s = s_;
  s.speed = speed;
  s.speed_mode = mode;
  return runtime::BuildRunConditions(s, model_, *tables_);
}

std::unique_ptr<runtime::VehicleDynamics> StabilityCase::Dynamics(runtime::RunConditions conditions,
                                                                  runtime::RailIrregularities irregularities) const {
  runtime::TrackInput track = track_;
  track.irregularities = std::move(irregularities);
  try {
    return std::make_unique<runtime::VehicleDynamics>(model_, std::move(conditions), tables_->For(model_),
                                                      std::move(track));
  } catch (const std::invalid_argument& e) {
    throw InputError(s_.file.string(), "", e.what());
  }
}

}  // namespace flange::stability
