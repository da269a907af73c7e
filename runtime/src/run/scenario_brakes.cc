// [brakes] (§1.1.7.3) and [traction] (§1.1.7.1) of a scenario: the
// manual's braking_force (total, N) or its history, how the brakes act;
// the tractive effort characteristics by throttle position and the
// throttle's schedule; on which wheelsets each acts.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "flange/formats/column_file.h"
#include "flange/formats/text_fields.h"
#include "flange/runtime/common/curve.h"
#include "flange/runtime/vehicle/brakes.h"
#include "scenario_sections.h"

namespace flange::runtime::scenario_file {

namespace {
// a braking force beyond a train's (a few MN) is a typing error
constexpr double kMaxBrakingForce = 1e7;  // N
}  // namespace

void ReadBrakesSection(Table t, const ScenarioPaths& paths, Scenario* s) {
  if (!t.present()) return;
  BrakesInput& b = s->brakes;
  b.present = true;
  b.type = t.Choice("type", b.type, {"disc", "bilateral", "block-front", "block-rear"});
  const std::filesystem::path file = paths.Input(t, "braking_force_file");
  if (!file.empty()) {
    if (t.Has("braking_force")) t.Fail("braking_force", "brakes: give braking_force or braking_force_file, not both");
    const std::vector<std::vector<double>> cols = ReadColumnFile(file, 2, 1);
    for (std::size_t i = 0; i < cols[1].size(); ++i)
      if (!(cols[1][i] >= 0.0 && cols[1][i] <= kMaxBrakingForce))
        t.Fail("braking_force_file", file.string() + ": row " + std::to_string(i + 1) +
                                         ": a braking force must lie in [0, 1e7] N, got " + FormatNumber(cols[1][i]));
    Curve c{cols[0], cols[1], true};
    if (std::string why; !c.IsValid(&why)) t.Fail("braking_force_file", file.string() + ": " + why);
    b.history = {cols[0], cols[1]};
  } else {
    b.force = t.NumberIn("braking_force", 0.0, 0.0, kMaxBrakingForce);
  }
  // a block's friction coefficient: from a wet composition block's to beyond cast iron's
  b.block_friction = t.NumberIn("block_friction", b.block_friction, 0.01, 1.0);
  b.rest_rate = t.NumberIn("rest_rate", b.rest_rate, 1e-4, 10.0);
  b.wheelsets = t.Strings("wheelsets");
  b.frames = t.Strings("frames");
  if (!b.frames.empty() && b.frames.size() != b.wheelsets.size())
    t.Fail("frames", "brakes.frames names one body per entry of brakes.wheelsets");
  t.Done();
}

namespace {

// a drive's characteristics, throttle and scale factors (§1.1.7.1)
void ReadCharacteristics(Table& t, const ScenarioPaths& paths, TractionInput* out) {
  TractionInput& in = *out;
  const int n = static_cast<int>(t.Integer("n_throttle_positions", 1, 1, 64));
  if (!t.Has("characteristics_file"))
    t.Fail("",
           "traction.characteristics_file is required: speed, then one tractive effort column (N) per "
           "throttle position");
  const std::filesystem::path file = paths.Input(t, "characteristics_file");
  in.columns = ReadColumnFile(file, 1 + static_cast<std::size_t>(n), 2);
  const double unit = t.Choice("speed_units", "km/h", {"km/h", "m/s"}) == "km/h" ? 1.0 / 3.6 : 1.0;
  for (double& v : in.columns[0]) v *= unit;
  for (std::size_t k = 1; k < in.columns.size(); ++k)
    for (std::size_t i = 0; i < in.columns[k].size(); ++i)
      if (!(in.columns[k][i] >= 0.0 && in.columns[k][i] <= kMaxBrakingForce))
        t.Fail("characteristics_file", file.string() + ": row " + std::to_string(i + 1) +
                                           ": a tractive effort must lie in [0, 1e7] N, got " +
                                           FormatNumber(in.columns[k][i]));
  const std::filesystem::path schedule = paths.Input(t, "throttle_file");
  if (!schedule.empty()) {
    if (t.Has("throttle")) t.Fail("throttle", "traction: give throttle or throttle_file, not both");
    const std::vector<std::vector<double>> rows = ReadColumnFile(schedule, 2, 1);
    in.throttle_times = rows[0];
    for (std::size_t i = 0; i < rows[1].size(); ++i) {
      const double p = rows[1][i];
      if (!(p == std::floor(p) && p >= 0.0 && p <= n))
        t.Fail("throttle_file", schedule.string() + ": row " + std::to_string(i + 1) +
                                    ": a throttle position is an integer 0 (off) to " + std::to_string(n) + ", got " +
                                    FormatNumber(p));
      in.throttle_positions.push_back(static_cast<int>(p));
    }
  } else {
    in.throttle_positions = {static_cast<int>(t.Integer("throttle", n, 0, n))};
  }
  in.speed_scale = t.NumberIn("speed_scale", 1.0, 1e-3, 1e3);
  in.force_scale = t.NumberIn("force_scale", 1.0, 0.0, 1e3);
}

}  // namespace

void ReadTractionSection(Table t, const ScenarioPaths& paths, Scenario* s) {
  if (!t.present()) return;
  TractionInput& in = s->traction;
  in.present = true;
  in.pi_control = t.Choice("control", "characteristics", {"characteristics", "pi"}) == "pi";
  if (in.pi_control) {
    // §1.5.2's speed control: torques up to a large locomotive's per axle
    in.throttle_times.clear();  // no throttle: position 0 in the results
    in.gain = t.NumberIn("gain", 0.0, 0.0, 1e9);
    in.integral_gain = t.NumberIn("integral_gain", 0.0, 0.0, 1e9);
    if (t.Has("start_torque")) in.start_torque = t.NumberIn("start_torque", 0.0, -1e7, 1e7);
    for (const char* key : {"characteristics_file", "throttle", "throttle_file", "direction", "speed_of"})
      if (t.Has(key))
        t.Fail(key, std::string("traction.control = \"pi\" sets the torques from the speed error itself: no ") + key);
  } else {
    for (const char* key : {"gain", "integral_gain", "start_torque"})
      if (t.Has(key)) t.Fail(key, std::string("traction.") + key + " belongs to traction.control = \"pi\"");
    ReadCharacteristics(t, paths, &in);
  }
  in.direction = t.Choice("direction", "forward", {"forward", "backward"}) == "forward" ? 1.0 : -1.0;
  in.of_wheel_speed = t.Choice("speed_of", "wheel", {"wheel", "vehicle"}) == "wheel";
  in.wheelsets = t.Strings("wheelsets");
  in.frames = t.Strings("frames");
  if (!in.frames.empty() && in.frames.size() != in.wheelsets.size())
    t.Fail("frames", "traction.frames names one body per entry of traction.wheelsets");
  t.Done();
}

}  // namespace flange::runtime::scenario_file
