// Rail stiffness varying along the track (§1.4.2.4.1.1.1, Figure 1.175):
// per rail the vertical and the lateral stiffness of the massless rail
// against the arc length, linear between the points and held beyond them.
// A zero in the file stands for the run's constant value (Remark 2), also
// on the segments next to it.
#pragma once
#include <array>
#include <filesystem>

#include "flange/runtime/common/curve.h"

namespace flange::runtime {

struct RailStiffness {
  std::array<Curve, 2> vertical, lateral;  // [left, right] (N/m against m); empty: the constant
  bool empty() const { return vertical[0].empty() && vertical[1].empty() && lateral[0].empty() && lateral[1].empty(); }
  // at arc length s on rail side (0 left, 1 right), else fallback (N/m)
  double Vertical(int side, double s, double fallback) const;
  double Lateral(int side, double s, double fallback) const;
};

// Five columns: s (m), vertical left, vertical right, lateral left, lateral
// right (N/m, >= 0). Throws InputError naming the file and line.
RailStiffness ReadRailStiffnessFile(const std::filesystem::path& file);

}  // namespace flange::runtime
