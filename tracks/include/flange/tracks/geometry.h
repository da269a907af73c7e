// Sampled track geometry built from a layout: what the track file holds
// and the runtime interpolates. Arrays are per sample along the track.
#pragma once
#include <string>
#include <vector>

#include "flange/tracks/layout.h"

namespace flange::tracks {

struct CurveSummary {
  double start = 0, end = 0;  // s range including transitions (m)
  double radius = 0;          // m
  double cant = 0;            // outer rail (m)
  bool right = true;
  double widening = 0;       // m
  double balance_speed = 0;  // m/s
};

struct SectionSummary {
  std::string type;    // tangent, curve, switch, points
  double start = 0;    // m
  double length = 0;   // m
  std::string detail;  // derived values (e.g. switch lengths)
};

struct TrackGeometry {
  std::string name;
  double rail_distance = 1.5;
  std::vector<double> s;           // distance along the centre line (m)
  std::vector<double> x, y, z;     // centre line position (m), base frame: X ahead, Y left, Z up
  std::vector<double> heading;     // angle of the tangent from X (rad), + to the left
  std::vector<double> curvature;   // 1/m, + for left curves
  std::vector<double> cant_left;   // elevation of the left rail (m)
  std::vector<double> cant_right;  // elevation of the right rail (m)
  std::vector<double> widening;    // gauge widening (m), half on each rail
  std::vector<double> grade;       // dz/ds
  std::vector<double> friction_left_running, friction_left_flange;
  std::vector<double> friction_right_running, friction_right_flange;
  std::vector<double> friction_angle_from, friction_angle_to;  // rad
  std::vector<double> kink_s, kink_angle;                      // heading jumps (switch points), m and rad
  std::vector<CurveSummary> curves;
  std::vector<SectionSummary> sections;
  double length() const { return s.empty() ? 0.0 : s.back(); }
  double min_radius() const;  // smallest |1/curvature| (inf on a straight track)
  double max_cant() const;    // largest |cant_left - cant_right|
};

// Throws std::invalid_argument naming the section (1-based) on bad input.
TrackGeometry BuildTrack(const TrackLayout& layout);

}  // namespace flange::tracks
