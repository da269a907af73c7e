// Tests for renders/src/variable_caption: results paths in words, as the
// figures' legends and axis labels show them (the layout of
// docs/commands/run.md, "Results").
#include "variable_caption.h"

#include <gtest/gtest.h>

namespace flange::renders {
namespace {

TEST(VariableCaption, BodiesSensorsWheelsElementsInWords) {
  EXPECT_EQ(VariableCaption("bodies/car_body/y_acceleration"), "car body lateral acceleration");
  EXPECT_EQ(VariableCaption("/bodies/wheelset_1/y"), "wheelset 1 lateral displacement");
  EXPECT_EQ(VariableCaption("bodies/bogie_1/roll_rate"), "bogie 1 roll rate");
  EXPECT_EQ(VariableCaption("bodies/car_body/z_rate"), "car body vertical velocity");
  EXPECT_EQ(VariableCaption("sensors/car_body_centre/accelerometer_y"),
            "car body centre lateral accelerometer reading");
  EXPECT_EQ(VariableCaption("sensors/car_body_centre/acceleration_z"), "car body centre vertical acceleration");
  EXPECT_EQ(VariableCaption("wheelset1/left/Q"), "wheelset 1 left vertical force Q");
  EXPECT_EQ(VariableCaption("wheelset12/right/L_over_V"), "wheelset 12 right Y/Q");
  EXPECT_EQ(VariableCaption("wheelset2/left/flange/creep_force_y"), "wheelset 2 left flange lateral creep force");
  EXPECT_EQ(VariableCaption("elements/primary_wheelset_1_left/force_z"), "primary wheelset 1 left vertical force");
  EXPECT_EQ(VariableCaption("stages/secondary/vertical_force"), "secondary vertical force");
  EXPECT_EQ(VariableCaption("control_force"), "speed controller force");
}

TEST(VariableCaption, UnknownPathsKeepTheirWords) {
  EXPECT_EQ(VariableCaption("couplers/front/force_x"), "couplers front force x");
  EXPECT_EQ(VariableCaption("something_new"), "something new");
}

}  // namespace
}  // namespace flange::renders
