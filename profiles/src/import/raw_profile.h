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

// A profile point lies within this of the file's origin, mm, in every
// format's own frame and after its unit conversion: a wheel or rail profile
// spans under 200 mm, so a larger figure is a damaged file.
inline constexpr double kMaxProfileCoordinateMm = 1000.0;
// Fields a data row may hold when its format names no columns.
inline constexpr std::size_t kMaxRowFields = 8;

// Shared: parse a data row's first `need` numbers; a leading '"' is
// ignored. Returns false (and says why in *bad) on a non-numeric field among
// them or on more than max_fields fields.
bool ParseRow(std::string_view line, std::size_t need, double* out, std::string* bad, std::size_t max_fields);

}  // namespace flange::import
