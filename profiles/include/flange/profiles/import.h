// Import of measured and foreign profiles (§1.4.1.1.6-7): MiniProf .whl
// (old "MINIPROF ..." and new "#MINIWHEELPROF" headers), .ban/.BAN
// (key=value header), .mpt (INI sections, several profiles per file),
// SIMPACK .prw/.prr, flange .prf and plain two-column text (y z, mm).
//
// Every format is first brought into the flange frames by the conventions
// its header states (SCW for wheels, SCR for rails; see profile_file.h),
// then the transformations of §1.4.1.1.7 are applied (reflect, rotate,
// move), the part of the curve that is a function z(y) is kept, and the
// result is aligned to the reference frame: wheels so that the running
// circle point (y = 0) has z = 0; rails so that the head top on the symmetry
// axis is the origin. What was done is recorded in the profile's metadata.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "flange/formats/profile_file.h"

namespace flange {

enum class ImportFormat { kAuto, kMiniProfWheel, kMiniProfRail, kMiniProfMpt, kSimpack, kPrf, kText };

struct ImportOptions {
  ImportFormat format = ImportFormat::kAuto;  // kAuto: by extension, then by content
  std::optional<ProfileKind> kind;            // overrides the format's own kind
  // the kind the caller needs (a wheel for --wheel): a file whose format
  // says the other kind is refused; a format that does not say is read as it
  std::optional<ProfileKind> expected;
  int index = 1;  // profile number in multi-profile files (1-based)
  // Transformations of §1.4.1.1.7, applied in this order after the format's
  // own conventions: reflect y (y -> -y), reflect z (z -> -z), rotate about
  // x by rotate_rad (counter-clockwise with y right and z up), move.
  bool reflect_y = false;
  bool reflect_z = false;
  double rotate_rad = 0.0;
  double move_y_mm = 0.0;
  double move_z_mm = 0.0;
  bool align = true;                   // align to the reference frame (see above)
  double wheel_tape_offset_mm = 70.0;  // MiniProf wheels: running circle to inner face
  double thin_step_mm = 0.0;           // > 0: thin to this arc-length step (§1.4.2.7.3)
};

// Reads, converts and validates one profile. Throws InputError naming the
// file and line (or point) on malformed input.
ProfileData ImportProfile(const std::filesystem::path& file, const ImportOptions& options = {});

// Same, from text already in memory; `name` stands for the file in messages
// and decides the format by its extension when options.format is kAuto.
ProfileData ImportProfileText(const std::string& text, const std::string& name, const ImportOptions& options = {});

// Number of profiles in a file (1 for all formats but .mpt).
int CountProfiles(const std::filesystem::path& file);

const char* ToString(ImportFormat format);

}  // namespace flange
