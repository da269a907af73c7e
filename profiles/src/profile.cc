#include "flange/profiles/profile.h"

#include <cmath>

#include "flange/profiles/validate.h"

namespace flange {

Profile::Profile(ProfileData data, const SplineOptions& options) : data_(std::move(data)) {
  ValidateProfilePoints(data_.y_mm, data_.z_mm, data_.name);
  spline_ = SmoothingSpline(data_.y_mm, data_.z_mm, options.smoothing_mm3);
}

double Profile::Curvature(double y_mm) const {
  const SplineValue v = spline_.Evaluate(y_mm);
  return v.d2f / std::pow(1.0 + v.df * v.df, 1.5);
}

}  // namespace flange
