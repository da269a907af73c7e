// Profiles defined analytically as a sequence of sections z(y): polynomials
// (lines included) and circle arcs. Standard profiles, the rail generator
// (§1.4.1.1.4) and the line/arc builder (§1.4.1.1.2) all produce one, then
// sample it into points.
#pragma once

#include <string>
#include <vector>

#include "flange/formats/profile_file.h"
#include "flange/profiles/smoothing_spline.h"

namespace flange {

struct Section {
  enum class Type { kPolynomial, kArc };
  Type type{Type::kPolynomial};
  double y0{}, y1{};            // section bounds, mm, y0 < y1
  std::string label;            // e.g. "A" (EN 13715) or "R80"
  std::vector<double> coeffs;   // polynomial: z = sum_k coeffs[k] * y^k (mm)
  double cy{}, cz{}, radius{};  // arc centre and radius, mm
  int branch{+1};               // arc: +1 upper half (centre below), -1 lower half

  static Section Line(double y0, double y1, double y_at, double z_at, double slope, std::string label);
  static Section Polynomial(double y0, double y1, std::vector<double> coeffs, std::string label);
  static Section Arc(double y0, double y1, double cy, double cz, double radius, int branch, std::string label);

  // z, dz/dy, d2z/dy2 at y (mm).
  SplineValue Evaluate(double y) const;
};

class PiecewiseProfile {
 public:
  PiecewiseProfile() = default;
  explicit PiecewiseProfile(std::vector<Section> sections);

  const std::vector<Section>& sections() const { return sections_; }
  double y_min() const { return sections_.front().y0; }
  double y_max() const { return sections_.back().y1; }
  // Evaluates the section containing y (the later one at a joint).
  SplineValue Evaluate(double y) const;

  // Points at most step_mm of arc length apart, every section joint
  // included, y strictly increasing.
  void Sample(double step_mm, std::vector<double>& y, std::vector<double>& z) const;

 private:
  std::vector<Section> sections_;
};

}  // namespace flange
