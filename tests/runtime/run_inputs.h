// Inputs for tests that run scenarios, made by the flange command itself
// (FLANGE_CLI) exactly as the shipped scenarios' headers give them: the
// S1002 / 60E1 1:40 contact table and ERRI-high irregularities over 1100 m.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

namespace flange::testing {

// Runs `flange <arguments>` quietly; a test failure when it does not exit 0.
inline void Flange(const std::string& arguments) {
  const std::string command = std::string(FLANGE_CLI) + " " + arguments + " > /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

// A folder of this process (named after `what`) holding s1002_60e1.h5 and
// erri_high.h5, made once.
inline std::filesystem::path RunInputs(const std::string& what) {
  const auto dir = std::filesystem::temp_directory_path() / ("flange_" + what + "_" + std::to_string(::getpid()));
  if (!std::filesystem::exists(dir / "erri_high.h5")) {
    std::filesystem::create_directories(dir);
    Flange("contact-table --wheel s1002 --rail 60e1 --inclination 1:40 -o " + (dir / "s1002_60e1.h5").string());
    Flange("irregularities --spectrum erri-high --length 1100 --step 0.25 --lmin 3 --seed 1 -o " +
           (dir / "erri_high.h5").string());
  }
  return dir;
}

// A 0.05 s run of the shipped vehicle1_rest.toml on the table in `dir`
// (RunInputs): dir/results.h5, its end state saved as dir/state.h5 (not
// beside the shipped scenario); made once per folder.
inline std::filesystem::path RestRunResults(const std::filesystem::path& dir) {
  const std::filesystem::path results = dir / "results.h5";
  if (!std::filesystem::exists(results))
    Flange("run -q " + std::string(FLANGE_SOURCE_DIR) +
           "/runtime/scenarios/vehicle1_rest.toml --set contact.table=" + (dir / "s1002_60e1.h5").string() +
           " --set run.duration=0.05 --set run.save_state=" + (dir / "state.h5").string() + " -o " + results.string());
  return results;
}

// The contact table a shipped scenario's header makes with its
// `flange contact-table ... -o NAME` line (vehicles on other wheels than
// Vehicle 1's), made in `dir` exactly so, once; dir / s1002_60e1.h5 (of
// RunInputs) when the header has no such line.
inline std::filesystem::path HeaderTable(const std::filesystem::path& dir, const std::filesystem::path& scenario) {
  std::ifstream text(scenario);
  const std::string body((std::istreambuf_iterator<char>(text)), std::istreambuf_iterator<char>());
  std::smatch made;
  if (!std::regex_search(body, made, std::regex("#\\s+flange (contact-table [^\\n]*) -o (\\S+)")))
    return dir / "s1002_60e1.h5";
  const std::filesystem::path table = dir / made[2].str();
  if (!std::filesystem::exists(table)) Flange(made[1].str() + " -o " + table.string());
  return table;
}

}  // namespace flange::testing
