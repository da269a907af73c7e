// Profiles from line segments and circle arcs (§1.4.1.1.2): a broken line
// given left to right, where chosen corners are replaced by circle arcs of
// a given radius tangent to both adjacent segments.
#pragma once

#include <vector>

#include "flange/profiles/piecewise.h"

namespace flange {

struct Vertex {
  double y_mm{};
  double z_mm{};
  double radius_mm{};  // arc radius replacing this corner; 0 = sharp corner (ends: 0)
};

// Throws std::invalid_argument when y does not increase, an arc does not fit
// between its neighbours, or a radius is negative.
PiecewiseProfile BuildLineArcProfile(const std::vector<Vertex>& vertices);

}  // namespace flange
