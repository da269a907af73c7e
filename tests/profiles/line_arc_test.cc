// Tests for profiles/line_arc: corners replaced by tangent arcs.
#include "flange/profiles/line_arc.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flange {
namespace {

TEST(LineArc, RightAngleCornerHasTangentLengthEqualToRadius) {
  // 90 degree turn: tangent length r tan(45 deg) = r (closed form)
  const PiecewiseProfile p = BuildLineArcProfile({{-10, 10, 0}, {0, 0, 0}, {10, 10, 0}});
  const PiecewiseProfile q = BuildLineArcProfile({{-10, 10, 0}, {0, 0, 4.0}, {10, 10, 0}});
  ASSERT_EQ(q.sections().size(), 3u);
  const Section& arc = q.sections()[1];
  EXPECT_NEAR(arc.y0, -4.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(arc.y1, 4.0 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(arc.branch, -1);  // valley: centre above, lower half circle
  // lowest point: centre at distance r sqrt(2) above the corner, minus r
  EXPECT_NEAR(q.Evaluate(0).f, 4.0 * std::sqrt(2.0) - 4.0, 1e-12);
  EXPECT_NEAR(p.Evaluate(0).f, 0.0, 1e-12);
  // tangency at both ends of the arc
  EXPECT_NEAR(q.sections()[0].Evaluate(arc.y0).df, arc.Evaluate(arc.y0).df, 1e-9);
  EXPECT_NEAR(q.sections()[2].Evaluate(arc.y1).df, arc.Evaluate(arc.y1).df, 1e-9);
}

TEST(LineArc, RejectsArcsThatDoNotFitAndBadOrder) {
  EXPECT_THROW(BuildLineArcProfile({{-1, 1, 0}, {0, 0, 50}, {1, 1, 0}}), std::invalid_argument);
  EXPECT_THROW(BuildLineArcProfile({{0, 0, 0}, {0, 1, 0}}), std::invalid_argument);
  EXPECT_THROW(BuildLineArcProfile({{0, 0, 1}, {1, 1, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace flange
