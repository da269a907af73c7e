// [rail_motion]: rails moved by expressions or a point list (rail_motion.h);
// [track_stiffness]: the rails' stiffness and damping as expressions of s
// (track_stiffness.h)
#include <array>
#include <stdexcept>

#include "flange/formats/column_file.h"
#include "scenario_sections.h"

namespace flange::runtime::scenario_file {

void ReadRailMotionSection(Table t, const ScenarioPaths& paths, Scenario* s) {
  if (!t.present()) return;
  std::array<std::string, 4> expressions;
  bool any = false;
  for (std::size_t c = 0; c < 4; ++c) {
    expressions[c] = t.String(RailMotion::kNames[c], "");
    if (t.Has(RailMotion::kNames[c]) && expressions[c].empty())
      t.Fail(RailMotion::kNames[c], "empty " + t.Name(RailMotion::kNames[c]));
    any = any || !expressions[c].empty();
  }
  const std::filesystem::path points = paths.Input(t, "file");
  const bool over_time = t.Enum("axis", true, {{"time", true}, {"position", false}});
  if (!points.empty() && any)
    t.Fail("file", "rail_motion: give the expressions (left_z ...) or a point file, not both");
  if (points.empty() && !any)
    t.Fail("", "rail_motion needs left_z, right_z, left_y or right_y (expressions of t, s and wheelset) or a file");
  if (points.empty() && t.Has("axis")) t.Fail("axis", "rail_motion.axis is for a point file");
  if (any) {
    try {
      s->rail_motion = RailMotion::FromExpressions(expressions);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      t.Fail(what.substr(0, what.find(' ')), std::string("rail_motion.") + what);
    }
  } else {
    // x, then the displacements (m) of the left and right rail, vertical
    // and lateral
    std::vector<std::vector<double>> c = ReadColumnFile(points, 5);
    try {
      s->rail_motion = RailMotion::FromPoints(over_time, std::move(c[0]), {c[1], c[2], c[3], c[4]});
    } catch (const std::invalid_argument& e) {
      t.Fail("file", points.string() + ": " + e.what());
    }
  }
  t.Done();
}

void ReadTrackStiffnessSection(Table t, Scenario* s) {
  if (!t.present()) return;
  std::array<std::string, ProgrammedTrackStiffness::kChannels> expressions;
  bool any = false;
  for (std::size_t c = 0; c < expressions.size(); ++c) {
    const char* key = ProgrammedTrackStiffness::kNames[c];
    expressions[c] = t.String(key, "");
    if (t.Has(key) && expressions[c].empty()) t.Fail(key, "empty " + t.Name(key));
    any = any || !expressions[c].empty();
  }
  if (!any)
    t.Fail("",
           "track_stiffness needs left_z, right_z, left_y, right_y (N/m) or damping_left_z ... (N s/m), "
           "expressions of s");
  try {
    s->track_stiffness = ProgrammedTrackStiffness::FromExpressions(expressions);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    t.Fail(what.substr(0, what.find(' ')), std::string("track_stiffness.") + what);
  }
  t.Done();
}

}  // namespace flange::runtime::scenario_file
