#include "cli_common.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"

namespace flange::cli {

int Guard(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "flange: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "flange: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "flange: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

void Warn(const std::string& option, const std::string& what) {
  std::cerr << "flange: warning: <command line>: " << option << ": " << what << "\n";
}

void PrintJson(const nlohmann::json& j) { std::cout << j.dump(2) << "\n"; }

std::string Fmt(double v, int decimals) { return FormatFixed(v, decimals); }

namespace {

void Collect(const CLI::App& app, std::vector<std::filesystem::path>* outputs,
             std::vector<std::filesystem::path>* inputs, bool writes_folder = false) {
  writes_folder = writes_folder || app.get_name() == "report" || app.get_name() == "sequence";
  for (const CLI::Option* o : app.get_options()) {
    if (o->count() == 0) continue;
    const bool output =
        ((o->check_name("-o") || o->check_name("--out") || o->check_name("--output")) && !writes_folder) ||
        o->check_name("--csv");
    for (const std::string& v : o->results()) {
      std::error_code ec;
      if (output) outputs->push_back(v);
      else if (std::filesystem::is_regular_file(v, ec)) inputs->push_back(v);
    }
  }
  // option groups (CLI11 keeps them as unnamed apps) belong to their command
  for (const CLI::App* group : app.get_subcommands([](const CLI::App* a) { return a->get_name().empty(); }))
    Collect(*group, outputs, inputs, writes_folder);
  for (const CLI::App* sub : app.get_subcommands()) Collect(*sub, outputs, inputs);
}

}  // namespace

void CheckCommandLineOutputs(const CLI::App& app) {
  std::vector<std::filesystem::path> outputs, inputs;
  Collect(app, &outputs, &inputs);
  CheckOutputPaths(outputs, inputs);
}

}  // namespace flange::cli
