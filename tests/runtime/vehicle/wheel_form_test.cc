// Tests for runtime/wheel_form: the centre lift of out-of-round wheels
// against the geometry of flats, ellipses and harmonics.
#include "flange/runtime/vehicle/wheel_form.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flange::runtime {
namespace {

constexpr double kR = 0.46, kPi = std::numbers::pi;

TEST(WheelForm, RoundWheelHasNoLiftButItsRadiusDifference) {
  EXPECT_TRUE(WheelForm().round());
  EXPECT_EQ(WheelForm().Lift(1.0), 0.0);
  WheelForm f;
  f.WithRadiusDifference(-1e-3);
  EXPECT_FALSE(f.round());
  EXPECT_DOUBLE_EQ(f.Lift(2.0), -1e-3);
}

TEST(WheelForm, NewFlatDropsTheCentreByItsDepthAndRollsOnItsEdges) {
  // d = 1 mm: chord L0 = sqrt(8 R d - d^2) = 60.6 mm. Centred on the flat
  // the wheel stands on the chord (lift -d); pivoting on an edge at rotation
  // theta within the half-chord angle phi0 the centre is at
  // R cos(phi0 - |theta|), and beyond the flat it is round again
  const double d = 1e-3, phi0 = std::acos((kR - d) / kR);
  const WheelForm f = WheelForm::NewFlat(kR, d, 0.0);
  EXPECT_NEAR(f.Lift(0.0), -d, 1e-7);
  // (the edge is sampled on the contour at 2 pi / 16384 and the lift is
  // linear between table steps: R step^2 / 8 = 1.4e-7 m; allowed 5e-7 m)
  EXPECT_NEAR(f.Lift(0.5 * phi0), kR * std::cos(0.5 * phi0) - kR, 5e-7);
  EXPECT_NEAR(f.Lift(2.0 * phi0), 0.0, 1e-12);
  EXPECT_NEAR(f.Lift(kPi), 0.0, 1e-12);
  // the phase turns the flat
  EXPECT_NEAR(WheelForm::NewFlat(kR, d, 1.0).Lift(-1.0), -d, 1e-7);
}

TEST(WheelForm, RoundedFlatIsItsCosineWhereItIsConvex) {
  // L1 = 3 L0 (well above the convex limit pi L0 / 2): the wheel rolls on
  // the flat's surface, lift -z_rf(R theta), and -d at its centre
  const double d = 1e-3, l0 = std::sqrt(8 * kR * d - d * d), l1 = 3.0 * l0;
  const WheelForm f = WheelForm::RoundedFlat(kR, d, l1, 0.0);
  EXPECT_NEAR(f.Lift(0.0), -d, 1e-6);
  EXPECT_NEAR(f.Lift(l1 / 2.0 / kR + 0.01), 0.0, 1e-12);
  EXPECT_GT(f.Lift(0.25 * l1 / kR), -d);
}

TEST(WheelForm, EllipseStandsOnItsSupportFunction) {
  // for x = r sin(phi), y = r cos(phi) on the ellipse, the centre height
  // over the rail at rotation theta is sqrt(a^2 sin^2 + b^2 cos^2)
  const double da = 0.5e-3, db = -0.3e-3, a = kR + da, b = kR + db;
  const WheelForm f = WheelForm::Ellipse(kR, da, db, 0.0);
  for (double th : {0.0, 0.4, 1.2, kPi / 2, 2.5}) {
    const double exact = std::sqrt(a * a * std::sin(th) * std::sin(th) + b * b * std::cos(th) * std::cos(th)) - kR;
    // linear between table steps and sampled on the contour: measured 4e-9 m
    EXPECT_NEAR(f.Lift(th), exact, 1e-8) << th;
  }
}

TEST(WheelForm, HarmonicAndPointsAgree) {
  // A sin(N phi) to second order: the support function adds (A N cos)^2 / 2R
  const double amp = 0.3e-3;
  const WheelForm h = WheelForm::Harmonic(kR, amp, 3, 0.0);
  std::vector<double> phi, dr;
  for (int k = 0; k < 72; ++k) {
    phi.push_back(2.0 * kPi * k / 72.0);
    dr.push_back(amp * std::sin(3.0 * phi.back()));
  }
  const WheelForm p = WheelForm::Points(kR, phi, dr, 0.0);
  for (double th : {0.1, 0.7, 2.0, 4.0}) {
    EXPECT_NEAR(h.Lift(th), amp * std::sin(3.0 * th), 9.0 * amp * amp / (2 * kR) + 1e-9) << th;
    // 5 degree points, cubic: within 1e-3 of the amplitude
    EXPECT_NEAR(p.Lift(th), h.Lift(th), 1e-3 * amp) << th;
  }
  EXPECT_NEAR(h.LiftSlope(0.0), 3.0 * amp, 0.01 * amp);  // d/dtheta A sin(3 theta) at 0
  EXPECT_THROW(WheelForm::Harmonic(kR, amp, 0, 0.0), std::invalid_argument);
  EXPECT_THROW(WheelForm::Points(kR, {0.0, 1.0}, {0.0, 0.0}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace flange::runtime
