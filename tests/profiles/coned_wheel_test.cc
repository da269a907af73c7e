// Tests for profiles/standard/coned_wheel: exact cone on the tread and the
// constructed flange, measured independently by flange_dimensions.
#include <gtest/gtest.h>

#include "flange/profiles/flange_dimensions.h"
#include "flange/profiles/profile.h"
#include "flange/profiles/standard.h"

namespace flange {
namespace {

TEST(ConedWheel, TreadIsAnExactCone) {
  for (const auto& [name, cone] : {std::pair{"cone20", 1.0 / 20}, std::pair{"cone40", 1.0 / 40}}) {
    const PiecewiseProfile p = StandardDefinition(name);
    for (double y = -55; y < 20; y += 1.3) {
      EXPECT_NEAR(p.Evaluate(y).f, -cone * y, 1e-12) << name;  // z = -lambda y
      EXPECT_NEAR(p.Evaluate(y).df, -cone, 1e-12);
    }
  }
}

TEST(ConedWheel, FlangeDimensionsOfTheConstruction) {
  // built for Sd 32.5 and Sh 28; measured from the sampled spline
  constexpr double kTol = 0.01;
  for (const char* name : {"cone20", "cone40"}) {
    const FlangeDimensions d = ComputeFlangeDimensions(Profile(MakeStandardProfile(name)));
    EXPECT_NEAR(d.sd_mm, 32.5, kTol) << name;
    EXPECT_NEAR(d.sh_mm, 28.0, kTol) << name;
    EXPECT_GT(d.qr_mm, 6.5);  // EN 15313 lower limit for qR
  }
}

}  // namespace
}  // namespace flange
