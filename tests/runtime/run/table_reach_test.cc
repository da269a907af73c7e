// Tests for the table's reach (runtime/run/run_setup, contact/table_range):
// Vehicle 1 at 30 m/s into R 1000 m with 20 mm of gauge widening, on the
// default S1002/60E1 table, stopped at 1.7 s "beyond the
// contact table (derailment)" although nothing had climbed: the widening
// moves each rail 10 mm outward, so with one flange in contact the other
// wheel sits 20 mm further over its rail than the table reaches. Now the
// set-up refuses it in one line naming the widening and the dy range to
// build the table with, and on that table the run covers its 8 s.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "flange/formats/error.h"
#include "flange/runtime/contact/table_range.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/run_setup.h"
#include "flange/runtime/run/scenario_file.h"
#include "runtime/run_inputs.h"

namespace flange::runtime {
namespace {

namespace fs = std::filesystem;

fs::path Scenario(const fs::path& dir, const fs::path& table) {
  const fs::path file = dir / "widened.toml";
  std::ofstream(file, std::ios::trunc) << "[vehicle]\ntype = \"file\"\nfile = \"" FLANGE_SOURCE_DIR
                                          "/runtime/vehicles/manchester_vehicle1.toml\"\n[contact]\ntable = \""
                                       << table.string() << "\"\ncreep_model = \"fastsim\"\n[track]\nfile = \""
                                       << (dir / "widened_track.h5").string()
                                       << "\"\nstart = 15\n[run]\nspeed = 30.0\nspeed_mode = \"controller\"\n"
                                          "duration = 8.0\n";
  return file;
}

TEST(TableReach, AWidenedGaugeBeyondTheTableIsRefusedAtSetUpAndRunsOnAWiderTable) {
  const fs::path dir = testing::RunInputs("table_reach");
  testing::Flange("track --tangent 50 --curve r=1000,h=0,p1=60,s=300,p2=60,dy=0.02 -o " +
                  (dir / "widened_track.h5").string());
  std::string message;
  try {
    (void)SetUpRun(ReadScenario(Scenario(dir, dir / "s1002_60e1.h5")));
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("the track widens the gauge by up to 20 mm"), std::string::npos) << message;
  // the right wheel 20 mm further over its rail than on a nominal gauge:
  // past the table's field-side end
  EXPECT_NE(
      message.find("in flange contact on the left rail its other wheel sits at dy = 28.3 mm, beyond this table's"),
      std::string::npos)
      << message;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(message, m, std::regex("--dy-max ([0-9]+)"))) << message;
  const fs::path wide = dir / "wide_table.h5";
  testing::Flange("contact-table --wheel s1002 --rail 60e1 --inclination 1:40 --dy-max " + m[1].str() + " -o " +
                  wide.string());
  const RunSummary sum = RunScenario(ReadScenario(Scenario(dir, wide)), dir / "widened.h5");
  EXPECT_TRUE(sum.ok) << sum.status;
  EXPECT_EQ(sum.status.rfind("completed", 0), 0u) << sum.status;
}

TEST(TableReach, LeavingTheTableSaysWhetherTheWheelClimbed) {
  // on the default table: the left wheel 20 mm toward its flange
  // has climbed past the table's flange end; the right wheel 20 mm over its
  // rail toward the field side only leaves the table's reach
  const ContactTable table = ContactTable::Load(testing::RunInputs("table_reach") / "s1002_60e1.h5");
  const TableExitAt climbed = ExitOf(table, 0.02, 0.02);
  EXPECT_EQ(climbed.exit, TableExit::kFlangeSide);
  EXPECT_EQ(climbed.side, 0);
  const TableExitAt field = ExitOf(table, 0.0, 0.02);
  EXPECT_EQ(field.exit, TableExit::kFieldSide);
  EXPECT_EQ(field.side, 1);
  EXPECT_EQ(ExitOf(table, 0.0, 0.0).exit, TableExit::kInside);
  EXPECT_EQ(BeyondTable(table, 0.0, 0.02), true);
}

}  // namespace
}  // namespace flange::runtime
