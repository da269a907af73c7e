#include "flange/runtime/contact/kalker_coefficients.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flange::runtime {
namespace {

// Kalker 1967, Table E.3: [case][row][coefficient][nu], case 0: g = a/b =
// 0.1..1.0, case 1: g = b/a = 0.1..1.0; coefficients C11, C22, C23, C33;
// nu = 0, 0.25, 0.5.
constexpr double kTable[2][10][4][3] = {
    {{{2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {0.334, 0.473, 0.731}, {6.42, 8.28, 11.7}},
     {{2.59, 3.37, 4.81}, {2.59, 2.63, 2.66}, {0.483, 0.603, 0.809}, {3.46, 4.27, 5.66}},
     {{2.68, 3.44, 4.80}, {2.68, 2.75, 2.81}, {0.607, 0.715, 0.889}, {2.49, 2.96, 3.72}},
     {{2.78, 3.53, 4.82}, {2.78, 2.88, 2.98}, {0.720, 0.823, 0.977}, {2.02, 2.32, 2.77}},
     {{2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {0.827, 0.929, 1.07}, {1.74, 1.93, 2.22}},
     {{2.98, 3.72, 4.91}, {2.98, 3.14, 3.31}, {0.930, 1.03, 1.18}, {1.56, 1.68, 1.86}},
     {{3.09, 3.81, 4.97}, {3.09, 3.28, 3.48}, {1.03, 1.14, 1.29}, {1.43, 1.5, 1.6}},
     {{3.19, 3.91, 5.05}, {3.19, 3.41, 3.65}, {1.13, 1.25, 1.40}, {1.34, 1.37, 1.42}},
     {{3.29, 4.01, 5.12}, {3.29, 3.54, 3.82}, {1.23, 1.36, 1.51}, {1.27, 1.27, 1.27}},
     {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}}},
    {{{10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}, {0.769, 0.526, 0.233}},
     {{6.96, 7.78, 8.82}, {6.96, 8.14, 9.79}, {5.72, 6.63, 7.89}, {0.824, 0.601, 0.341}},
     {{5.57, 6.34, 7.34}, {5.57, 6.40, 7.51}, {3.79, 4.32, 5.01}, {0.868, 0.674, 0.446}},
     {{4.84, 5.57, 6.57}, {4.84, 5.48, 6.31}, {2.88, 3.24, 3.70}, {0.912, 0.747, 0.549}},
     {{4.37, 5.10, 6.11}, {4.37, 4.90, 5.56}, {2.35, 2.62, 2.96}, {0.958, 0.819, 0.65}},
     {{4.06, 4.78, 5.80}, {4.06, 4.50, 5.04}, {2.01, 2.23, 2.50}, {1.01, 0.892, 0.751}},
     {{3.82, 4.54, 5.58}, {3.82, 4.21, 4.67}, {1.76, 1.95, 2.18}, {1.05, 0.965, 0.852}},
     {{3.65, 4.36, 5.42}, {3.65, 3.99, 4.39}, {1.58, 1.75, 1.94}, {1.1, 1.04, 0.954}},
     {{3.51, 4.22, 5.30}, {3.51, 3.81, 4.16}, {1.44, 1.59, 1.77}, {1.16, 1.11, 1.06}},
     {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}}},
};

// quadratic Lagrange interpolation through nu = 0, 0.25, 0.5
double InNu(const double c[3], double nu) {
  return c[0] * (nu - 0.25) * (nu - 0.5) * 8.0 - c[1] * nu * (nu - 0.5) * 16.0 + c[2] * nu * (nu - 0.25) * 8.0;
}

}  // namespace

KalkerCoefficients Kalker(double aob, double nu) {
  if (!(aob > 0.0) || !std::isfinite(aob)) throw std::invalid_argument("Kalker coefficients: a/b must be positive");
  if (!(nu >= 0.0 && nu <= 0.5)) throw std::invalid_argument("Kalker coefficients: Poisson ratio must be in [0, 0.5]");
  const double pi = std::numbers::pi;
  const bool wide = aob > 1.0;  // a > b: the second half of the table
  const double g = wide ? 1.0 / aob : aob;
  KalkerCoefficients k;
  if (g < 0.1) {
    // Kalker's asymptotes for slender ellipses
    if (!wide) {
      k.c11 = pi * pi / (4.0 * (1.0 - nu));
      k.c22 = pi * pi / 4.0;
      k.c23 = pi * std::sqrt(g) / (3.0 * (1.0 - nu)) * (1.0 + nu * (std::log(16.0 / g) - 5.0));
      k.c33 = pi * pi / (16.0 * (1.0 - nu) * g);
    } else {
      const double al = std::log(16.0 / (g * g));
      k.c11 = 2.0 * pi / ((al - 2.0 * nu) * g) * (1.0 + (3.0 - std::log(4.0)) / (al - 2.0 * nu));
      k.c22 = 2.0 * pi / g * (1.0 + (1.0 - nu) * (3.0 - std::log(4.0)) / ((1.0 - nu) * al + 2.0 * nu)) /
              ((1.0 - nu) * al + 2.0 * nu);
      k.c23 = 2.0 * pi / (3.0 * std::pow(g, 1.5) * ((1.0 - nu) * al - 2.0 + 4.0 * nu));
      // no asymptote of C33 is used for b/a < 0.1: held at the table's last row
      k.c33 = InNu(kTable[1][0][3], nu);
    }
    return k;
  }
  // rows 0..9 hold g = 0.1 .. 1.0
  const double pos = std::min(9.0, 10.0 * g - 1.0);
  const int row = std::min(8, static_cast<int>(std::floor(pos)));
  const double t = pos - row;
  double c[4][3];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) c[i][j] = (1.0 - t) * kTable[wide][row][i][j] + t * kTable[wide][row + 1][i][j];
  k.c11 = InNu(c[0], nu);
  k.c22 = InNu(c[1], nu);
  k.c23 = InNu(c[2], nu);
  k.c33 = InNu(c[3], nu);
  return k;
}

}  // namespace flange::runtime
