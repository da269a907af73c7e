// Tests for runtime/rack_sections: a cog railway's rack in sections with
// entry and exit pieces (the depth of mesh against its smooth step), the
// refusals, and a rack pinion's mesh from the nearest tooth gap.
#include "flange/runtime/track/rack_sections.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "flange/runtime/vehicle/gear.h"

namespace flange::runtime {
namespace {

std::string ErrorOf(std::vector<RackSections::Section> s, double entry) {
  try {
    (void)RackSections(std::move(s), entry, 1e6);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RackSections, DepthOfMeshRisesOverTheEntryAndFallsOverTheExit) {
  // two sections, entries of 2 m: the depth is 3u^2 - 2u^3 of the fraction
  // u of the entry passed (0.15625 at a quarter, 0.5 halfway, exact in
  // binary), 1 between entry and exit, the mirror image over the exit, and
  // 0 off the rack and between the sections
  const RackSections r({{10.0, 30.0}, {50.0, 60.0}}, 2.0, 1e6);
  EXPECT_FALSE(r.everywhere());
  for (double s : {-5.0, 9.0, 10.0, 30.0, 40.0, 49.999, 60.0, 1e4}) EXPECT_EQ(r.Engagement(s), 0.0) << s;
  EXPECT_DOUBLE_EQ(r.Engagement(10.5), 0.15625);
  EXPECT_DOUBLE_EQ(r.Engagement(11.0), 0.5);
  EXPECT_DOUBLE_EQ(r.Engagement(11.5), 0.84375);
  for (double s : {12.0, 20.0, 28.0, 52.0, 55.0, 58.0}) EXPECT_EQ(r.Engagement(s), 1.0) << s;
  EXPECT_DOUBLE_EQ(r.Engagement(29.5), 0.15625);
  EXPECT_DOUBLE_EQ(r.Engagement(59.0), 0.5);
  // smooth: the slope at the entry's two ends is zero, so the force comes
  // on without a kink (a difference over 1 mm at each end below 3e-6)
  EXPECT_LT(r.Engagement(10.001), 3e-6);
  EXPECT_GT(r.Engagement(11.999), 1.0 - 3e-6);
  // without sections the rack runs the whole length
  const RackSections all;
  EXPECT_TRUE(all.everywhere());
  EXPECT_EQ(all.Engagement(-1e6), 1.0);
}

TEST(RackSections, RefusesSectionsOutOfOrderOrTooShort) {
  EXPECT_NE(ErrorOf({}, 2.0).find("at least one section"), std::string::npos);
  EXPECT_NE(ErrorOf({{10.0, 30.0}}, 0.0).find("entry length must be > 0"), std::string::npos);
  EXPECT_NE(ErrorOf({{30.0, 10.0}}, 2.0).find("rack section 1 [30, 10] must run forward"), std::string::npos);
  EXPECT_NE(ErrorOf({{10.0, 30.0}, {25.0, 40.0}}, 2.0).find("rack section 2 [25, 40] must begin after"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{10.0, 30.0}, {30.0, 40.0}}, 2.0).find("must begin after"), std::string::npos);
  EXPECT_NE(ErrorOf({{10.0, 13.0}}, 2.0).find("shorter than its entry and exit (2 x 2 m)"), std::string::npos);
  EXPECT_EQ(ErrorOf({{10.0, 14.0}}, 2.0), "");
}

TEST(RackSections, APinionMeshesInTheNearestToothGap) {
  // the approach is taken from the nearest gap of the 100 mm pitch: a pinion
  // 38 mm ahead of a gap meshes there, 62 mm ahead meshes 38 mm behind the
  // next; a gear (not a rack) keeps its approach as it is
  Gear g = Gear::Rack(0, {0.0, 0.0, 0.46}, 0.382);
  g.stiffness = 2e8;
  EXPECT_EQ(g.tooth_pitch, 0.1);
  EXPECT_EQ(g.Problem(), "");
  EXPECT_NEAR(g.Meshed(0.038), 0.038, 1e-15);
  EXPECT_NEAR(g.Meshed(0.062), -0.038, 1e-15);
  EXPECT_NEAR(g.Meshed(-0.3004), -4e-4, 1e-15);
  EXPECT_EQ(g.Meshed(1e-4), 1e-4);  // exact within half a pitch: a continuous rack's runs as before
  Gear plain;
  plain.tooth_pitch = 0.1;
  EXPECT_EQ(plain.Meshed(0.062), 0.062);
  g.tooth_pitch = 3.0;  // beyond the pinion's pitch circle, 2.4 m
  EXPECT_NE(g.Problem().find("tooth pitch must exceed its backlash and be at most"), std::string::npos);
  g.tooth_pitch = 1e-4;
  g.backlash = 2e-4;
  EXPECT_NE(g.Problem().find("tooth pitch must exceed its backlash"), std::string::npos);
}

}  // namespace
}  // namespace flange::runtime
