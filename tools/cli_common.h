// Shared pieces of the command-line tools: output helpers and the error
// boundary that turns exceptions into one-line messages and exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace flange::cli {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;    // malformed input or arguments
constexpr int kExitInternal = 3;    // a bug: unexpected exception

// Runs body(); InputError and invalid_argument become "flange: <message>"
// on stderr with kExitBadInput.
int Guard(const std::function<int()>& body);

// Prints JSON (pretty, one trailing newline) to stdout.
void PrintJson(const nlohmann::json& j);

std::string Fmt(double v, int decimals = 3);

}  // namespace flange::cli
