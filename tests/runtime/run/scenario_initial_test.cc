// Tests for a scenario's [initial] (scenario_initial.cc, run_setup.cc): the
// fixation list holds coordinates exactly, initial values (numbers or
// expressions) start the run where they say, and the keys are checked by
// name.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/scenario_file.h"
#include "runtime/run/scenario_files.h"

namespace flange::runtime {
namespace {

using namespace scenario_testing;
const std::string kVehicle1 = "[vehicle]\ntype = \"manchester-vehicle1\"\n";

std::vector<double> Series(const std::filesystem::path& f, const std::string& p) {
  return h5::Reader(f, h5::kResultsKind, h5::kResultsVersion).ReadDataset(p).values;
}

TEST(ScenarioInitial, FixedCoordinatesStayWhereTheyStart) {
  // Vehicle 1 at 30 m/s, its front wheelset released 4 mm off centre, with
  // its car body's lateral, roll and yaw on the fixation list: those stay at
  // their start values exactly (no acceleration, no rate), while its
  // wheelsets and bogies sway
  const Scenario s = ReadScenario(ScenarioFile(kVehicle1 + std::string(kExact) +
                                               "[run]\nspeed = 30\nduration = 1\ninitial_lateral = 0.004\n"
                                               "[initial]\nfixed = [\"car body.y\", \"car body.roll\", "
                                               "\"car body.yaw\"]\n"));
  ASSERT_EQ(s.fixed.size(), 3u);
  const auto out = Dir() / "fixed.h5";
  const RunSummary r = RunScenario(s, out);
  ASSERT_TRUE(r.ok) << r.status;
  for (const char* c : {"y", "roll", "yaw", "y_rate", "roll_rate", "yaw_rate"})
    for (double v : Series(out, std::string("/bodies/car_body/") + c)) ASSERT_EQ(v, 0.0) << c;
  double bogie = 0.0;
  for (double v : Series(out, "/bodies/front_bogie/y")) bogie = std::max(bogie, std::abs(v));
  EXPECT_GT(bogie, 1e-4);  // the bogie sways
}

TEST(ScenarioInitial, AnInitialValueStartsTheRunWhereItSays) {
  // "wheelset 1.y" = "0.5 * 4e-3" is run.initial_lateral = 0.002: the same
  // start, the same run to the last bit; a rate starts as given
  const std::string run = std::string(kExact) + "[run]\nspeed = 30\nduration = 0.5\n";
  const auto a = Dir() / "initial_lateral.h5", b = Dir() / "initial_value.h5";
  ASSERT_TRUE(RunScenario(ReadScenario(ScenarioFile(kVehicle1 + run), {"run.initial_lateral=0.002"}), a).ok);
  ASSERT_TRUE(RunScenario(ReadScenario(ScenarioFile(kVehicle1 + run +
                                                    "[initial]\n\"wheelset 1.y\" = \"0.5 * 4e-3\"\n"
                                                    "\"car body.z_rate\" = 0.01\n"),
                                       {}),
                          b)
                  .ok);
  const std::vector<double> ya = Series(a, "/bodies/wheelset_1/y"), yb = Series(b, "/bodies/wheelset_1/y");
  EXPECT_EQ(yb.front(), 0.002);
  EXPECT_EQ(Series(b, "/bodies/car_body/z_rate").front(), 0.01);
  EXPECT_NEAR(Series(a, "/bodies/car_body/z_rate").front(), 0.0, 1e-12);
  // the car body's start rate aside (it bounces on its secondary), the
  // front wheelset's lateral motion is the same as from initial_lateral
  for (std::size_t i = 0; i < ya.size(); i += 10) EXPECT_NEAR(ya[i], yb[i], 2e-5) << i;
}

TEST(ScenarioInitial, TheKeysAreCheckedByName) {
  // read-time refusals, then those found against the vehicle
  auto error = [](const std::string& section) {
    const auto p = ScenarioFile(kVehicle1 + "[initial]\n" + section);
    const std::string read = ErrorOf(p);
    return read.empty() ? RunErrorOf(ReadScenario(p)) : read;
  };
  EXPECT_NE(error("\"car body.q\" = 1\n").find("is not BODY.C"), std::string::npos);
  EXPECT_NE(error("fixed = [\"car body\"]\n").find("initial.fixed: 'car body' is not BODY.C"), std::string::npos);
  EXPECT_NE(error("\"car body.y\" = \"2 *\"\n").find("initial.car body.y"), std::string::npos);
  EXPECT_NE(error("\"car body.y\" = 5\n").find("within 1 m or rad"), std::string::npos);
  EXPECT_NE(error("\"car body.y\" = true\n").find("a number or an expression"), std::string::npos);
  EXPECT_NE(error("\"caboose.y\" = 0.01\n").find("no body 'caboose'"), std::string::npos);
  EXPECT_NE(error("fixed = [\"caboose.x\"]\n").find("no body 'caboose'"), std::string::npos);
}

}  // namespace
}  // namespace flange::runtime
