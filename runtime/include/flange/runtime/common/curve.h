// A piecewise-linear curve: the force elements' characteristics and the
// quantities given along the track (rail stiffness, friction, geometry).
#pragma once
#include <string>
#include <vector>

namespace flange::runtime {

// A piecewise-linear characteristic y(x) through increasing x, continued
// with the end segments' slopes (a single point: constant).
struct Curve {
  std::vector<double> x, y;
  bool hold = false;  // beyond the ends keep the end values instead (force histories)
  bool empty() const { return x.empty(); }
  double At(double v) const;
  // the v with At(v) = y for a curve whose y increases strictly (with the
  // same end continuation); At's inverse
  double Inverse(double y) const;
  bool Increasing() const;  // y increases strictly (and there are two points or more)
  // x increasing, one y per x; false with a reason otherwise
  bool IsValid(std::string* why) const;
};

}  // namespace flange::runtime
