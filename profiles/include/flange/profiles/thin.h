// Thinning a point list to a minimum step (§1.4.2.7.3, default 1 mm):
// steps much below 1 mm make measured profiles' derivatives saw-toothed
// (§1.4.1.1.1 Remark 1).
#pragma once

#include "flange/formats/profile_file.h"

namespace flange {

// Keeps the first point, then each point at least step_mm of arc length
// from the last kept one, and always the last point.
ProfileData ThinToStep(const ProfileData& profile, double step_mm);

}  // namespace flange
