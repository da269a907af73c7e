// Internal: what a format reader hands to the common import steps.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flange/formats/profile_file.h"

namespace flange::import {

struct RawProfile {
  std::vector<double> y_mm;  // in the flange frame convention of `kind`, file order
  std::vector<double> z_mm;
  std::vector<std::size_t> line;    // source line of each point (1-based)
  std::optional<ProfileKind> kind;  // what the format says, if anything
  Metadata meta;                    // header fields kept from the file
  std::string format;               // e.g. "MiniProf .whl (new header)"
  bool orientation_known = false;   // the format fixes the axes' directions
  std::string name;                 // from the header, if any
};

// Reader entry points; `file` is used in messages. All throw InputError.
RawProfile ReadMiniProfWheel(const std::string& text, const std::string& file, double tape_offset_mm);
RawProfile ReadMiniProfRail(const std::string& text, const std::string& file);
RawProfile ReadMiniProfMpt(const std::string& text, const std::string& file, int index, std::optional<ProfileKind> kind,
                           double tape_offset_mm);
int CountMptProfiles(const std::string& text, const std::string& file);
RawProfile ReadSimpack(const std::string& text, const std::string& file);
RawProfile ReadPlainText(const std::string& text, const std::string& file);

// Shared: parse a data row's first `need` numbers; a leading '"' is
// ignored. Returns false on a non-numeric field among them.
bool ParseRow(std::string_view line, std::size_t need, double* out, std::string* bad);

}  // namespace flange::import
