// Scenario files (TOML) for flange-run: the first step of the run pipeline.
//
// Read strictly (formats/toml_input.h): unknown sections and keys, values
// of the wrong type, quoted booleans, non-integers where counts are meant,
// NaN and infinities, and numbers outside their physical range are refused
// with one line naming the file, the line and the key. Input files must
// exist. The keys are documented once, in docs/commands/run.md.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "flange/runtime/run/scenario.h"

namespace flange::runtime {

// overrides: "section.key=value" (--set), applied before reading; paths
// given there are relative to the working directory, paths in the file to
// the file's folder. Throws InputError.
Scenario ReadScenario(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

}  // namespace flange::runtime
