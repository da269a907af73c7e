// Coned wheel profiles (1:20 wagon wheel, 1:40 wheel): a straight conical
// tread, a root arc, a 70 degree flank, a rounded flange tip and the back of
// the flange, built with the line/arc builder of §1.4.1.1.2. The flank is
// placed so that Sd = 32.5 mm and the tip so that Sh = 28 mm (the nominal
// flange of EN 13715 profiles, measured per EN 15313).
#include <cmath>
#include <stdexcept>

#include "flange/profiles/line_arc.h"
#include "flange/profiles/standard.h"

namespace flange {
namespace {
constexpr double kInnerFaceY = 70.0;  // mm from the running circle
constexpr double kSd = 32.5, kSh = 28.0;
constexpr double kFlankAngleDeg = 70.0;
constexpr double kRootRadius = 12.0;
constexpr double kBackAngleDeg = 65.0;

std::vector<Vertex> Vertices(double cone, double tip_radius) {
  const double kf = std::tan(kFlankAngleDeg * M_PI / 180.0);
  const double kb = std::tan(kBackAngleDeg * M_PI / 180.0);
  const double y_sd = kInnerFaceY - kSd;  // flank passes (y_sd, -10)
  const double y_back = 69.0, z_back = -8.0;
  // tread z = -cone y meets flank z = -10 - kf (y - y_sd)
  const double y1 = (kf * y_sd - 10.0) / (kf - cone);
  // flank meets back line z = z_back - kb (y_back - y)
  const double y2 = (kf * y_sd - 10.0 - z_back + kb * y_back) / (kf + kb);
  return {{-60.0, 60.0 * cone, 0.0},
          {y1, -cone * y1, kRootRadius},
          {y2, -10.0 - kf * (y2 - y_sd), tip_radius},
          {y_back, z_back, 0.0}};
}

double TipZ(const PiecewiseProfile& p) {
  double zmin = INFINITY;
  for (const Section& s : p.sections()) {
    if (s.type == Section::Type::kArc && s.branch < 0) zmin = std::min(zmin, s.cz - s.radius);
  }
  return zmin;
}
}  // namespace

PiecewiseProfile ConedWheelDefinition(double cone) {
  if (!(cone > 0.0 && cone < 0.2)) throw std::invalid_argument("coned wheel: cone must be in (0, 0.2)");
  // tip radius such that the lowest point is Sh below the running circle
  double lo = 0.5, hi = 40.0;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    bool deeper = false;
    try {
      deeper = TipZ(BuildLineArcProfile(Vertices(cone, mid))) < -kSh;
    } catch (const std::invalid_argument&) {
      deeper = false;  // the arc no longer fits: too large
    }
    if (deeper) lo = mid;
    else hi = mid;
  }
  return BuildLineArcProfile(Vertices(cone, 0.5 * (lo + hi)));
}

}  // namespace flange
