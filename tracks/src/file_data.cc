#include "flange/tracks/file_data.h"

#include "flange/formats/text_fields.h"

namespace flange::tracks {

TrackFileData ToTrackFile(const TrackGeometry& g) {
  TrackFileData f;
  f.name = g.name;
  f.rail_distance_m = g.rail_distance;
  for (const SectionSummary& s : g.sections)
    f.sections += s.type + " at " + FormatFixed(s.start, 3) + " m, " + FormatFixed(s.length, 3) + " m" +
                  (s.detail.empty() ? "" : ": " + s.detail) + "\n";
  f.s = g.s;
  f.x = g.x;
  f.y = g.y;
  f.z = g.z;
  f.heading = g.heading;
  f.curvature = g.curvature;
  f.cant_left = g.cant_left;
  f.cant_right = g.cant_right;
  f.widening = g.widening;
  f.grade = g.grade;
  f.friction_left_running = g.friction_left_running;
  f.friction_left_flange = g.friction_left_flange;
  f.friction_right_running = g.friction_right_running;
  f.friction_right_flange = g.friction_right_flange;
  f.friction_angle_from = g.friction_angle_from;
  f.friction_angle_to = g.friction_angle_to;
  f.kink_s = g.kink_s;
  f.kink_angle = g.kink_angle;
  for (const auto& c : g.curves) {
    f.curve_start.push_back(c.start);
    f.curve_end.push_back(c.end);
    f.curve_radius.push_back(c.radius);
    f.curve_cant.push_back(c.cant);
    f.curve_widening.push_back(c.widening);
    f.curve_balance_speed.push_back(c.balance_speed);
    f.curve_right.push_back(c.right ? 1.0 : 0.0);
  }
  return f;
}

IrregularityFileData ToIrregularityFile(const IrregularityChannels& c) {
  IrregularityFileData d;
  d.s = c.s;
  d.vertical_left = c.vertical_left;
  d.vertical_right = c.vertical_right;
  d.lateral_left = c.lateral_left;
  d.lateral_right = c.lateral_right;
  return d;
}

}  // namespace flange::tracks
