// The argument parser's errors in the one form every flange command uses,
// "<program>: <command line>: <command>: <what> (see <command> --help)",
// with a "did you mean ...?" for a misspelt option or command: shared by
// flange, flange-run and flange-scan.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace flange::cli {

// The one-line message for a parse error of `root` (after parse threw `e`),
// without the trailing newline; args: the command line's words after the
// program's name (for a misspelt command).
std::string ParseErrorLine(const std::string& program, const CLI::App& root, const CLI::ParseError& e,
                           const std::vector<std::string>& args = {});

}  // namespace flange::cli
