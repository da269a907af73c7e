// S1002 wheel profile, EN 13715 (also UIC 510-2): sections A-H as published,
// in the standard's coordinate S (mm, positive toward the field side, S = 0
// on the measuring circle 70 mm from the inner face) and F(S) (positive
// toward the flange tip). In SCW: y = -S, z = -F(S).
#include <cmath>

#include "flange/profiles/standard.h"

namespace flange {
namespace {
// polynomial F(S) = sum a_k S^k  ->  z(y) = -F(-y) = sum (-a_k (-1)^k) y^k
std::vector<double> ToScw(std::vector<double> a) {
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = -a[k] * ((k % 2) ? -1.0 : 1.0);
  return a;
}
// arc F(S) = A + b sqrt(R^2 - (S + C)^2) -> z(y) = -A - b sqrt(R^2 - (y - C)^2)
Section ArcScw(double s_from, double s_to, double A, int b, double R, double C, const char* l) {
  return Section::Arc(-s_to, -s_from, C, -A, R, -b, l);
}
}  // namespace

PiecewiseProfile S1002Definition() {
  // section bounds in S, from the field side to the inner face
  const double sA = 60.0, sB = 32.15796, sC = -26.0, sD = -35.0, sE = -38.426669071, sF = -39.764473993,
               sG = -49.662510381, sH = -62.764705882;
  // the flange back (H) becomes vertical at S = -70; stop where the slope is ~10
  const double sEnd = -69.9;
  const std::vector<double> A = {1.364323640, -0.066666667};
  const std::vector<double> B = {0.0,
                                 -3.358537058e-02,
                                 1.565681624e-03,
                                 -2.810427944e-05,
                                 5.844240864e-08,
                                 -1.562379023e-08,
                                 5.309217349e-15,
                                 -5.957839843e-12,
                                 2.646656573e-13};
  const std::vector<double> C = {-4.320221063e+03, -1.038384026e+03, -1.065501873e+02, -6.051367875,
                                 -2.054332446e-01, -4.169739389e-03, -4.687195829e-05, -2.252755540e-07};
  std::vector<Section> s;
  s.push_back(Section::Polynomial(-sA, -sB, ToScw(A), "A"));
  s.push_back(Section::Polynomial(-sB, -sC, ToScw(B), "B"));
  s.push_back(Section::Polynomial(-sC, -sD, ToScw(C), "C"));
  s.push_back(ArcScw(sE, sD, 16.446, -1, 13.0, 26.210665, "D"));
  s.push_back(Section::Polynomial(-sE, -sF, ToScw({-93.576667419, -2.747477419}), "E"));
  s.push_back(ArcScw(sG, sF, 8.834924130, +1, 20.0, 58.558326413, "F"));
  s.push_back(ArcScw(sH, sG, 16.0, +1, 12.0, 55.0, "G"));
  s.push_back(ArcScw(sEnd, sH, 9.519259302, +1, 20.5, 49.5, "H"));
  return PiecewiseProfile(std::move(s));
}

}  // namespace flange
