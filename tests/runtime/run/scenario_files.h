// Shared by the scenario tests: a folder of this process, the S1002/60E1
// table in it, a scenario file there and the one-line error it gives.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "flange/contact/table.h"
#include "flange/formats/contact_table_file.h"
#include "flange/formats/error.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/scenario_file.h"
#include "profiles/contact/fixtures.h"

namespace flange::runtime::scenario_testing {

inline std::filesystem::path Dir() {
  const auto d = std::filesystem::temp_directory_path() / ("flange_scenario_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

inline void WriteTable() {
  static bool done = false;
  if (done) return;
  WriteContactTable(Dir() / "table.h5", contact::testing::S1002On60E1Table());
  done = true;
}

// results stored with every bit, for the tests that compare values exactly
// (the default rounds each to what the solver's rtol resolves: results_test)
inline constexpr const char* kExact = "[output]\ndigits = 0\n";

inline std::filesystem::path ScenarioFile(const std::string& body) {
  WriteTable();
  const auto p = Dir() / "scenario.toml";
  std::ofstream(p) << "[contact]\ntable = \"table.h5\"\n" << body;
  return p;
}

inline std::string ErrorOf(const std::filesystem::path& p, const std::vector<std::string>& sets = {}) {
  try {
    ReadScenario(p, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The one-line error a scenario gives when it is set up and run (refusals
// found only against the vehicle, the tables or the inputs' contents), or
// "" when it runs
inline std::string RunErrorOf(const Scenario& s) {
  try {
    RunScenario(s, Dir() / "refused.h5");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace flange::runtime::scenario_testing
