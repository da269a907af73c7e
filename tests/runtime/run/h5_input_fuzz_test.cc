// Fuzz-style robustness of every HDF5 input of a run: real files made by the
// flange command (contact table, track, irregularities, a saved state, a
// results file), each dataset and attribute malformed every way
// tests/h5_mutations.h knows, must be refused with one InputError line
// naming the file and the dataset or attribute (or still set up a run where
// the change is harmless): never crash, hang or throw anything else.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "flange/formats/error.h"
#include "flange/formats/results_check.h"
#include "flange/runtime/run/run_setup.h"
#include "h5_mutations.h"
#include "runtime/run_inputs.h"

namespace flange::runtime {
namespace {

namespace fs = std::filesystem;

fs::path Dir() {
  static const fs::path d = [] {
    const fs::path dir = testing::RunInputs("h5_fuzz");
    testing::Flange("track --tangent 50 --curve r=600,h=0.1,p1=20,s=40 -o " + (dir / "track.h5").string());
    testing::RestRunResults(dir);
    return dir;
  }();
  return d;
}

// a Vehicle 1 run on the made inputs, one of them replaced by the variant
Scenario Base() {
  Scenario s;
  s.file = Dir() / "scenario.toml";
  s.vehicle = VehicleKind::kManchesterVehicle1;
  s.table = Dir() / "s1002_60e1.h5";
  s.duration = 1.0;
  s.speed = 10.0;
  s.track_start = 11.0;
  return s;
}

TEST(H5InputFuzz, ContactTable) {
  const testing::InputOutcomes o = testing::FuzzH5File(Dir() / "s1002_60e1.h5", [](const fs::path& f) {
    Scenario s = Base();
    s.table = f;
    (void)SetUpRun(s);
  });
  EXPECT_GT(o.refused, 200);
}

TEST(H5InputFuzz, Track) {
  const testing::InputOutcomes o = testing::FuzzH5File(Dir() / "track.h5", [](const fs::path& f) {
    Scenario s = Base();
    s.track_file = f;
    s.track_friction = true;
    (void)SetUpRun(s);
  });
  EXPECT_GT(o.refused, 40);
}

TEST(H5InputFuzz, Irregularities) {
  const testing::InputOutcomes o = testing::FuzzH5File(Dir() / "erri_high.h5", [](const fs::path& f) {
    Scenario s = Base();
    s.irregularity_file = f;
    (void)SetUpRun(s);
  });
  EXPECT_GT(o.refused, 15);
}

TEST(H5InputFuzz, SavedState) {
  const testing::InputOutcomes o = testing::FuzzH5File(Dir() / "state.h5", [](const fs::path& f) {
    Scenario s = Base();
    s.initial_state = f;
    (void)SetUpRun(s);
  });
  EXPECT_GT(o.refused, 8);
}

TEST(H5InputFuzz, ResultsCheck) {
  // the checker reads every dataset: malformed ones are problems it lists,
  // or a refusal; never a crash. Every 25th of the file's ~800 objects (all
  // kinds of them occur in every stretch), so that the test takes seconds.
  const testing::InputOutcomes o = testing::FuzzH5File(
      Dir() / "results.h5", [](const fs::path& f) { (void)CheckResultsFile(f); }, 25);
  EXPECT_GT(o.read + o.refused, 100);
}

}  // namespace
}  // namespace flange::runtime
