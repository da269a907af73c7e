// Fuzz-style robustness of every reader: truncations and random byte
// mutations of real files, and random bytes, must either import or throw
// InputError — never crash, hang or throw anything else. Fixed seed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "../input_outcomes.h"
#include "../test_paths.h"
#include "../toml_mutations.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/profile_file.h"
#include "flange/profiles/import.h"
#include "flange/profiles/line_arc_spec.h"
#include "flange/profiles/standard.h"

namespace flange {
namespace {

void ExpectCleanOutcome(const std::string& text, const std::string& name) {
  try {
    ImportProfileText(text, name);
  } catch (const InputError&) {
    // expected for malformed input
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << ": unexpected " << typeid(e).name() << ": " << e.what();
  }
}

TEST(ImportFuzz, TruncatedAndMutatedRealFiles) {
  std::mt19937 rng(20261213);
  const std::vector<std::string> files = {"avg_wheel.whl",       "Car7216_0001r.whl", "MBench_S1002_v3.prw",
                                          "MBench_UIC60_v3.prr", "avg_HR.BAN",        "avg_low2.ban",
                                          "MBench_UIC60_v3.ban", "SNX00500.mpt"};
  for (const std::string& f : files) {
    const std::string text = ReadTextFile(testing::ContactRepo() + f);
    const int trials = f == "SNX00500.mpt" ? 20 : 60;
    for (int t = 0; t < trials; ++t) {
      ExpectCleanOutcome(text.substr(0, std::uniform_int_distribution<std::size_t>(0, text.size())(rng)), f);
      std::string m = text;
      const int edits = std::uniform_int_distribution<int>(1, 20)(rng);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng);
        m[at] = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
      }
      ExpectCleanOutcome(m, f);
    }
  }
}

TEST(ImportFuzz, RandomBytesForEveryFormat) {
  std::mt19937 rng(7);
  const std::vector<std::string> names = {"r.whl", "r.ban", "r.mpt", "r.prw", "r.prr", "r.prf", "r.txt", "r.dat"};
  for (int t = 0; t < 300; ++t) {
    std::string s(std::uniform_int_distribution<std::size_t>(0, 600)(rng), '\0');
    for (char& c : s) c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    ExpectCleanOutcome(s, names[static_cast<std::size_t>(t) % names.size()]);
  }
}

TEST(ImportFuzz, ShuffledNumericRows) {
  // numbers that parse but make no profile: reversals, duplicates, spikes
  std::mt19937 rng(11);
  for (int t = 0; t < 200; ++t) {
    std::string s = "# kind: wheel\n";
    const int n = std::uniform_int_distribution<int>(0, 30)(rng);
    for (int i = 0; i < n; ++i) {
      s += std::to_string(std::uniform_int_distribution<int>(-80, 80)(rng)) + " " +
           std::to_string(std::uniform_int_distribution<int>(-40, 40)(rng)) + "\n";
    }
    ExpectCleanOutcome(s, "shuffled.txt");
    ExpectCleanOutcome(s, "shuffled.prf");
  }
}

TEST(ImportFuzz, LineArcSpecMalformedEveryWay) {
  // the shipped line/arc sample, every value of the wrong kind, sections
  // reshaped, truncated and flipped: a profile, or one line naming the file
  const std::string text = ReadTextFile(testing::SourceDir() + "/profiles/data/samples/flange_wheel.toml");
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("flange_line_arc_fuzz_" + std::to_string(::getpid()) + ".toml");
  testing::InputOutcomes o;
  int k = 0;
  for (const std::string& m : testing::TomlMutations(text, 4)) {
    WriteTextAtomically(file, m);
    testing::ExpectReadOrRefused("variant " + std::to_string(k++), file.string(), &o,
                                 [&] { (void)BuildProfileFromSpec(file); });
  }
  std::filesystem::remove(file);
  EXPECT_GT(o.read, 5);
  EXPECT_GT(o.refused, 100);
}

// The cases the reliability sweep found (issue "the last crashes and hangs"):
// each mutation of a real file is refused in one line naming the file and
// the line or header field, or, where the result is legal, imported with a
// note of what was done to the rows.
std::string ReplaceLine(const std::string& text, const std::string& starts_with, const std::string& by) {
  const std::size_t at = text.find("\n" + starts_with);
  EXPECT_NE(at, std::string::npos) << starts_with;
  const std::size_t end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + by + text.substr(end);
}

std::string ReplaceRow(const std::string& text, int line, const std::string& by) {  // 1-based
  std::size_t at = 0;
  for (int i = 1; i < line; ++i) at = text.find('\n', at) + 1;
  return text.substr(0, at) + by + text.substr(text.find('\n', at));
}

void ExpectRefused(const std::string& text, const std::string& name, const std::string& says) {
  try {
    ImportProfileText(text, name);
    ADD_FAILURE() << name << ": imported, expected a refusal saying '" << says << "'";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
    EXPECT_NE(msg.find(says), std::string::npos) << "expected '" << says << "' in: " << msg;
  }
}

TEST(ImportFuzz, FoundMiniProfCasesAreRefused) {
  const std::string ban = ReadTextFile(testing::ContactRepo() + "MBench_UIC60_v3.ban");  // rows from line 32
  ExpectRefused(ReplaceRow(ban, 45, "1e300 38.5"), "a.ban", "line 45: point (1e+300, 38.5) mm is not within");
  ExpectRefused(ReplaceRow(ban, 45, "nan 38.5"), "a.ban", "line 45: 'nan' in column 1 is not a finite number");
  ExpectRefused(ReplaceRow(ban, 45, "40 -1e300"), "a.ban", "line 45: point (40, -1e+300)");
  std::string wide = "4.3704898E+01";
  for (int i = 0; i < 200000; ++i) wide += " 1.0";
  ExpectRefused(ReplaceRow(ban, 45, wide), "a.ban", "line 45: more than 2 numbers in the row");
  ExpectRefused(ReplaceLine(ban, "XOffset=", "XOffset=nan"), "a.ban", "header XOffset: 'nan' is not a number");
  ExpectRefused(ReplaceLine(ban, "XOffset=", "XOffset=abc"), "a.ban", "header XOffset: 'abc' is not a number");
  ExpectRefused(ReplaceLine(ban, "XYPoints=", "XYPoints=0"), "a.ban", "header XYPoints: '0' is not a point count");
  ExpectRefused(ReplaceLine(ban, "ColumnDef=", "ColumnDef=X,Y,Z"), "a.ban", "column 'Z' is not a MiniProf column");

  const std::string mpt = ReadTextFile(testing::ContactRepo() + "SNX00500.mpt");
  std::string twice = mpt;
  twice.replace(twice.find("[Profile2Points]"), 16, "[Profile1Points]");
  ExpectRefused(twice, "a.mpt", "[Profile1Points] again (first at line");

  const std::string whl = ReadTextFile(testing::ContactRepo() + "avg_wheel.whl");
  const std::size_t row = whl.find("\n\n") + 2;  // the first data row follows the blank line
  ExpectRefused(whl.substr(0, row) + "1e300 0\n" + whl.substr(row), "a.whl", "mm is not within");
}

TEST(ImportFuzz, FoundSimpackCasesAreRefused) {
  const std::string prw = ReadTextFile(testing::ContactRepo() + "MBench_S1002_v3.prw");
  const auto with = [&](const std::string& key, const std::string& value) {
    const std::size_t at = prw.find(key + " ");
    const std::size_t eq = prw.find('=', at), end = prw.find('!', eq);
    return prw.substr(0, eq + 1) + " " + value + " " + prw.substr(end);
  };
  for (const std::string key : {"mirror.y", "inversion"}) {
    for (const std::string v : {"1e300", "-1", "0.5", "nan", "word"}) {
      ExpectRefused(with(key, v), "a.prw", key + ": '" + v + "' is not a switch (expected 0 or 1)");
    }
  }
  for (const std::string v : {"1e300", "-1", "nan", "word"}) {
    ExpectRefused(with("approx.smooth", v), "a.prw", "approx.smooth: '" + v + "' is not a smoothing value");
  }
  ExpectRefused(with("shift.y", "1e300"), "a.prw", "shift.y: '1e300' is not a length");
  ExpectRefused(with("rotate", "1e300"), "a.prw", "rotate: '1e300' is not an angle");
  // the processing fields at legal values still import
  EXPECT_NO_THROW(ImportProfileText(with("mirror.y", "0"), "a.prw"));
  EXPECT_NO_THROW(ImportProfileText(with("approx.smooth", "0.5"), "a.prw"));
}

TEST(ImportFuzz, RowsOutOfOrderAreDroppedAndRepeatsMergedWithANote) {
  // policy (docs/formats.md, "Rows out of order"): a row out of order is
  // dropped, a row repeating the y of its neighbour is merged, and both are
  // recorded with their source lines
  const std::string ban = ReadTextFile(testing::ContactRepo() + "MBench_UIC60_v3.ban");
  const ProfileData plain = ImportProfileText(ban, "a.ban");
  std::size_t at = 0;
  for (int i = 1; i < 100; ++i) at = ban.find('\n', at) + 1;
  const std::size_t end99 = ban.find('\n', at), end100 = ban.find('\n', end99 + 1);
  const std::string row99 = ban.substr(at, end99 - at), row100 = ban.substr(end99 + 1, end100 - end99 - 1);
  const std::string swapped = ban.substr(0, at) + row100 + "\n" + row99 + ban.substr(end100);
  const ProfileData s = ImportProfileText(swapped, "a.ban");
  EXPECT_EQ(s.y_mm.size(), plain.y_mm.size() - 1);
  // line 99 now holds the later row, so the earlier one, on line 100, is
  // the one out of order
  EXPECT_EQ(s.meta.Get("dropped_out_of_order_points"), "1 (line 100)");
  const std::string repeated = ban.substr(0, at) + row99 + "\n" + ban.substr(at);
  const ProfileData r = ImportProfileText(repeated, "a.ban");
  EXPECT_EQ(r.y_mm.size(), plain.y_mm.size());
  EXPECT_EQ(r.meta.Get("merged_duplicate_points"), "1 (line 100)");
  EXPECT_EQ(r.meta.Get("rows_beyond_xypoints"), "1 (from line 527)");
  EXPECT_EQ(r.y_mm, plain.y_mm);  // an exact repeat changes nothing
}

}  // namespace
}  // namespace flange
