// Track irregularities under the wheels (§1.2.2, §1.4.1.2): each rail's
// lateral and vertical displacement from its ideal position against the arc
// length s, from an irregularity file. Between the file's uniform samples
// the values follow a cubic Hermite curve with central-difference slopes
// (Catmull-Rom), so the rail slopes, which give the rail's velocity v dz/ds
// under a moving wheel, are continuous. Zero before the first and after the
// last sample. Immutable; lookups never allocate.
#pragma once
#include <array>
#include <vector>

#include "flange/formats/irregularity_file.h"

namespace flange::runtime {

struct RailOffsets {
  // [0 left, 1 right]; y + to the left, z + up (m), their slopes d/ds (1)
  // and their rates d/dt at a fixed place (m/s: rails moved in time, a
  // shaker rig; 0 for irregularities)
  std::array<double, 2> y{}, z{}, y_slope{}, z_slope{}, y_rate{}, z_rate{};
};

class RailIrregularities {
 public:
  RailIrregularities();  // none
  // scale multiplies every channel (1 = as in the file); ramp_zero and
  // ramp_length (m) fade them in from the file's first sample as the start
  // ramp of §1.2.1.5 does (0 and 0: as in the file).
  RailIrregularities(const IrregularityFileData& d, double scale, double ramp_zero = 0.0, double ramp_length = 0.0);
  RailOffsets At(double s) const;
  bool empty() const { return n_ == 0; }
  double start() const { return s0_; }
  double end() const { return s0_ + step_ * static_cast<double>(n_ > 0 ? n_ - 1 : 0); }

 private:
  double s0_ = 0, step_ = 0;
  std::size_t n_ = 0;
  // channels: vertical left, vertical right, lateral left, lateral right
  std::array<std::vector<double>, 4> v_;
};

}  // namespace flange::runtime
