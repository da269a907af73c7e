#include "flange/runtime/track/rail_irregularities.h"

#include <cmath>
#include <stdexcept>

namespace flange::runtime {

RailIrregularities::RailIrregularities() = default;

RailIrregularities::RailIrregularities(const IrregularityFileData& d, double scale, double ramp_zero,
                                       double ramp_length) {
  if (!(ramp_zero >= 0.0) || !(ramp_length >= 0.0))
    throw std::invalid_argument("irregularities: the start ramp's lengths must be >= 0");
  n_ = d.s.size();
  if (n_ < 2) throw std::invalid_argument("irregularities: need at least 2 samples");
  s0_ = d.s.front();
  step_ = (d.s.back() - d.s.front()) / static_cast<double>(n_ - 1);
  if (!(step_ > 0.0)) throw std::invalid_argument("irregularities: s must increase");
  const std::vector<double>* ch[4] = {&d.vertical_left, &d.vertical_right, &d.lateral_left, &d.lateral_right};
  for (int c = 0; c < 4; ++c) {
    if (ch[c]->size() != n_) throw std::invalid_argument("irregularities: channels of different lengths");
    v_[static_cast<std::size_t>(c)] = *ch[c];
    std::vector<double>& v = v_[static_cast<std::size_t>(c)];
    for (std::size_t i = 0; i < n_; ++i) v[i] *= scale * StartRampWeight(d.s[i] - s0_, ramp_zero, ramp_length);
  }
}

RailOffsets RailIrregularities::At(double s) const {
  RailOffsets o;
  if (n_ < 2) return o;
  const double p = (s - s0_) / step_;
  if (p < 0.0 || p > static_cast<double>(n_ - 1)) return o;
  const std::size_t i = std::min(static_cast<std::size_t>(p), n_ - 2);
  const double u = p - static_cast<double>(i);
  // Hermite basis and its derivative (per unit u)
  const double h00 = (1.0 + 2.0 * u) * (1.0 - u) * (1.0 - u), h10 = u * (1.0 - u) * (1.0 - u);
  const double h01 = u * u * (3.0 - 2.0 * u), h11 = u * u * (u - 1.0);
  const double d00 = 6.0 * u * (u - 1.0), d10 = (1.0 - u) * (1.0 - 3.0 * u);
  const double d01 = -d00, d11 = u * (3.0 * u - 2.0);
  double val[4], slope[4];
  for (std::size_t c = 0; c < 4; ++c) {
    const std::vector<double>& v = v_[c];
    // central differences (one-sided at the ends), per sample
    const double m0 = i == 0 ? v[1] - v[0] : 0.5 * (v[i + 1] - v[i - 1]);
    const double m1 = i + 2 >= n_ ? v[i + 1] - v[i] : 0.5 * (v[i + 2] - v[i]);
    val[c] = h00 * v[i] + h10 * m0 + h01 * v[i + 1] + h11 * m1;
    slope[c] = (d00 * v[i] + d10 * m0 + d01 * v[i + 1] + d11 * m1) / step_;
  }
  o.z = {val[0], val[1]};
  o.y = {val[2], val[3]};
  o.z_slope = {slope[0], slope[1]};
  o.y_slope = {slope[2], slope[3]};
  return o;
}

}  // namespace flange::runtime
