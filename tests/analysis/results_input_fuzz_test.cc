// Fuzz-style robustness of the assessment's reading of a run: the results of
// a short Vehicle 1 run (made by the flange command), each dataset and
// attribute malformed every way tests/h5_mutations.h knows, read as flange
// comfort and flange stats read them (a sensor's accelerometers and its
// body's roll rate, a variable against time and against distance, a
// wildcard over the wheels), must give signals or one InputError line
// naming the file: never a crash or another exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../h5_mutations.h"
#include "../runtime/run_inputs.h"
#include "flange/analysis/comfort_report.h"
#include "flange/analysis/signal.h"

namespace flange::analysis {
namespace {

namespace fs = std::filesystem;

fs::path Results() { return testing::RestRunResults(testing::RunInputs("assess_fuzz")); }

TEST(ResultsInputFuzz, AsComfortAndStatsReadThem) {
  // the objects these reads reach: the abscissas, the sensors, the car
  // body's roll rate and two wheels' forces (and the root's attributes)
  const testing::InputOutcomes o = testing::FuzzH5File(
      Results(),
      [](const fs::path& f) {
        (void)ResultsSensors(f.string());
        (void)SensorInputs(f.string(), "car body centre");
        (void)ReadResultsSignal(f.string(), "/wheelset1/left/Y", Abscissa::kDistance);
        for (const std::string& d : MatchResultsDatasets(f.string(), "wheelset*/left/Q"))
          (void)ReadResultsSignal(f.string(), d);
      },
      1, {"/time", "/distance", "/sensors", "/bodies/car_body/roll", "/wheelset1/left/Y", "/wheelset2/left/Q"});
  EXPECT_GT(o.refused, 40);
}

}  // namespace
}  // namespace flange::analysis
