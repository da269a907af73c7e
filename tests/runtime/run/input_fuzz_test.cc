// Fuzz-style robustness of the runtime's input readers: every shipped
// scenario and vehicle file, malformed in every way tests/toml_mutations.h
// knows, must either read and set up (ReadScenario, SetUpRun; ReadVehicleFile)
// or throw InputError: never crash, hang or throw anything else.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/runtime/run/run_setup.h"
#include "flange/runtime/run/scenario_file.h"
#include "flange/runtime/track/rail_friction.h"
#include "flange/runtime/vehicle/vehicle_file.h"
#include "input_outcomes.h"
#include "runtime/run_inputs.h"
#include "toml_mutations.h"

namespace flange::runtime {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = FLANGE_SOURCE_DIR;

fs::path Dir() { return testing::RunInputs("input_fuzz"); }

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// the InputError a vehicle file of `text` gives (written to `file`), or ""
std::string VehicleError(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::trunc) << text;
  try {
    ReadVehicleFile(file);
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string();
}

// the same for a scenario of `text` after a [contact] section naming the table
std::string ScenarioError(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::trunc) << "[contact]\ntable = \"" << (Dir() / "s1002_60e1.h5").string() << "\"\n"
                                       << text;
  try {
    ReadScenario(file);
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string();
}

TEST(InputFuzz, EveryShippedScenarioMalformed) {
  testing::InputOutcomes o;
  for (const auto& entry : fs::directory_iterator(kSource / "runtime" / "scenarios")) {
    if (entry.path().extension() != ".toml") continue;
    std::string text = ReadTextFile(entry.path());
    text = Replace(text, "\"../vehicles/", "\"" + (kSource / "runtime" / "vehicles").string() + "/");
    text = Replace(text, "\"s1002_60e1.h5\"", "\"" + (Dir() / "s1002_60e1.h5").string() + "\"");
    text = Replace(text, "\"erri_high.h5\"", "\"" + (Dir() / "erri_high.h5").string() + "\"");
    text = Replace(text, "\"vehicle1_", "\"" + entry.path().parent_path().string() + "/vehicle1_");
    const fs::path file = Dir() / "scenario.toml";
    int k = 0;
    for (const std::string& m : testing::TomlMutations(text)) {
      std::ofstream(file, std::ios::trunc) << m;
      testing::ExpectReadOrRefused(entry.path().filename().string() + " variant " + std::to_string(k++), "", &o,
                                   [&] { (void)SetUpRun(ReadScenario(file)); });
    }
  }
  EXPECT_GT(o.read, 100);
  EXPECT_GT(o.refused, 1000);
}

TEST(InputFuzz, EveryShippedVehicleFileMalformed) {
  testing::InputOutcomes o;
  for (const auto& entry : fs::directory_iterator(kSource / "runtime" / "vehicles")) {
    if (entry.path().extension() != ".toml") continue;  // sources/: where the numbers come from
    const std::string text = ReadTextFile(entry.path());
    const fs::path file = Dir() / "vehicle.toml";
    int k = 0;
    for (const std::string& m : testing::TomlMutations(text, 2)) {
      std::ofstream(file, std::ios::trunc) << m;
      testing::ExpectReadOrRefused(entry.path().filename().string() + " variant " + std::to_string(k++), "", &o,
                                   [&] { (void)ReadVehicleFile(file); });
    }
  }
  EXPECT_GT(o.read, 50);
  EXPECT_GT(o.refused, 1000);
}

// The cases a hostile user found: each one line, exit code 2 in the CLI.
TEST(InputFuzz, FoundCasesAreRefused) {
  auto vehicle_error = [](const std::string& text) { return VehicleError(Dir() / "found.toml", text); };
  const std::string body = "[[body]]\nname = \"ws\"\nmass = 1\ninertia = [1, 1, 1]\nposition = [0, 0, 0.46]\n";
  EXPECT_NE(vehicle_error("body = [1, 2]\n").find("body must be a list of tables [[body]], but holds an integer"),
            std::string::npos);
  EXPECT_NE(vehicle_error(body + "wheelset = \"true\"\n").find("body.wheelset must be true or false (unquoted)"),
            std::string::npos);
  EXPECT_NE(vehicle_error("element = 5\n" + body + "wheelset = true\n").find("element must be a list of tables"),
            std::string::npos);
  EXPECT_NE(vehicle_error("friction = [[1]]\n" + body + "wheelset = true\n").find("friction must be a list of tables"),
            std::string::npos);
  auto scenario_error = [](const std::string& text) { return ScenarioError(Dir() / "found_scenario.toml", text); };
  EXPECT_NE(scenario_error("[[vehicle]]\ntype = \"manchester-vehicle1\"\n").find("vehicle must be a table [vehicle]"),
            std::string::npos);
  EXPECT_NE(scenario_error("[[run]]\nspeed = 3\n").find("run must be a table [run]"), std::string::npos);
  EXPECT_NE(
      scenario_error("[solver]\nmax_step = 1e-300\n").find("solver.max_step must be 0 (no limit) or at least 1e-06 s"),
      std::string::npos);
  EXPECT_NE(scenario_error("[run]\nspeed_kmh = nan\n").find("run.speed_kmh must be a finite number"),
            std::string::npos);
  EXPECT_NE(
      scenario_error("[run]\nduration = 0.6\noutput_step = 0.7\n").find("run.output_step must be in [1e-06, 0.6]"),
      std::string::npos);
  EXPECT_NE(scenario_error("[vehicle]\ntype = \"file\"\nfile = \"none.toml\"\n").find("vehicle.file: no such file"),
            std::string::npos);
}

// Issue "the last crashes and hangs": numbers each reader took although they
// made the results non-finite (1e300, 1e-300) or the model absurd (negative
// stiffness or clearance, a characteristic that turns back, two couplers of
// one name). Each is refused in one line naming its key and range.
TEST(InputFuzz, AbsurdNumbersAreRefused) {
  auto vehicle_error = [](const std::string& text) { return VehicleError(Dir() / "absurd.toml", text); };
  const std::string vehicle =
      "[[body]]\nname = \"ws\"\nmass = 1813\ninertia = [1120, 112, 1120]\nposition = [0, 0, 0.46]\n"
      "wheelset = true\n[[body]]\nname = \"block\"\nmass = 1000\ninertia = [100, 100, 100]\n"
      "position = [5, 0, 1]\n";
  EXPECT_EQ(vehicle_error(vehicle), "");
  EXPECT_NE(vehicle_error(vehicle + "[[sensor]]\nname = \"s\"\nbody = \"block\"\npoint = [1e300, 0, 1]\n")
                .find("sensor 's'.point must lie within 10000 m of the vehicle's origin"),
            std::string::npos);
  const std::string bipolar =
      "[[bipolar]]\nname = \"b\"\na = \"track\"\nb = \"block\"\npoint_a = [5, 0, 0]\npoint_b = [5, 0, 1]\n";
  EXPECT_NE(vehicle_error(vehicle + bipolar + "stiffness = -1e6\n").find("bipolar 'b'.stiffness must be >= 0"),
            std::string::npos);
  EXPECT_NE(vehicle_error(vehicle + bipolar + "damping = -10\n").find("bipolar 'b'.damping must be >= 0"),
            std::string::npos);
  const std::string stop = "[[bump_stop]]\nname = \"s\"\na = \"track\"\nb = \"block\"\npoint = [5, 0, 1]\n";
  EXPECT_NE(vehicle_error(vehicle + stop + "clearance = -0.01\ndisplacement = [0.01]\nforce = [1]\n")
                .find("bump stop 's'.clearance must be >= 0"),
            std::string::npos);
  EXPECT_NE(vehicle_error(vehicle + stop + "clearance = 0.01\ndisplacement = [0.03, 0.02]\nforce = [1, 2]\n")
                .find("bump stop 's'.displacement must increase from the clearance (0.01 m) on"),
            std::string::npos);
  EXPECT_NE(vehicle_error(vehicle + stop + "clearance = 0.01\ndisplacement = [0.02, 0.03]\nforce = [5, 1]\n")
                .find("bump stop 's'.force must be >= 0 and not decrease"),
            std::string::npos);
  // the scenario's
  auto scenario_error = [](const std::string& text) { return ScenarioError(Dir() / "absurd_scenario.toml", text); };
  EXPECT_NE(scenario_error("shear_yield = 1e300\n").find("contact.shear_yield must be in [1e+07, 1e+10]"),
            std::string::npos);
  EXPECT_NE(scenario_error("polach_ka = 1e300\n").find("contact.polach_ka must be in [0.001, 10]"), std::string::npos);
  EXPECT_NE(scenario_error("[run]\nspeed = 1e-300\n").find("run.speed must be 0 (at rest) or at least 0.001 m/s"),
            std::string::npos);
  EXPECT_NE(
      scenario_error("[run]\nspeed_kmh = 1e-300\n").find("run.speed_kmh must be 0 (at rest) or at least 0.0036 km/h"),
      std::string::npos);
  EXPECT_EQ(scenario_error("[run]\nspeed = 0\n"), "");  // at rest
  const std::string coupler = "[[coupler]]\nname = \"front\"\npoint = [12, 0, 1]\n";
  EXPECT_NE(scenario_error(coupler + coupler).find("two couplers named 'front'"), std::string::npos);
  EXPECT_NE(scenario_error("[[coupler]]\nname = \"far\"\npoint = [1e300, 0, 1]\n")
                .find("coupler.point must lie within 10000 m"),
            std::string::npos);
  // a friction file's coefficients
  const fs::path friction = Dir() / "absurd_friction.txt";
  std::ofstream(friction, std::ios::trunc) << "0 0.3 0.3 0.3 0.3\n100 0.3 1e300 0.3 0.3\n";
  try {
    ReadRailFrictionFile(friction, RailFriction::kDistance);
    FAIL() << "a friction coefficient of 1e300 was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("friction coefficients must be in [0, 2], got 1e+300"), std::string::npos)
        << e.what();
  }
}

// Issue "the last crashes and hangs", messages: a message names its file
// and the key or line, also for a 200 000-character line and for numbers of
// 1e300 in a vehicle file.
TEST(InputFuzz, MessagesNameTheFileAndTheKey) {
  const fs::path vehicle_file = Dir() / "messages_vehicle.toml";
  const std::string body =
      "[[body]]\nname = \"ws\"\nmass = 1813\ninertia = [1120, 112, 1120]\n"
      "position = [0, 0, 0.46]\nwheelset = true\n";
  const auto names = [](const std::string& msg, const fs::path& file, const std::string& key) {
    EXPECT_EQ(msg.rfind(file.string() + ":", 0), 0u) << "does not start with the file: " << msg.substr(0, 300);
    EXPECT_NE(msg.find(key), std::string::npos) << "does not name '" << key << "': " << msg.substr(0, 300);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
    EXPECT_LT(msg.size(), 400u) << "the message repeats the long line";
  };
  std::string b = body;
  b.replace(b.find("1813"), 4, "1e300");
  names(VehicleError(vehicle_file, b), vehicle_file, "'ws'.mass = 1e+300 kg is outside the physical range");
  b = body;
  b.replace(b.find("1120, 112"), 9, "1e300, 112");
  names(VehicleError(vehicle_file, b), vehicle_file, "'ws'.inertia 1e+300 kg m^2 is outside");
  b = body;
  b.replace(b.find("0.46"), 4, "1e300");
  names(VehicleError(vehicle_file, b), vehicle_file, "'ws'.position must lie within 10000 m");
  b = body;
  b.replace(b.find("1813"), 4, std::string(200000, '1'));
  names(VehicleError(vehicle_file, b), vehicle_file, "line 3");
  b = body + "name2 " + std::string(200000, 'x') + "\n";
  names(VehicleError(vehicle_file, b), vehicle_file, "line 7");
  const fs::path scenario_file = Dir() / "messages_scenario.toml";
  names(ScenarioError(scenario_file, "[run]\nspeed = " + std::string(200000, '9') + "\n"), scenario_file, "line 4");
  names(ScenarioError(scenario_file, "[run]\nspeed = 1e300\n"), scenario_file, "run.speed");
  names(ScenarioError(scenario_file, "[run]\n" + std::string(200000, 'x') + "\n"), scenario_file, "line 4");
}

}  // namespace
}  // namespace flange::runtime
