// Line/arc profile specification file (TOML) for `flange profile build`:
//
//   name = "my-wheel"
//   kind = "wheel"                  # wheel | rail
//   source = "drawing 1234 rev B"   # optional
//   step_mm = 0.25                  # optional sampling step (arc length)
//   points = [[-60, 1.5], [30, -0.75], [45, -28], [69, -8]]   # broken line, mm
//   radii  = [0, 12, 14, 0]         # optional arc radius at each corner
#pragma once

#include <filesystem>

#include "flange/formats/profile_file.h"

namespace flange {

// Throws InputError naming the file and the offending key or point.
ProfileData BuildProfileFromSpec(const std::filesystem::path& file);

}  // namespace flange
