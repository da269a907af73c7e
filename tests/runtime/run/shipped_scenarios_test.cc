// Regression test of the shipped scenarios (runtime/scenarios/*.toml): each
// runs 0.5 s on the inputs its header names (made with the flange command
// exactly as written there: the contact table its header's contact-table
// line makes, the ERRI-high file when it has irregularities) and its body motions and wheel forces are
// compared with an answer file in tests/runtime/answers/.
//
// The answers are kept on purpose: a change of the run's numbers must be a
// decision, not an accident. Renew them with
//   FLANGE_RENEW_ANSWERS=1 ctest -R ShippedScenarios
// and say why in the commit.
//
// Tolerance: 1e-6 of each variable's largest sampled magnitude. The
// scenarios' integrator tolerances are rtol 1e-4 .. 1e-6, so a restructured
// run that passes is the same run to well within what the integrator
// resolves; a changed model (a force, a lookup, a default) shows at 1e-3 or
// more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include "flange/formats/h5file.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/scenario_file.h"
#include "runtime/run_inputs.h"

namespace flange::runtime {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(FLANGE_SOURCE_DIR) / "runtime" / "scenarios";
const fs::path kAnswers = fs::path(FLANGE_SOURCE_DIR) / "tests" / "runtime" / "answers";
constexpr double kDuration = 0.5;   // s simulated per scenario
constexpr std::size_t kEvery = 20;  // rows between samples (0.1 s at 5 ms)
constexpr double kRelative = 1e-6;  // of each variable's largest sample

fs::path Inputs() { return testing::RunInputs("shipped"); }

// the sampled variables: body motions and wheel forces
bool Compared(const std::string& path) {
  static const std::regex kPick(
      "^/(bodies/[^/]+/(y|z|roll|yaw)|wheelset[0-9]+/(y|z|roll|yaw)|wheelset[0-9]+/(left|right)/"
      "(Q|Y)|speed|distance)$");
  return std::regex_match(path, kPick);
}

using Samples = std::map<std::string, std::map<std::size_t, double>>;

Samples Run(const std::string& name) {
  const fs::path in = Inputs();
  // every bit stored: the answers are compared to 1e-6 of each variable's
  // range, finer than the default rounding (a relative tenth of rtol)
  const fs::path file = kScenarios / (name + ".toml");
  std::ifstream text(file);
  const std::string body((std::istreambuf_iterator<char>(text)), std::istreambuf_iterator<char>());
  std::vector<std::string> sets = {"contact.table=" + testing::HeaderTable(in, file).string(),
                                   "run.duration=" + std::to_string(kDuration), "output.digits=0"};
  if (body.find("[irregularities]") != std::string::npos)
    sets.push_back("irregularities.file=" + (in / "erri_high.h5").string());
  if (body.find("save_state") != std::string::npos)
    sets.push_back("run.save_state=" + (in / (name + "_state.h5")).string());
  const fs::path results = in / (name + ".h5");
  const RunSummary sum = RunScenario(ReadScenario(file, sets), results);
  EXPECT_TRUE(sum.ok) << name << ": " << sum.status;
  const h5::Reader r(results, "results", 99);
  Samples out;
  for (const std::string& p : r.DatasetPaths()) {
    if (!Compared(p)) continue;
    const h5::Dataset d = r.ReadDataset(p);
    for (std::size_t i = 0; i < d.values.size(); i += kEvery) out[p][i] = d.values[i];
  }
  return out;
}

void Check(const std::string& name) {
  const Samples got = Run(name);
  ASSERT_FALSE(got.empty()) << name;
  const fs::path answer = kAnswers / (name + ".txt");
  if (std::getenv("FLANGE_RENEW_ANSWERS")) {
    fs::create_directories(kAnswers);
    std::ofstream o(answer);
    o << "# " << name << ".toml, " << kDuration
      << " s: dataset row value (tests/runtime/run/shipped_scenarios_test.cc)\n";
    char buf[64];
    for (const auto& [p, rows] : got)
      for (const auto& [i, v] : rows) {
        std::snprintf(buf, sizeof buf, "%.17g", v);
        o << p << ' ' << i << ' ' << buf << '\n';
      }
    GTEST_SKIP() << "answers renewed: " << answer.string();
  }
  std::ifstream f(answer);
  ASSERT_TRUE(f) << "no answer file " << answer.string() << " (FLANGE_RENEW_ANSWERS=1 writes it)";
  Samples want;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string p;
    std::size_t i = 0;
    double v = 0;
    ls >> p >> i >> v;
    want[p][i] = v;
  }
  ASSERT_EQ(got.size(), want.size()) << name << ": the compared datasets differ";
  for (const auto& [p, rows] : want) {
    ASSERT_TRUE(got.count(p)) << name << ": no " << p;
    double scale = 0.0;
    for (const auto& [i, v] : rows) scale = std::max(scale, std::abs(v));
    const double tol = kRelative * scale + 1e-15;
    ASSERT_EQ(got.at(p).size(), rows.size()) << name << ": " << p << " rows";
    for (const auto& [i, v] : rows) EXPECT_NEAR(got.at(p).at(i), v, tol) << name << ": " << p << " row " << i;
  }
}

// every scenario runtime/scenarios/ ships, so that a new one cannot go
// without its answers
std::vector<std::string> ShippedScenarioNames() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kScenarios))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedScenarios : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenarios, GiveTheNumbersOfTheirAnswerFile) { Check(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Each, ShippedScenarios, ::testing::ValuesIn(ShippedScenarioNames()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(ShippedScenariosList, HoldsTheKnownScenarios) {
  // the directory listing above found the scenarios at all
  const std::vector<std::string> names = ShippedScenarioNames();
  EXPECT_GE(names.size(), 9u);
  EXPECT_TRUE(std::binary_search(names.begin(), names.end(), "vehicle1_erri_high"));
}

}  // namespace
}  // namespace flange::runtime
