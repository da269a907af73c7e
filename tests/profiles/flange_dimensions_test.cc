// Tests for profiles/flange_dimensions on a profile with known geometry.
#include "flange/profiles/flange_dimensions.h"

#include <gtest/gtest.h>

#include "flange/formats/error.h"
#include "flange/profiles/line_arc.h"

namespace flange {
namespace {

TEST(FlangeDimensions, TrapezoidFlangeClosedForm) {
  // flat tread z = 0, flank at 45 deg from (30, 0) down to the tip at
  // (60, -30), then back up: Sh = 30, the flank reaches z = -10 at y = 40
  // (Sd = 70 - 40 = 30) and z = -28 at y = 58 (qR = 18).
  ProfileData d;
  d.name = "trapezoid";
  d.kind = ProfileKind::kWheel;
  BuildLineArcProfile({{-50, 0, 0}, {30, 0, 0}, {60, -30, 0}, {68, 2, 0}}).Sample(0.05, d.y_mm, d.z_mm);
  const FlangeDimensions f = ComputeFlangeDimensions(Profile(d));
  constexpr double kTol = 0.01;  // the interpolating spline overshoots a sharp corner by ~4 um
  EXPECT_NEAR(f.sh_mm, 30.0, kTol);
  EXPECT_NEAR(f.sd_mm, 30.0, kTol);
  EXPECT_NEAR(f.qr_mm, 18.0, kTol);
  EXPECT_NEAR(f.tip_y_mm, 60.0, 0.05);
}

TEST(FlangeDimensions, RailOrFlangelessProfileIsRejected) {
  ProfileData d;
  d.name = "flat";
  d.kind = ProfileKind::kWheel;
  d.y_mm = {-10, -5, 0, 5, 10};
  d.z_mm = {0, 0, 0, 0, 0};
  EXPECT_THROW(ComputeFlangeDimensions(Profile(d)), InputError);
  d.kind = ProfileKind::kRail;
  EXPECT_THROW(ComputeFlangeDimensions(Profile(d)), InputError);
}

}  // namespace
}  // namespace flange
