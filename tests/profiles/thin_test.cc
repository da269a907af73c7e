// Tests for profiles/thin.
#include "flange/profiles/thin.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange {
namespace {

TEST(Thin, KeepsEndsAndMinimumStep) {
  ProfileData d;
  for (int i = 0; i <= 1000; ++i) {
    d.y_mm.push_back(0.05 * i);
    d.z_mm.push_back(std::sin(0.05 * i));
  }
  const ProfileData t = ThinToStep(d, 1.0);
  EXPECT_EQ(t.y_mm.front(), 0.0);
  EXPECT_EQ(t.y_mm.back(), 50.0);
  for (std::size_t i = 1; i + 1 < t.y_mm.size(); ++i) {
    EXPECT_GE(std::hypot(t.y_mm[i] - t.y_mm[i - 1], t.z_mm[i] - t.z_mm[i - 1]), 1.0);
    // never more than one input step beyond the target
    EXPECT_LT(std::hypot(t.y_mm[i] - t.y_mm[i - 1], t.z_mm[i] - t.z_mm[i - 1]), 1.0 + 0.071);
  }
  EXPECT_EQ(t.meta.Get("thinned_step_mm").substr(0, 3), "1.0");
}

}  // namespace
}  // namespace flange
