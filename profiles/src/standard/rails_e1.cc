// 60E1 (UIC60) and 54E1 (UIC54) rail heads, EN 13674-1: crown R300, R80,
// gauge corner R13 and a 1:20 flank. The head is built with the rail
// generator of §1.4.1.1.4; its width and height are set so that the flank
// passes the nominal half head width at the gauge point 14 mm below the
// crown (EN 13848-1), which fixes the R80/R13 tangent points.
#include <cmath>

#include "flange/profiles/rail_generator.h"
#include "flange/profiles/standard.h"

namespace flange {
namespace {
constexpr double kGaugePointDepthMm = 14.0;

RailParameters E1Head(double head_width_mm, double flank_end_depth_mm) {
  RailParameters p;
  p.r1_mm = 300.0;
  p.r2_mm = 80.0;
  p.r3_mm = 13.0;
  p.d_mm = 20.0;  // R300 spans |y| <= 10 mm
  p.alpha = std::atan(1.0 / 20.0);
  p.beta = 0.0;  // the profile stops at the end of the flank
  p.D_mm = head_width_mm + 2.0 * (flank_end_depth_mm - kGaugePointDepthMm) * std::tan(p.alpha);
  p.H_mm = flank_end_depth_mm;
  return p;
}
}  // namespace

PiecewiseProfile Rail60E1Definition() { return BuildRail(E1Head(72.0, 37.5)); }

PiecewiseProfile Rail54E1Definition() { return BuildRail(E1Head(70.0, 36.0)); }

}  // namespace flange
