#include "flange/profiles/piecewise.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flange {

Section Section::Line(double y0, double y1, double y_at, double z_at, double slope, std::string label) {
  return Polynomial(y0, y1, {z_at - slope * y_at, slope}, std::move(label));
}

Section Section::Polynomial(double y0, double y1, std::vector<double> coeffs, std::string label) {
  Section s;
  s.type = Type::kPolynomial;
  s.y0 = y0;
  s.y1 = y1;
  s.coeffs = std::move(coeffs);
  s.label = std::move(label);
  return s;
}

Section Section::Arc(double y0, double y1, double cy, double cz, double radius, int branch, std::string label) {
  Section s;
  s.type = Type::kArc;
  s.y0 = y0;
  s.y1 = y1;
  s.cy = cy;
  s.cz = cz;
  s.radius = radius;
  s.branch = branch >= 0 ? 1 : -1;
  s.label = std::move(label);
  return s;
}

SplineValue Section::Evaluate(double y) const {
  SplineValue v;
  if (type == Type::kPolynomial) {
    // Horner for value and both derivatives
    for (std::size_t k = coeffs.size(); k-- > 0;) {
      v.d2f = v.d2f * y + 2.0 * v.df;
      v.df = v.df * y + v.f;
      v.f = v.f * y + coeffs[k];
    }
    return v;
  }
  const double u = y - cy;
  const double root = std::sqrt(std::max(radius * radius - u * u, 0.0));
  const double b = static_cast<double>(branch);
  v.f = cz + b * root;
  v.df = -b * u / root;
  v.d2f = -b * radius * radius / (root * root * root);
  return v;
}

PiecewiseProfile::PiecewiseProfile(std::vector<Section> sections) : sections_(std::move(sections)) {
  if (sections_.empty()) throw std::invalid_argument("PiecewiseProfile: no sections");
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    if (!(sections_[i].y1 > sections_[i].y0)) {
      throw std::invalid_argument("PiecewiseProfile: section " + sections_[i].label + " has y1 <= y0");
    }
    if (i > 0 && std::abs(sections_[i].y0 - sections_[i - 1].y1) > 1e-9) {
      throw std::invalid_argument("PiecewiseProfile: gap before section " + sections_[i].label);
    }
  }
}

SplineValue PiecewiseProfile::Evaluate(double y) const {
  for (std::size_t i = 0; i + 1 < sections_.size(); ++i) {
    if (y < sections_[i].y1) return sections_[i].Evaluate(y);
  }
  return sections_.back().Evaluate(y);
}

void PiecewiseProfile::Sample(double step_mm, std::vector<double>& y, std::vector<double>& z) const {
  if (!(step_mm > 0.0)) throw std::invalid_argument("PiecewiseProfile::Sample: step must be > 0");
  y.clear();
  z.clear();
  for (const Section& s : sections_) {
    // y-step shrinks with the slope so arc-length spacing stays ~step_mm
    double t = s.y0;
    if (y.empty()) {
      y.push_back(t);
      z.push_back(s.Evaluate(t).f);
    }
    while (true) {
      const double s0 = std::abs(s.Evaluate(t).df);
      const double dy0 = step_mm / std::sqrt(1.0 + s0 * s0);
      const double s1 = std::abs(s.Evaluate(std::min(t + 0.5 * dy0, s.y1)).df);
      const double slope = std::max(s0, s1);
      const double dy = step_mm / std::sqrt(1.0 + slope * slope);
      double next = t + dy;
      if (next > s.y1 - 0.25 * dy) next = s.y1;
      y.push_back(next);
      z.push_back(s.Evaluate(next).f);
      t = next;
      if (next >= s.y1) break;
    }
  }
}

}  // namespace flange
