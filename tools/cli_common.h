// Shared pieces of the command-line tools: output helpers and the error
// boundary that turns exceptions into one-line messages and exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_units.h"

namespace flange::cli {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;  // malformed input or arguments
constexpr int kExitInternal = 3;  // a bug: unexpected exception

// Runs body(); InputError and invalid_argument become "flange: <message>"
// on stderr with kExitBadInput.
int Guard(const std::function<int()>& body);

// Prints JSON (pretty, one trailing newline) to stdout.
void PrintJson(const nlohmann::json& j);

std::string Fmt(double v, int decimals = 3);

// A legal value that is most likely a mistake (a unit, a form): one line
// "flange: warning: <command line>: <option>: <what>" on stderr; the
// command goes on.
void Warn(const std::string& option, const std::string& what);

// Refuses, before any work, outputs that are inputs of the command, named
// twice, or in a missing or read-only folder (formats/atomic_file.h), for
// the parsed command line as a whole: the file outputs
// (-o/--out/--output of a command that writes one file, and --csv) against
// every other argument that names an existing file. Commands that write folders
// (report, render sequence, --out-dir) check theirs themselves.
void CheckCommandLineOutputs(const CLI::App& app);

}  // namespace flange::cli
