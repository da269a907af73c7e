#include "flange/runtime/common/curve.h"

#include <algorithm>

namespace flange::runtime {

double Curve::At(double v) const {
  if (x.empty()) return 0.0;
  if (x.size() == 1) return y.front();
  if (hold && v <= x.front()) return y.front();
  if (hold && v >= x.back()) return y.back();
  // the segment containing v, or the end segment it continues
  const auto it = std::upper_bound(x.begin() + 1, x.end() - 1, v);
  const std::size_t i = static_cast<std::size_t>(it - x.begin()) - 1;
  return y[i] + (y[i + 1] - y[i]) * (v - x[i]) / (x[i + 1] - x[i]);
}

bool Curve::Increasing() const {
  if (x.size() < 2) return false;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (!(y[i] > y[i - 1])) return false;
  return true;
}

double Curve::Inverse(double v) const {
  // the segment whose y range holds v, or the end segment it continues
  const auto it = std::upper_bound(y.begin() + 1, y.end() - 1, v);
  const std::size_t i = static_cast<std::size_t>(it - y.begin()) - 1;
  return x[i] + (x[i + 1] - x[i]) * (v - y[i]) / (y[i + 1] - y[i]);
}

bool Curve::IsValid(std::string* why) const {
  if (x.size() != y.size()) {
    *why = "a characteristic needs one force per abscissa";
    return false;
  }
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1])) {
      *why = "a characteristic's abscissae must increase";
      return false;
    }
  return true;
}

}  // namespace flange::runtime
