// The cases of a scan: the full factorial of its factors (a parameter with
// the parameters zipped to it is one factor), the first factor varying
// slowest, numbered from 1; each case's overrides and the options of its
// prepared inputs.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "flange/scans/scan_file.h"

namespace flange::scans {

// One prepared input of a case: the command line after `flange`, and the
// file it makes in the scan folder's prepared/ (named by the key).
struct PreparedInput {
  std::string command;            // "contact-table"
  std::vector<std::string> args;  // {"--wheel", "s1002", "--inclination", "1:40"}
  std::string key;                // 16 hex digits over the command, the options and the files they name
  std::string file_name;          // "contact-table_<key>.h5"
  std::string sets;               // the scenario key it fills
};

struct ScanCase {
  int id = 0;                      // 1..
  std::vector<std::size_t> level;  // per parameter, the index of its value
  std::vector<std::string> sets;   // the --set overrides of the scenario (the scan's, then the case's)
  std::vector<PreparedInput> prepared;
  std::string key;  // 16 hex digits: changes with anything the case's results depend on
};

// At most this many cases (a scan that large is a mistake in its ranges).
inline constexpr std::size_t kMaxCases = 1000000;

// The cases in order. Relative file names among the prepared inputs'
// options are taken from `folder` (the scan file's) for their keys.
// Throws InputError (the scan file) for more than kMaxCases cases.
std::vector<ScanCase> ExpandCases(const ScanDefinition& d);

// FNV-1a, 64 bits, as 16 hex digits.
std::string HashHex(const std::string& bytes);

}  // namespace flange::scans
