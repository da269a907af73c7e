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

}  // namespace
}  // namespace flange
