// Tests for formats/path_selection: the [output] patterns over dataset paths.
#include "flange/formats/path_selection.h"

#include <gtest/gtest.h>

namespace flange::h5 {
namespace {

TEST(PathSelection, KeepsEverythingWithoutPatterns) {
  const PathSelection all;
  EXPECT_TRUE(all.KeepsAll());
  EXPECT_TRUE(all.Keeps("/wheelset1/left/Y"));
}

TEST(PathSelection, StarStaysWithinOneName) {
  // the example: every wheel's Y and every sensor series
  const PathSelection s({"wheelset*/*/Y", "sensors/*"}, {});
  EXPECT_TRUE(s.Keeps("/wheelset1/left/Y"));
  EXPECT_TRUE(s.Keeps("/wheelset12/right/Y"));
  EXPECT_FALSE(s.Keeps("/wheelset1/left/Q"));
  EXPECT_FALSE(s.Keeps("/wheelset1/left/tread/Y"));           // one level deeper: '*' does not cross '/'
  EXPECT_TRUE(s.Keeps("/sensors/car_body/accelerometer_y"));  // "sensors/*" matches the group above
  EXPECT_FALSE(s.Keeps("/bodies/car_body/y"));
}

TEST(PathSelection, AGroupKeepsWhatIsBelowIt) {
  const PathSelection s({"bodies"}, {});
  EXPECT_TRUE(s.Keeps("/bodies/wheelset_1/y_rate"));
  EXPECT_FALSE(s.Keeps("/bodies_extra/y"));  // a name, not a prefix of one
  EXPECT_FALSE(s.Keeps("/elements/primary/force_z"));
}

TEST(PathSelection, ExcludeWinsOverIncludeAndAlwaysOverBoth) {
  const PathSelection s({"wheelset1"}, {"*/*/tread", "*/*/flange", "time"}, {"time"});
  EXPECT_TRUE(s.Keeps("/wheelset1/left/Q"));
  EXPECT_FALSE(s.Keeps("/wheelset1/left/tread/normal_force"));
  EXPECT_FALSE(s.Keeps("/wheelset2/left/Q"));
  EXPECT_TRUE(s.Keeps("/time"));  // kept whatever the patterns say
  const PathSelection only_out({}, {"elements"});
  EXPECT_TRUE(only_out.Keeps("/wheelset1/left/Q"));
  EXPECT_FALSE(only_out.Keeps("/elements/primary/force_z"));
}

TEST(PathSelection, NamesThePatternsThatMatchNothing) {
  const PathSelection s({"wheelset*/*/Q", "wheelst*/*/Y"}, {"sensors", "bodies"});
  const std::vector<std::string> paths = {"/time", "/wheelset1/left/Q", "/sensors/car_body/x"};
  EXPECT_EQ(s.Unmatched(paths), (std::vector<std::string>{"wheelst*/*/Y", "bodies"}));
  EXPECT_TRUE(PathSelection().Unmatched(paths).empty());
}

TEST(PathSelection, NamesAnEmptyOrUnclosedPattern) {
  EXPECT_EQ(PathSelection::Problem({"sensors/*", "bodies"}), "");
  EXPECT_NE(PathSelection::Problem({"sensors", ""}).find("empty"), std::string::npos);
  EXPECT_NE(PathSelection::Problem({"wheelset[12/left"}).find("unclosed"), std::string::npos);
}

}  // namespace
}  // namespace flange::h5
