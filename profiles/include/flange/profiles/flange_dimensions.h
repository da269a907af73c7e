// Flange dimensions of a wheel profile per EN 15313 (SCW frame, mm):
//   Sh: flange height, from the running (measuring) circle level z(0) down
//       to the flange tip;
//   Sd: flange thickness, from the inner face of the wheel (y = 70 mm from
//       the running circle for EN 13715 profiles) to the flange flank at
//       10 mm below the running circle level;
//   qR: flange slope, horizontal distance from the Sd point to the flank
//       point 2 mm above the flange tip.
#pragma once

#include "flange/profiles/profile.h"

namespace flange {

struct FlangeDimensions {
  double sd_mm{};     // flange thickness
  double sh_mm{};     // flange height
  double qr_mm{};     // flange slope dimension
  double tip_y_mm{};  // flange tip position
  double tip_z_mm{};
};

struct FlangeReference {
  double inner_face_y_mm = 70.0;  // distance running circle -> inner face
  double sd_level_mm = 10.0;      // Sd measured this far below z(0)
  double qr_level_mm = 2.0;       // qR upper point this far above the tip
};

// Throws InputError naming the profile when it has no flange toward +y.
FlangeDimensions ComputeFlangeDimensions(const Profile& wheel, const FlangeReference& ref = {});

// Records Sd, Sh and qR (mm) of a wheel profile in its metadata
// (flange_sd_mm, flange_sh_mm, flange_qr_mm), or why they could not be
// found (flange_dimensions). Rails are left unchanged.
void AnnotateFlangeDimensions(ProfileData& wheel);

}  // namespace flange
