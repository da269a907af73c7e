// A results variable's path in words for legends and axis labels
// ("bodies/car_body/y_acceleration" -> "car body lateral acceleration",
// "wheelset1/left/Q" -> "wheelset 1 left vertical force Q"), from the
// results layout of docs/commands/run.md; a path it does not know is
// returned with its separators as spaces.
#pragma once
#include <string>

namespace flange::renders {

std::string VariableCaption(const std::string& path);

}  // namespace flange::renders
