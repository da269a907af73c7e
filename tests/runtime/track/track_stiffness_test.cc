// Tests of the programmed rail stiffness and damping (track_stiffness.h):
// each channel's expression of s, 0 where none is given, copies that
// evaluate on their own, and the refusals naming the channel.
#include "flange/runtime/track/track_stiffness.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange::runtime {
namespace {

TEST(ProgrammedTrackStiffness, EachChannelIsItsExpressionOfTheArcLength) {
  std::array<std::string, ProgrammedTrackStiffness::kChannels> e;
  e[0] = "4.4e7 * (1 + 0.5 * sin(2 * pi * s / 10))";  // vertical left
  e[3] = "s > 100 ? 0.9e7 : 1.8e7";                   // lateral right
  e[6] = "1e5 + s";                                   // lateral damping left
  const ProgrammedTrackStiffness p = ProgrammedTrackStiffness::FromExpressions(e);
  ASSERT_FALSE(p.empty());
  std::array<double, ProgrammedTrackStiffness::kChannels> v;
  p.At(2.5, &v);
  EXPECT_DOUBLE_EQ(v[0], 4.4e7 * 1.5);
  EXPECT_EQ(v[1], 0.0);  // not given: the constants
  EXPECT_EQ(v[3], 1.8e7);
  EXPECT_EQ(v[6], 1e5 + 2.5);
  const ProgrammedTrackStiffness copy = p;  // compiles its own
  copy.At(150.0, &v);
  EXPECT_EQ(v[3], 0.9e7);
  p.At(0.0, &v);
  EXPECT_DOUBLE_EQ(v[0], 4.4e7);
  EXPECT_TRUE(ProgrammedTrackStiffness::FromExpressions({}).empty());
}

TEST(ProgrammedTrackStiffness, RefusesWhatDoesNotParseOrIsNotFinite) {
  auto why = [](std::size_t channel, const std::string& text) {
    std::array<std::string, ProgrammedTrackStiffness::kChannels> e;
    e[channel] = text;
    try {
      (void)ProgrammedTrackStiffness::FromExpressions(e);
    } catch (const std::invalid_argument& x) {
      return std::string(x.what());
    }
    return std::string();
  };
  EXPECT_NE(why(1, "2e7 +").find("right_z = '2e7 +'"), std::string::npos);
  EXPECT_NE(why(4, "v").find("damping_left_z"), std::string::npos);  // s is its only variable
  EXPECT_NE(why(2, "1 / s").find("not finite at s = 0"), std::string::npos);
}

}  // namespace
}  // namespace flange::runtime
