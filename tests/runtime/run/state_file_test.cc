// State files: a saved state reads back exactly, and a state holding a NaN
// or an infinity (a run that went wrong) is refused by the writer, which
// leaves no file (the rule: no writer stores a non-finite number).
#include "flange/runtime/run/state_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "flange/formats/error.h"

namespace flange::runtime {
namespace {

TEST(StateFile, RoundTripAndNoNonFiniteState) {
  const auto file = std::filesystem::temp_directory_path() / ("flange_state_" + std::to_string(::getpid()) + ".h5");
  SavedState s;
  s.vehicle = "wheelset";
  s.time = 2.5;
  s.bodies = 1;
  s.x.assign(12, 0.0);
  s.x[1] = 1e-3;
  s.x[8] = -2e-4;
  WriteStateFile(file, s, "scenario.toml");
  const SavedState r = ReadStateFile(file);
  EXPECT_EQ(r.x, s.x);
  EXPECT_EQ(r.vehicle, "wheelset");
  EXPECT_EQ(r.time, 2.5);
  std::filesystem::remove(file);
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    s.x[3] = bad;
    try {
      WriteStateFile(file, s, "scenario.toml");
      ADD_FAILURE() << "a non-finite state was written";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("dataset /state: value 4 of 12"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(file));
    s.x[3] = 0.0;
    s.time = bad;
    EXPECT_THROW(WriteStateFile(file, s, "scenario.toml"), InputError);
    EXPECT_FALSE(std::filesystem::exists(file));
    s.time = 2.5;
  }
}

}  // namespace
}  // namespace flange::runtime
