#include "flange/runtime/track/rail_friction.h"

#include <string>
#include <vector>

#include "flange/formats/column_file.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"

namespace flange::runtime {

double RailFriction::Running(int rail, double s, double t) const {
  return running[rail == 0 ? 0 : 1].At(axis == kDistance ? s : t);
}

double RailFriction::Side(int rail, double s, double t) const {
  return side[rail == 0 ? 0 : 1].At(axis == kDistance ? s : t);
}

RailFriction FrictionOfTrack(const TrackFileData& t) {
  RailFriction f;
  auto curve = [&](const std::vector<double>& y) { return Curve{t.s, y, true}; };
  f.running = {curve(t.friction_left_running), curve(t.friction_right_running)};
  f.side = {curve(t.friction_left_flange), curve(t.friction_right_flange)};
  f.angle_from = curve(t.friction_angle_from);
  f.angle_to = curve(t.friction_angle_to);
  return f;
}

namespace {
constexpr double kMaxFriction = 2.0;  // the scenario's contact.friction range, far above any wheel on rail
}  // namespace

RailFriction ReadRailFrictionFile(const std::filesystem::path& file, RailFriction::Axis axis) {
  const std::vector<std::vector<double>> c = ReadColumnFile(file, 5);
  RailFriction f;
  f.axis = axis;
  std::array<Curve*, 4> out{&f.running[0], &f.running[1], &f.side[0], &f.side[1]};
  for (std::size_t k = 0; k < 4; ++k) {
    out[k]->x = c[0];
    out[k]->y = c[k + 1];
    out[k]->hold = true;
    for (std::size_t i = 0; i < c[0].size(); ++i)
      if (!(c[k + 1][i] >= 0.0 && c[k + 1][i] <= kMaxFriction))
        throw InputError(file.string(), "row " + std::to_string(i + 1),
                         "friction coefficients must be in [0, " + FormatNumber(kMaxFriction) + "], got " +
                             FormatNumber(c[k + 1][i]));
  }
  return f;
}

}  // namespace flange::runtime
