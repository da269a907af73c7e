// Tests for runtime/vehicle on its track: Vehicle 1 on the S1002 / 60E1
// table through a curve, on gauge widening, up a grade, over vertical
// curves and past a switch kink, against closed forms.
#include "flange/runtime/vehicle/vehicle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flange/runtime/integrator/integrator.h"
#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "runtime/runtime_table.h"

namespace flange::runtime {
namespace {

const ContactTable& Table() { return testing::S1002On60E1RuntimeTable(); }

// Vehicle 1 with linear Kalker creep at `speed`, its car body held there
// by a controller of gain 2 M per second.
RunConditions Controlled(double speed) {
  ContactSettings c;
  c.creep_model = CreepModel::kLinearKalker;
  RunConditions conditions = RunConditions::AtSpeed(speed, c);
  conditions.controller.gain = 2.0 * 44482.0;
  return conditions;
}

// Total lateral contact force on all wheelsets (track frame, + left).
double LateralContactForce(const VehicleDynamics& v, double t, const double* x) {
  double sum = 0.0;
  const WheelRailContact contact(Table(), v.conditions().contact);
  for (int k = 0; k < 4; ++k) {
    WheelsetContacts wc;
    v.Contacts(t, x, k, &wc);
    Eigen::Vector3d f, m;
    contact.Wrench(wc, &f, &m);
    sum += f.y();
  }
  return sum;
}

TEST(Vehicle, SteadyCurvingBalancesTheUncompensatedAcceleration) {
  // R = 1200 m with 150 mm cant at 50 m/s: in the full curve the track
  // plane carries the vehicle's mass times a_q = v^2/R cos(phi) - g sin|phi|
  // (1.092 m/s^2, 48.6 kN for 44.5 t). Averaged over 4 s of the full
  // curve, once the car body's slow sway after the entry has decayed;
  // measured 48.5 kN (0.2 % low), allowed 1 % (the body frames differ by
  // up to 8 mrad of yaw, which turns a little of the suspension forces)
  const VehicleModel m = ManchesterVehicle1();
  const RunConditions conditions = Controlled(50.0);
  IntegratorOptions o;
  o.rtol = 1e-4;
  o.atol = 1e-7;
  SimpleCurve curve;
  curve.lead_in = 20.0;
  curve.transition = 50.0;
  curve.length = 900.0;
  curve.radius = 1200.0;
  curve.cant = 0.15;
  TrackInput track;
  track.geometry = TrackGeometry::FromCurve(curve);
  track.start = 11.0;  // the rear wheelset on the track's first metre
  const VehicleDynamics v(m, conditions, Table(), track);
  std::vector<double> x = v.InitialState();
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, o, 0.0, x.data());
  double mean = 0.0, lateral_front = 0.0;
  int samples = 0;
  for (int k = 1; k <= 1400; ++k) {
    const double t = 0.01 * k;
    ASSERT_TRUE(in.Advance(t, x.data())) << in.error();
    if (t > 10.0 + 1e-9) {
      mean += LateralContactForce(v, t, x.data());
      lateral_front += x[StateLayout::Index(3, Coordinate::kY)];
      ++samples;
    }
  }
  mean /= samples;
  lateral_front /= samples;
  const double phi = std::asin(0.1), aq = 2500.0 / 1200.0 * std::cos(phi) - 9.81 * std::sin(phi);
  const double expected = 44482.0 * aq;
  EXPECT_NEAR(mean / expected, 1.0, 0.01) << mean << " N against " << expected << " N";
  // the leading wheelset runs toward the outer (right) rail
  EXPECT_LT(lateral_front, -1e-3);
  std::printf("steady curving: lateral contact force %.1f kN (m a_q %.1f kN), leading wheelset at %.2f mm\n",
              mean * 1e-3, expected * 1e-3, lateral_front * 1e3);
}

TEST(Vehicle, GaugeWideningMovesEachRailOutwardByHalf) {
  // Vehicle 1 on tangent track with 20 mm of gauge widening (a track
  // file's /widening) at rest: each rail lies 10 mm outward (Rails), the
  // wheelsets stay centred, and each wheel touches its rail where the
  // contact table puts a wheel 10 mm off its rail toward the track's
  // inside (SCR-SCW distance + 10 mm on both sides), within 0.1 mm (the
  // rail's small lateral deflection); 13.8 mm further along the wheel
  // profile than without the widening. The rest position is an
  // equilibrium there: after 2 s at rest the wheels still carry an eighth
  // of the weight each, centred.
  ContactSettings c;
  c.creep_model = CreepModel::kLinearKalker;
  const VehicleModel m = ManchesterVehicle1();
  RunConditions conditions = RunConditions::AtSpeed(0.0, c);
  TrackInput widened;
  widened.geometry = TrackGeometry("widened", {-100.0, 100.0}, {0.0, 0.0}, {0.0, 0.0}, {0.02, 0.02});
  const VehicleDynamics v(m, conditions, Table(), widened), nominal(m, conditions, Table());
  const RailOffsets r = v.Rails(0.0, 3.0, 0);
  EXPECT_DOUBLE_EQ(r.y[0], 0.01);
  EXPECT_DOUBLE_EQ(r.y[1], -0.01);
  std::vector<double> x = v.InitialState();
  const std::vector<double> x0 = nominal.InitialState();
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, {}, 0.0, x.data());
  ASSERT_TRUE(in.Advance(2.0, x.data())) << in.error();
  const double share = (32000.0 + 2 * 2615.0 + 4 * 1813.0) * m.gravity / 8.0;
  for (int k = 0; k < 4; ++k) {
    WheelsetContacts wide, normal;
    v.Contacts(2.0, x.data(), k, &wide);
    nominal.Contacts(0.0, x0.data(), k, &normal);
    std::array<double, 2> q, y;
    WheelRailContact::WheelForces(wide, &q, &y);
    for (std::size_t side = 0; side < 2; ++side) {
      EXPECT_NEAR(q[side] / share, 1.0, 0.005) << k;
      const auto& d = Table().data().side[side];
      const ContactCandidate want = Table().Lookup(static_cast<WheelSide>(side), d.scr_scw_m + 0.01, 0.0).tread;
      EXPECT_NEAR(wide[side][0].y_wheel, want[kYWheel], 1e-4) << k << " side " << side;
      EXPECT_GT(normal[side][0].y_wheel - wide[side][0].y_wheel, 0.005) << k << " side " << side;
    }
    EXPECT_NEAR(
        x[StateLayout::Index(static_cast<std::size_t>(m.Wheelsets()[static_cast<std::size_t>(k)]), Coordinate::kY)],
        0.0, 1e-6);
  }
}

// The total vertical wheel load, sum of Q over the eight wheels (N).
double TotalWheelLoad(const VehicleDynamics& v, double t, const double* x) {
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    WheelsetContacts wc;
    v.Contacts(t, x, k, &wc);
    std::array<double, 2> q, y;
    WheelRailContact::WheelForces(wc, &q, &y);
    sum += q[0] + q[1];
  }
  return sum;
}

TEST(Vehicle, CoastingUpAGradeLosesSpeedAtGTimesTheGrade) {
  // Vehicle 1 coasting (no controller) at 30 m/s onto a constant 40 per
  // mille up-grade: gravity pulls every body back by m g sin(alpha), so the
  // momentum with the wheelsets' spin (as in the coupler test) falls as
  // M g sin(alpha) t, and the car body's speed at g sin(alpha) M / (M +
  // sum Iyy / r0^2) (44 482 kg against 2 117 kg of spin inertia). The
  // rolling resistance on straight track is below 0.1 % of the grade's
  // pull; allowed 0.2 % on the momentum, 1 % on the car body's speed (the
  // bodies' longitudinal modes ring on the secondary suspension).
  ContactSettings c;
  c.creep_model = CreepModel::kLinearKalker;
  const VehicleModel m = ManchesterVehicle1();
  RunConditions conditions = RunConditions::AtSpeed(30.0, c);
  TrackInput graded;
  graded.geometry =
      TrackGeometry("up 40", TrackSamples{{-100.0, 500.0}, {0.0, 0.0}, {0.0, 0.0}, {}, {0.04, 0.04}, {}, {}});
  const VehicleDynamics v(m, conditions, Table(), graded);
  std::vector<double> x = v.InitialState();
  IntegratorOptions base;
  base.rtol = 1e-7;
  base.atol = 1e-10;
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, v.SolverOptions(base, 1e-8), 0.0,
      x.data());
  ASSERT_TRUE(in.Advance(3.0, x.data())) << in.error();
  double p = 0.0, mass = 0.0, spin = 0.0;
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    mass += m.bodies[i].mass;
    p += m.bodies[i].mass * x[StateLayout::Index(i, Coordinate::kX, true)];
    if (m.bodies[i].wheelset) {
      p += m.bodies[i].iyy / 0.46 * x[StateLayout::Index(i, Coordinate::kPitch, true)];
      spin += m.bodies[i].iyy / (0.46 * 0.46);
    }
  }
  const double pull = 9.81 * std::sin(std::atan(0.04));
  EXPECT_NEAR(p / (-mass * pull * 3.0), 1.0, 2e-3);
  const double loss = -x[StateLayout::Index(0, Coordinate::kX, true)];
  EXPECT_NEAR(loss / (pull * mass / (mass + spin) * 3.0), 1.0, 0.01);
  std::printf("coasting up 40 per mille: %.4f m/s lost in 3 s (g sin(alpha) M / (M + J / r0^2) t = %.4f m/s)\n", loss,
              pull * mass / (mass + spin) * 3.0);
}

// A vertical curve of radius r (m; + hollow, - crest) between two grades,
// its curvature ramped in and out over 80 m each so that the bounce and
// pitch modes follow quasi-statically: ramps from s = 100 and 340, 160 m
// of full curvature from 180.
TrackGeometry VerticalCurve(double r) {
  std::vector<double> s, grade;
  double g = -0.06 * (r > 0 ? 1.0 : -1.0);
  for (double q = 0.0; q <= 600.0; q += 1.0) {
    s.push_back(q);
    grade.push_back(g);
    // kappa at q + 0.5, integrated over the next metre
    const double mid = q + 0.5;
    double k = 0.0;
    if (mid > 100.0 && mid < 180.0) k = (mid - 100.0) / 80.0;
    if (mid >= 180.0 && mid <= 340.0) k = 1.0;
    if (mid > 340.0 && mid < 420.0) k = (420.0 - mid) / 80.0;
    g += k / r;
  }
  const std::vector<double> zero(s.size(), 0.0);
  return TrackGeometry("vertical curve", TrackSamples{s, zero, zero, {}, grade, {}, {}});
}

TEST(Vehicle, WheelLoadsOverAVerticalCurveChangeByMassTimesVSquaredOverR) {
  // Vehicle 1 at 40 m/s through a hollow and over a crest of R_v 2000 m:
  // with the whole vehicle on the full curvature the wheels carry M v^2 /
  // R_v (35.6 kN, 8 % of the weight) more in the hollow and as much less
  // on the crest. The two tracks mirror each other, so gravity's cos(grade)
  // is the same on both and half their difference is the centripetal part
  // alone. Averaged over the 3.5 s on the full curvature; allowed 1 % (the
  // bounce and pitch modes ring a little after the 80 m ramps).
  const VehicleModel m = ManchesterVehicle1();
  const RunConditions conditions = Controlled(40.0);
  IntegratorOptions o;
  o.rtol = 1e-5;
  o.atol = 1e-8;
  std::array<double, 2> mean{};
  for (std::size_t k = 0; k < 2; ++k) {
    TrackInput track;
    track.geometry = VerticalCurve(k == 0 ? 2000.0 : -2000.0);
    track.start = 40.0;  // the vehicle's centre at s = 40, its wheelsets 29.2 to 50.8
    const VehicleDynamics v(m, conditions, Table(), track);
    std::vector<double> x = v.InitialState();
    Integrator in(
        x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, o, 0.0, x.data());
    int samples = 0;
    for (int j = 1; j <= 520; ++j) {
      const double t = 0.01 * j;
      ASSERT_TRUE(in.Advance(t, x.data())) << in.error();
      // the rear wheelset past s = 180 (t 3.55 s) and the front before 340 (t 7.23 s)
      if (t > 3.6 && t < 7.2) {
        mean[k] += TotalWheelLoad(v, t, x.data());
        ++samples;
      }
    }
    mean[k] /= samples;
  }
  const double expected = 44482.0 * 1600.0 / 2000.0;
  std::printf(
      "vertical curve R 2000 m at 40 m/s: wheel loads %+.2f kN in the hollow, %+.2f kN on the crest, "
      "half the difference %.2f kN (M v^2 / R %.2f kN)\n",
      (mean[0] - 44482.0 * 9.81) * 1e-3, (mean[1] - 44482.0 * 9.81) * 1e-3, 0.5 * (mean[0] - mean[1]) * 1e-3,
      expected * 1e-3);
  EXPECT_NEAR(0.5 * (mean[0] - mean[1]) / expected, 1.0, 0.01);
}

TEST(Vehicle, ASwitchKinkTurnsTheRailUnderTheWheelset) {
  // a 5 mrad heading step at s = 30 on straight track at 20 m/s: the
  // leading wheelset's absolute heading cannot follow in the 25 ms the
  // rail takes to turn, so just past the kink its yaw relative to the new
  // rail direction is -5 mrad (within 20 %: its yaw rate from the flange and
  // creep forces during those 25 ms), then it is steered into the new
  // direction and the vehicle runs on, centred, its yaw back within 0.5 mrad
  const VehicleModel m = ManchesterVehicle1();
  const RunConditions conditions = Controlled(20.0);
  TrackInput track;
  const double delta = 0.005;
  track.geometry = TrackGeometry("kink", TrackSamples{{0.0, 200.0}, {0.0, 0.0}, {0.0, 0.0}, {}, {}, {30.0}, {delta}});
  track.start = 12.0;  // the leading wheelset at s = 22.8, 0.4 s before the kink
  const VehicleDynamics v(m, conditions, Table(), track);
  std::vector<double> x = v.InitialState();
  IntegratorOptions o;
  o.rtol = 1e-5;
  o.atol = 1e-8;
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, o, 0.0, x.data());
  const std::size_t yaw = StateLayout::Index(3, Coordinate::kYaw);
  const double front = 12.0 + m.bodies[3].position.x(), passed = (30.0 + 0.5 * kKinkLength - front) / 20.0;
  ASSERT_TRUE(in.Advance(passed, x.data())) << in.error();
  std::printf("switch kink 5 mrad: leading wheelset's relative yaw %.2f mrad just past it", x[yaw] * 1e3);
  EXPECT_NEAR(x[yaw] / -delta, 1.0, 0.2);
  ASSERT_TRUE(in.Advance(6.0, x.data())) << in.error();
  std::printf(", %.3f mrad after 6 s\n", x[yaw] * 1e3);
  for (int w = 3; w < 7; ++w)
    EXPECT_LT(std::abs(x[StateLayout::Index(static_cast<std::size_t>(w), Coordinate::kYaw)]), 5e-4) << w;
}

}  // namespace
}  // namespace flange::runtime
