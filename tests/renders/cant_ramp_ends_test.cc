// Tests for renders/src/cant_ramp_ends: where a track's cant ramps end.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flange/renders/figures.h"

namespace flange::renders {
namespace {

// a curve's cant: 0.1 m on the left rail, linear ramps over [50, 80] and
// [180, 210] m, sampled every 0.5 m; the optional parabolic arcs of length
// L round each kink symmetrically (as flange track's smoothing does)
std::vector<double> Cant(const std::vector<double>& s, double smoothing) {
  const double h = 0.1, k = h / 30.0;
  auto linear = [&](double x) {
    if (x <= 50.0 || x >= 210.0) return 0.0;
    if (x < 80.0) return k * (x - 50.0);
    if (x <= 180.0) return h;
    return h - k * (x - 180.0);
  };
  std::vector<double> c;
  for (double x : s) {
    double v = linear(x);
    if (smoothing > 0.0)
      for (const auto& [kink, sign] : {std::pair{50.0, 1.0}, {80.0, -1.0}, {180.0, -1.0}, {210.0, 1.0}}) {
        const double d = x - (kink - 0.5 * smoothing);
        // a parabola that takes the slope change over the arc: + k d^2 / (2 L) less the kink's part
        if (d > 0.0 && d < smoothing) v += sign * k * (d * d / (2.0 * smoothing) - std::max(0.0, x - kink));
      }
    c.push_back(v);
  }
  return c;
}

TEST(CantRampEnds, UnsmoothedKinksAreMarkedWhereTheyAre) {
  std::vector<double> s;
  for (int i = 0; i <= 520; ++i) s.push_back(0.5 * i);
  const std::vector<double> flat(s.size(), 0.0);
  const std::vector<double> ends = CantRampEnds(s, Cant(s, 0.0), flat);
  ASSERT_EQ(ends.size(), 4u);
  // exact: the kinks lie on samples
  EXPECT_DOUBLE_EQ(ends[0], 50.0);
  EXPECT_DOUBLE_EQ(ends[1], 80.0);
  EXPECT_DOUBLE_EQ(ends[2], 180.0);
  EXPECT_DOUBLE_EQ(ends[3], 210.0);
}

TEST(CantRampEnds, SmoothedEndsAreMarkedAtTheirArcsMiddle) {
  std::vector<double> s;
  for (int i = 0; i <= 520; ++i) s.push_back(0.5 * i);
  const std::vector<double> flat(s.size(), 0.0);
  const std::vector<double> ends = CantRampEnds(s, flat, Cant(s, 10.0));
  ASSERT_EQ(ends.size(), 4u);
  // the arc's slope changes over 10 m about the kink: its middle is the
  // kink, to a sample (0.5 m) for where the first and last change fall
  const double kinks[] = {50.0, 80.0, 180.0, 210.0};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(ends[static_cast<std::size_t>(k)], kinks[k], 0.5);
}

TEST(CantRampEnds, NoCantNoMarks) {
  const std::vector<double> s = {0.0, 1.0, 2.0, 3.0}, z(4, 0.0);
  EXPECT_TRUE(CantRampEnds(s, z, z).empty());
}

}  // namespace
}  // namespace flange::renders
