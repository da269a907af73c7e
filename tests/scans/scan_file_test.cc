// Tests for scans/scan_file and scans/scan_cases: the factorial of the
// parameters (first slowest), zips, ranges from their index, the prepared
// inputs' options and keys, refusals with the file and line, and the shipped
// example malformed every way tests/toml_mutations.h knows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "../input_outcomes.h"
#include "../toml_mutations.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/scans/scan_cases.h"
#include "flange/scans/scan_file.h"
#include "test_paths.h"

namespace flange::scans {
namespace {

namespace fs = std::filesystem;

class ScanFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("scan_file_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& body) {
    const fs::path p = dir_ / "scan.toml";
    std::ofstream(p) << "scenario = \"" << testing::SourceDir() << "/runtime/scenarios/vehicle1_curve_r1200.toml\"\n"
                     << body;
    return p;
  }
  std::string Error(const std::string& body) {
    try {
      ReadScanFile(Write(body));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(ScanFileTest, FullFactorialFirstParameterSlowest) {
  const ScanDefinition d = ReadScanFile(Write(R"(
[set]
"run.duration" = 2
[[parameter]]
key = "run.speed_kmh"
values = [100, 140, 180]
[[parameter]]
key = "contact.friction"
values = [0.2, 0.4]
)"));
  ASSERT_EQ(d.sets, std::vector<std::string>{"run.duration=2"});
  const std::vector<ScanCase> c = ExpandCases(d);
  ASSERT_EQ(c.size(), 6u);  // 3 x 2
  EXPECT_EQ(c[0].id, 1);
  EXPECT_EQ(c[5].id, 6);
  // the second parameter varies fastest
  EXPECT_EQ(c[1].sets, (std::vector<std::string>{"run.duration=2", "run.speed_kmh=100", "contact.friction=0.4"}));
  EXPECT_EQ(c[2].sets, (std::vector<std::string>{"run.duration=2", "run.speed_kmh=140", "contact.friction=0.2"}));
  std::set<std::string> keys;
  for (const ScanCase& k : c) keys.insert(k.key);
  EXPECT_EQ(keys.size(), 6u);  // every case its own key
}

TEST_F(ScanFileTest, ZippedParametersMoveTogether) {
  const ScanDefinition d = ReadScanFile(Write(R"(
[[parameter]]
key = "track.radius"
values = [600, 1200]
[[parameter]]
key = "track.cant"
values = [0.15, 0.1]
zip = "track.radius"
[[parameter]]
key = "run.speed"
values = [30, 40, 50]
)"));
  const std::vector<ScanCase> c = ExpandCases(d);
  ASSERT_EQ(c.size(), 6u);  // 2 (radius with cant) x 3
  EXPECT_EQ(c[4].sets, (std::vector<std::string>{"track.radius=1200", "track.cant=0.1", "run.speed=40"}));
}

TEST_F(ScanFileTest, RangeValuesComputedFromTheirIndex) {
  // 0.1 + 0.1 + 0.1 accumulated is 0.30000000000000004; from the index it
  // is 0.1 + 2 * 0.1, the same double as written, and the end is included
  const ScanDefinition d = ReadScanFile(Write("[[parameter]]\nkey = \"contact.friction\"\nrange = [0.1, 0.4, 0.1]\n"));
  ASSERT_EQ(d.parameters[0].values.size(), 4u);
  EXPECT_EQ(d.parameters[0].values[2].text, "0.30000000000000004");  // 0.1 + 2 * 0.1 in doubles, printed exactly
  EXPECT_DOUBLE_EQ(*d.parameters[0].values[3].number, 0.4);
}

TEST_F(ScanFileTest, PreparedOptionsAndKeys) {
  const ScanDefinition d = ReadScanFile(Write(R"(
[prepare.contact_table]
wheel = "s1002"
rail = "60e1"
[[parameter]]
key = "prepare.contact_table.inclination"
values = ["1:40", "1:20", "1:40"]
)"));
  const std::vector<ScanCase> c = ExpandCases(d);
  ASSERT_EQ(c.size(), 3u);
  ASSERT_EQ(c[0].prepared.size(), 1u);
  EXPECT_EQ(c[0].prepared[0].args,
            (std::vector<std::string>{"--rail", "60e1", "--wheel", "s1002", "--inclination", "1:40"}));
  EXPECT_EQ(c[0].prepared[0].sets, "contact.table");
  EXPECT_EQ(c[0].prepared[0].key, c[2].prepared[0].key);  // the same options: one table
  EXPECT_NE(c[0].prepared[0].key, c[1].prepared[0].key);
  // the key hashes what the results depend on, not the case's number (the
  // journal matches a record by both)
  EXPECT_EQ(c[0].key, c[2].key);
}

TEST_F(ScanFileTest, RefusedWithFileAndLine) {
  EXPECT_NE(Error("[[parameter]]\nkey = \"run.speed\"\nvalues = []\n").find("scan.toml:line 4"), std::string::npos);
  EXPECT_NE(Error("[[parameter]]\nkey = \"run.speed\"\nvalues = []\n").find("the list is empty"), std::string::npos);
  EXPECT_NE(Error("[[parameter]]\nkey = \"run.speed\"\nvalues = [1]\nvalue = 2\n").find("unknown key"),
            std::string::npos);
  EXPECT_NE(Error("[[parameter]]\nkey = \"run.speed\"\nvalues = [1, 2]\n[[parameter]]\nkey = \"track.cant\"\n"
                  "values = [0.1]\nzip = \"run.speed\"\n")
                .find("equal lengths"),
            std::string::npos);
  EXPECT_NE(Error("[[parameter]]\nkey = \"run.speed\"\nvalues = [1]\n[[parameter]]\nkey = \"run.speed\"\n"
                  "values = [2]\n")
                .find("varied twice"),
            std::string::npos);
  EXPECT_NE(
      Error("[[parameter]]\nkey = \"prepare.contact_table.wheel\"\nvalues = [\"s1002\"]\n").find("[prepare.*] section"),
      std::string::npos);
  EXPECT_NE(Error("").find("a scan varies at least one key"), std::string::npos);
  EXPECT_NE(Error("[[parameter]]\nkey = \"run.speed\"\nvalues = [1]\n[[collect]]\nname = \"max_Y\"\n"
                  "variable = \"wheelset1/left/Y\"\n")
                .find("a run quantity"),
            std::string::npos);
  EXPECT_NE(Error("[[parameter]]\nkey = \"speed\"\nvalues = [1]\n").find("section.key"), std::string::npos);
}

TEST_F(ScanFileTest, ShippedExampleMalformedEveryWay) {
  // each variant reads and expands, or is refused in one line naming the
  // file; never a crash or another exception
  const fs::path example = fs::path(testing::SourceDir()) / "scans" / "examples" / "vehicle1_speed_inclination.toml";
  std::string text = ReadTextFile(example);
  const std::string relative = "\"../../runtime/", absolute = "\"" + testing::SourceDir() + "/runtime/";
  text.replace(text.find(relative), relative.size(), absolute);
  const fs::path file = dir_ / "scan.toml";
  testing::InputOutcomes o;
  int k = 0;
  for (const std::string& m : testing::TomlMutations(text)) {
    std::ofstream(file, std::ios::trunc) << m;
    testing::ExpectReadOrRefused("variant " + std::to_string(k++), file.string(), &o,
                                 [&] { (void)ExpandCases(ReadScanFile(file)); });
  }
  EXPECT_GT(o.read, 20);
  EXPECT_GT(o.refused, 300);
}

}  // namespace
}  // namespace flange::scans
