// A wheel or rail profile: points in mm in the profile's own frame (SCW for
// wheels, §1.1.3.5; SCR for rails, §1.2.1.1) and a smoothing spline that
// gives z, dz/dy, d2z/dy2 and curvature anywhere on it. Smooth curvature is
// what contact geometry and FASTSIM need (§1.4.1.1.1 Remark 2).
#pragma once

#include <string>

#include "flange/formats/profile_file.h"
#include "flange/profiles/smoothing_spline.h"

namespace flange {

struct SplineOptions {
  // Reinsch smoothing weight lambda in mm^3 (0 = interpolate the points).
  double smoothing_mm3 = 0.0;
};

class Profile {
 public:
  // Validates the points (see validate.h) and fits the spline.
  explicit Profile(ProfileData data, const SplineOptions& options = {});

  const ProfileData& data() const { return data_; }
  const std::string& name() const { return data_.name; }
  ProfileKind kind() const { return data_.kind; }
  std::size_t size() const { return data_.y_mm.size(); }
  double y_min() const { return data_.y_mm.front(); }  // mm
  double y_max() const { return data_.y_mm.back(); }   // mm

  // Spline value and derivatives at y (mm): z in mm, dz/dy, d2z/dy2 in 1/mm.
  SplineValue Evaluate(double y_mm) const { return spline_.Evaluate(y_mm); }
  double Z(double y_mm) const { return spline_.Evaluate(y_mm).f; }
  // Signed curvature of the curve z(y) in 1/mm, z'' / (1 + z'^2)^(3/2):
  // positive where the profile is convex from below (a rail crown is
  // negative, a wheel flange tip positive).
  double Curvature(double y_mm) const;

 private:
  ProfileData data_;
  SmoothingSpline spline_;
};

}  // namespace flange
