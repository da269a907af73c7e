// `flange profile ...`: list, standard, generate-rail, build, import, info.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace flange::cli {

class ProfileCommand {
 public:
  explicit ProfileCommand(CLI::App& parent);
  // Runs the selected subcommand; returns the exit code. Throws InputError
  // on bad input (the caller's Guard prints it).
  int Run();

 private:
  int List();
  int Standard();
  int GenerateRail();
  int Build();
  int Import();
  int Info();

  CLI::App* profile_{};
  CLI::App* list_{};
  CLI::App* standard_{};
  CLI::App* generate_{};
  CLI::App* build_{};
  CLI::App* import_{};
  CLI::App* info_{};

  bool json_{false};
  std::vector<std::string> names_;
  std::vector<std::string> inputs_;
  std::string output_;
  std::string out_dir_;
  double step_mm_{0.25};

  // generate-rail
  double r1_{300}, r2_{80}, r3_{13}, d_{20}, head_width_{74.35}, head_height_{37.5};
  std::string alpha_{"1:20"}, beta_{"0"};
  std::string rail_name_{"generated-rail"};

  // import
  std::string kind_;
  std::string index_{"1"};
  bool reflect_y_{false}, reflect_z_{false}, no_align_{false};
  std::string rotate_{"0"};
  std::vector<double> move_;
  double tape_offset_{70.0};
  double thin_{0.0};
};

}  // namespace flange::cli
