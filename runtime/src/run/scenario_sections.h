// The scenario file's reading shared by its sections (scenario_file.cc,
// scenario_contact.cc): the physical bounds and the paths' resolution.
// Internal to the runtime.
#pragma once
#include <filesystem>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "flange/formats/toml_input.h"
#include "flange/runtime/run/scenario.h"

namespace flange::runtime::scenario_file {

using toml_input::Table;
inline constexpr double kDeg = std::numbers::pi / 180.0;

// Physical bounds that keep a run finite: beyond them a value is a typing
// error (a speed of 1e9 m/s, an output step of 1e-300 s), not a study.
inline constexpr double kMaxSpeed = 200.0;        // m/s (720 km/h)
inline constexpr double kLikelyKmhSpeed = 100.0;  // m/s: a run.speed above it gets a warning
inline constexpr double kMaxDuration = 1e6;       // s
inline constexpr double kMinStep = 1e-6;          // s, output and largest solver step
inline constexpr double kMaxOutputs = 1e8;        // output steps per run
inline constexpr double kMaxLength = 1e6;         // m, inline curve parts
inline constexpr double kMaxStiffness = 1e12;     // N/m, N s/m
inline constexpr double kMinSpeed = 1e-3;         // m/s: a moving run's slowest (0 is at rest)
// the surface fatigue index's shear yield stress k (Pa): from a soft
// steel's to beyond any rail steel's (about 3e8)
inline constexpr double kMinShearYield = 1e7, kMaxShearYield = 1e10;

// Resolves the scenario's paths: relative to the scenario's folder, or to
// the working directory when the key came from the command line.
struct ScenarioPaths {
  std::filesystem::path folder;
  std::set<std::string> from_command_line;
  // the file named by key (empty: none given); must exist
  std::filesystem::path Input(Table& t, const std::string& key) const {
    const std::string name = t.String(key, "");
    if (name.empty()) {
      if (t.Has(key)) t.Fail(key, "empty " + t.Name(key));
      return {};
    }
    const std::filesystem::path p = Resolve(t.Name(key), name);
    if (!std::filesystem::exists(p)) t.Fail(key, t.Name(key) + ": no such file: " + p.string());
    return p;
  }
  // an output file named by key (empty: none)
  std::filesystem::path Output(Table& t, const std::string& key) const {
    const std::string name = t.String(key, "");
    if (name.empty()) return {};
    return Resolve(t.Name(key), name);
  }
  std::filesystem::path Resolve(const std::string& full_key, const std::string& name) const {
    const std::filesystem::path fp(name);
    return fp.is_relative() && !from_command_line.count(full_key) ? folder / fp : fp;
  }
};

// [brakes]: the braking force and how the brakes act (scenario_brakes.cc)
void ReadBrakesSection(Table t, const ScenarioPaths& paths, Scenario* s);
// [traction]: the drives' characteristics and the throttle (scenario_brakes.cc)
void ReadTractionSection(Table t, const ScenarioPaths& paths, Scenario* s);

// [initial]: the fixation list and initial values (scenario_initial.cc)
void ReadInitialSection(Table t, Scenario* s);

// [rail_motion]: rails moved by expressions or a point file (scenario_rail_motion.cc)
void ReadRailMotionSection(Table t, const ScenarioPaths& paths, Scenario* s);

// [[train]] and [[coupling]]: a train's vehicles from the front and their
// couplings; sets s->vehicle to kTrain when there are vehicles (scenario_train.cc)
void ReadTrainSections(std::vector<Table> vehicles, std::vector<Table> couplings, const ScenarioPaths& paths,
                       Scenario* s);

// [track_stiffness]: stiffness and damping as expressions of s (scenario_rail_motion.cc)
void ReadTrackStiffnessSection(Table t, Scenario* s);

// [contact]: the table(s), the creep model, friction and the rails' constants
void ReadContactSection(Table c, const ScenarioPaths& paths, Scenario* s);

}  // namespace flange::runtime::scenario_file
