// Tests for runtime/vehicle: Vehicle 1 and small models in motion on the
// S1002 / 60E1 table: static wheel loads, runs on tangent track, speed
// modes, couplers, force elements, irregularities and wheel forms (the
// track's geometry in the run: vehicle_track_test.cc).
#include "flange/runtime/vehicle/vehicle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <filesystem>
#include <fstream>
#include "flange/contact/table.h"
#include "flange/formats/error.h"
#include "flange/runtime/integrator/integrator.h"
#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "flange/runtime/vehicle/vehicle_file.h"
#include "runtime/runtime_table.h"

namespace flange::runtime {
namespace {

const ContactTable& Table() { return testing::S1002On60E1RuntimeTable(); }

TEST(Vehicle, ATrainOfAHundredBodiesRuns) {
  // the right-hand side's scratch is sized for the model (no cap on the
  // bodies): Vehicle 1 and 93 free bodies behind it. Nothing joins them, so
  // Vehicle 1's derivatives are those of Vehicle 1 alone, bit for bit, and
  // each free body at rest on level tangent track falls at g exactly
  const VehicleModel one = ManchesterVehicle1();
  VehicleModel m = one;
  while (m.bodies.size() < 100) {
    BodyDef extra = m.bodies.front();
    extra.name = "wagon " + std::to_string(m.bodies.size());
    extra.position.x() = -30.0 * static_cast<double>(m.bodies.size());
    m.bodies.push_back(extra);
  }
  const RunConditions conditions = RunConditions::AtSpeed(10.0);
  const VehicleDynamics train(m, conditions, Table()), alone(one, conditions, Table());
  std::vector<double> x = train.InitialState(), xdot(x.size());
  const std::vector<double> x1 = alone.InitialState();
  std::vector<double> xdot1(x1.size());
  for (std::size_t i = 0; i < x1.size(); ++i) x[i] = x1[i];
  ASSERT_EQ(train.Rhs(0.0, x.data(), xdot.data()), 0);
  ASSERT_EQ(alone.Rhs(0.0, x1.data(), xdot1.data()), 0);
  for (std::size_t i = 0; i < x1.size(); ++i) EXPECT_EQ(xdot[i], xdot1[i]) << i;
  for (std::size_t b = one.bodies.size(); b < m.bodies.size(); ++b)
    EXPECT_EQ(xdot[StateLayout::Index(b, Coordinate::kZ, true)], -m.gravity) << b;
}

TEST(Vehicle, StaticWheelLoadsAreTheWeightShares) {
  // v = 0 mode: released at rest, every wheel carries an eighth of the
  // vehicle's weight (the issue asks for 0.5 %)
  ContactSettings c;
  c.creep_model = CreepModel::kFastsim;
  const VehicleModel m = ManchesterVehicle1();
  RunConditions conditions = RunConditions::AtSpeed(0.0, c);
  const VehicleDynamics v(m, conditions, Table());
  std::vector<double> x = v.InitialState();
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, {}, 0.0, x.data());
  ASSERT_TRUE(in.Advance(2.0, x.data())) << in.error();
  const double share = (32000.0 + 2 * 2615.0 + 4 * 1813.0) * m.gravity / 8.0;
  for (int k = 0; k < 4; ++k) {
    WheelsetContacts wc;
    v.Contacts(2.0, x.data(), k, &wc);
    std::array<double, 2> q, y;
    WheelRailContact::WheelForces(wc, &q, &y);
    EXPECT_NEAR(q[0] / share, 1.0, 0.005) << k;
    EXPECT_NEAR(q[1] / share, 1.0, 0.005) << k;
  }
}

TEST(Vehicle, RunsOnTangentTrackAt50MetresPerSecond) {
  ContactSettings c;
  c.creep_model = CreepModel::kFastsim;
  const VehicleModel m = ManchesterVehicle1();
  RunConditions conditions = RunConditions::AtSpeed(50.0, c);
  const VehicleDynamics v(m, conditions, Table());
  std::vector<double> x = v.InitialState();
  x[StateLayout::Index(3, Coordinate::kY)] = 2e-3;  // front wheelset 2 mm off centre
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, {}, 0.0, x.data());
  const auto t0 = std::chrono::steady_clock::now();
  double peak = 0.0;
  for (int k = 1; k <= 400; ++k) {
    ASSERT_TRUE(in.Advance(0.005 * k, x.data())) << in.error();
    for (int w = 3; w < 7; ++w) peak = std::max(peak, std::abs(x[StateLayout::Index(w, Coordinate::kY)]));
    for (double s : x) ASSERT_TRUE(std::isfinite(s));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(peak, 0.01);  // stays within the flange clearance region
  std::printf("Vehicle 1, 2 s at 50 m/s: %.1fx real time (this build), %ld steps, peak wheelset shift %.2f mm\n",
              2.0 / wall, in.Stats().steps, peak * 1e3);
}

TEST(Vehicle, SpeedProfileAcceleratesTheMassAndTheWheelsetsInertia) {
  // The controller holds the car body on a profile rising 0.5 m/s^2 from
  // 20 to 24 m/s: it pushes (M + 4 Iyy / r0^2) a, the whole mass plus the
  // four wheelsets' spin inertia, 44 482 + 2 117 kg (reference data:
  // wheelset Iyy 112 kg m^2, r0 0.46 m). The step in acceleration rings the
  // bogies' longitudinal mode on the secondary suspension (about 1 Hz,
  // lightly damped, +-4 kN), so the force is averaged over 7 s of the ramp,
  // which leaves at most A / (omega T) = 0.4 %; rolling resistance on
  // tangent track is below 0.1 %. Allowed 1 %.
  ContactSettings c;
  c.creep_model = CreepModel::kLinearKalker;
  VehicleModel m = ManchesterVehicle1();
  RunConditions conditions = RunConditions::AtSpeed(20.0, c);
  conditions.controller.gain = 20.0 * 44482.0;  // lag time constant 0.05 s
  const SpeedProfile profile = SpeedProfile::OverTime({0.0, 0.5, 8.5, 20.0}, {20.0, 20.0, 24.0, 24.0});
  conditions.frame = profile;
  const VehicleDynamics v(m, conditions, Table());
  std::vector<double> x = v.InitialState();
  IntegratorOptions base;
  base.rtol = 1e-6;
  base.atol = 1e-9;
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, v.SolverOptions(base, 1e-6), 0.0,
      x.data());
  double ramp = 0.0, after = 0.0;
  int n_ramp = 0, n_after = 0;
  for (int k = 1; k <= 1600; ++k) {
    const double t = 0.01 * k;
    ASSERT_TRUE(in.Advance(t, x.data())) << in.error();
    if (t > 1.5 && t <= 8.5) ramp += v.ControlForce(x.data()), ++n_ramp;
    if (t > 12.0) after += v.ControlForce(x.data()), ++n_after;
  }
  const double r0 = 0.46, expected = (44482.0 + 4.0 * 112.0 / (r0 * r0)) * 0.5;
  std::printf("speed profile: mean control force %.0f N on the ramp (closed form %.0f N), %.0f N after it\n",
              ramp / n_ramp, expected, after / n_after);
  EXPECT_NEAR(ramp / n_ramp / expected, 1.0, 0.01);
  // after the ramp the force falls back to the rolling resistance
  EXPECT_LT(std::abs(after / n_after), 0.02 * expected);
  EXPECT_NEAR(v.profile().At(16.0).v + x[6], 24.0, 0.01);  // the car body runs at the profile's speed
}

TEST(Vehicle, CouplerForceDrivesTheVehiclesMomentum) {
  // A 10 kN pull at the front coupler, in neutral mode on tangent track:
  // the creep forces only trade the bodies' translation for the wheelsets'
  // spin, so p = sum m x' + sum (Iyy / r0) spin' grows as F t (the rolling
  // radius stays within 1e-4 of r0 on a centred wheelset). Allowed 0.1 %.
  ContactSettings c;
  c.creep_model = CreepModel::kLinearKalker;
  VehicleModel m = ManchesterVehicle1();
  RunConditions conditions = RunConditions::AtSpeed(30.0, c);
  ExternalForce pull;
  pull.name = "front coupler";
  pull.body = 0;
  pull.point = Eigen::Vector3d(12.0, 0.0, 1.0);
  pull.x = Curve{{0.0, 1e-3}, {0.0, 1e4}, true};  // on within 1 ms, then held
  conditions.external.push_back(pull);
  const VehicleDynamics v(m, conditions, Table());
  std::vector<double> x = v.InitialState();
  IntegratorOptions base;
  base.rtol = 1e-7;
  base.atol = 1e-10;
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, v.SolverOptions(base, 1e-8), 0.0,
      x.data());
  ASSERT_TRUE(in.Advance(3.0, x.data())) << in.error();
  double p = 0.0;
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    p += m.bodies[i].mass * x[StateLayout::Index(i, Coordinate::kX, true)];
    if (m.bodies[i].wheelset) p += m.bodies[i].iyy / 0.46 * x[StateLayout::Index(i, Coordinate::kPitch, true)];
  }
  EXPECT_NEAR(p / (1e4 * (3.0 - 0.5e-3)), 1.0, 1e-3);
}

// A free wheelset on its rails (the model needs one) and a 1000 kg block
// held only by the elements under test.
VehicleModel BlockModel() {
  VehicleModel m;
  m.name = "block";
  m.bodies.push_back({"wheelset", 1813.0, 1120.0, 112.0, 1120.0, Eigen::Vector3d(0.0, 0.0, 0.46), true});
  m.bodies.push_back({"block", 1000.0, 100.0, 100.0, 100.0, Eigen::Vector3d(5.0, 0.0, 1.0), false});
  return m;
}
// at 10 m/s on linear Kalker
RunConditions BlockConditions() {
  ContactSettings c;
  c.creep_model = CreepModel::kLinearKalker;
  return RunConditions::AtSpeed(10.0, c);
}

TEST(Vehicle, SpeedControllerActsAtItsPoint) {
  // The block 0.1 m/s ahead of the frame and pitching at 0.02 rad/s, the
  // controller (k = 1e4 N s/m) at 2 m above and 0.5 m left of its CG: the
  // point runs at u + q r_z - r r_y = 0.1 + 0.02 * 2 = 0.14 m/s, so
  // F = -1400 N along x. With no element on the block, F / m is its
  // longitudinal acceleration and the arm's moment r x F its pitch and yaw
  // accelerations, r_z F / Iyy and -r_y F / Izz (exact: nothing else acts
  // along x or turns it on tangent track at constant speed)
  VehicleModel m = BlockModel();
  RunConditions conditions = BlockConditions();
  conditions.controller.gain = 1e4;
  conditions.controller.body = 1;
  conditions.controller.point = Eigen::Vector3d(5.0, 0.5, 3.0);
  const VehicleDynamics v(m, conditions, Table());
  std::vector<double> x = v.InitialState(), xdot(x.size());
  x[12 + 6] = 0.1;
  x[12 + 10] = 0.02;
  ASSERT_EQ(v.Rhs(0.0, x.data(), xdot.data()), 0);
  const double f = -1e4 * (0.1 + 0.02 * 2.0);
  EXPECT_NEAR(v.ControlForce(x.data()), f, 1e-9);
  EXPECT_NEAR(xdot[12 + 6], f / 1000.0, 1e-12);
  EXPECT_NEAR(xdot[12 + 10], 2.0 * f / 100.0, 1e-12);
  EXPECT_NEAR(xdot[12 + 11], -0.5 * f / 100.0, 1e-12);
}

TEST(ForceElements, BipolarVeeCarriesTheBlockAtItsExactSag) {
  // two springs from the track at (5, +-1, 2) to the block's centre at
  // (5, 0, 1), 45 degrees each, k = 1e6 N/m, with dampers to settle. At rest
  // with sag d: 2 k (l - sqrt 2) (1 + d) / l = m g, l = sqrt(1 + (1 + d)^2)
  // (solved below by Newton); the linearised sag m g / k is 1 % off.
  VehicleModel m = BlockModel();
  RunConditions conditions = BlockConditions();
  for (double y : {1.0, -1.0}) {
    BipolarElement e;
    e.name = "vee";
    e.body_a = -1;
    e.body_b = 1;
    e.point_a = Eigen::Vector3d(5.0, y, 2.0);
    e.point_b = Eigen::Vector3d(5.0, 0.0, 1.0);
    e.force_of_extension = Curve{{0.0, 1.0}, {0.0, 1e6}};
    e.force_of_rate = Curve{{0.0, 1.0}, {0.0, 2e4}};
    m.bipolars.push_back(e);
  }
  const VehicleDynamics v(m, conditions, Table());
  std::vector<double> x = v.InitialState();
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-11;
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, o, 0.0, x.data());
  ASSERT_TRUE(in.Advance(3.0, x.data())) << in.error();
  const double k = 1e6, mg = 1000.0 * 9.81;
  double d = mg / k;
  for (int it = 0; it < 50; ++it) {
    auto g = [&](double s) {
      const double l = std::sqrt(1.0 + (1.0 + s) * (1.0 + s));
      return 2.0 * k * (l - std::sqrt(2.0)) * (1.0 + s) / l - mg;
    };
    d -= g(d) / ((g(d + 1e-9) - g(d - 1e-9)) / 2e-9);
  }
  EXPECT_NEAR(-x[12 + 2], d, 1e-7);
  EXPECT_GT(std::abs(d - mg / k) / d, 0.005);  // the geometry matters: not the linear sag
  EXPECT_NEAR(x[12 + 1], 0.0, 1e-9);           // symmetric: no lateral shift
}

TEST(ForceElements, SeriesSpringDamperCreepsAtTheDampersRate) {
  // the block stands on a vertical damper c in series with a spring k
  // (Maxwell): s^2 + (k/c) s + k/m = 0 besides s = 0, so after the
  // transient (decay e^(-5 t) here) the spring holds m g, compressed m g / k,
  // while the damper gives way at m g / c: the block sinks at that speed
  VehicleModel m = BlockModel();
  RunConditions conditions = BlockConditions();
  BipolarElement e;
  e.name = "maxwell";
  e.body_a = -1;
  e.body_b = 1;
  e.point_a = Eigen::Vector3d(5.0, 0.0, 0.0);
  e.point_b = Eigen::Vector3d(5.0, 0.0, 1.0);
  const double k = 1e6, c = 1e5, mg = 1000.0 * 9.81;
  e.force_of_rate = Curve{{0.0, 1.0}, {0.0, c}};
  e.series_stiffness = k;
  m.bipolars.push_back(e);
  ASSERT_EQ(m.StateSize(), 2 * 12 + 1);
  const VehicleDynamics v(m, conditions, Table());
  std::vector<double> x = v.InitialState();
  IntegratorOptions o = v.SolverOptions(IntegratorOptions{}, 1e-8);
  o.rtol = 1e-8;
  o.atol = 1e-11;
  o = v.SolverOptions(o, 1e-9);
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, o, 0.0, x.data());
  ASSERT_TRUE(in.Advance(3.0, x.data())) << in.error();
  EXPECT_NEAR(x[12 + 8], -mg / c, 1e-4 * mg / c);  // sinking speed
  const double extension = x[12 + 2], damper = x[24];
  EXPECT_NEAR(k * (extension - damper), -mg, 1e-4 * mg);  // the spring carries the weight
  // the step response's ramp asymptote (Laplace, s -> 0): -(mg/c) t - mg/k + m mg / c^2
  EXPECT_NEAR(extension, -mg / c * 3.0 - mg / k + 1000.0 * mg / (c * c), 1e-6);
  // a damper whose force does not rise with the rate cannot sit in series
  VehicleModel bad = m;
  bad.bipolars[0].force_of_rate = Curve{{0.0, 1.0}, {0.0, 0.0}};
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("series stiffness"), std::string::npos) << why;
}

TEST(ForceElements, FrictionHoldsOrSlipsAsCoulombSays) {
  // the block hangs on a vertical friction element only. With F0 = 2 m g it
  // creeps at v = -v_reg atanh(1/2) (regularisation); with F0 = m g / 2 it
  // falls at g / 2 once |v| >> v_reg (tanh within 1e-6 after 0.1 s)
  for (double ratio : {2.0, 0.5}) {
    VehicleModel m = BlockModel();
    const RunConditions conditions = BlockConditions();
    FrictionElement f;
    f.name = "damper";
    f.body_a = -1;
    f.body_b = 1;
    f.point = Eigen::Vector3d(5.0, 0.0, 1.0);
    f.axis = 2;
    f.force = ratio * 1000.0 * 9.81;
    f.velocity = 1e-3;
    m.frictions.push_back(f);
    const VehicleDynamics v(m, conditions, Table());
    std::vector<double> x = v.InitialState(), xdot(x.size());
    IntegratorOptions o;
    o.rtol = 1e-8;
    o.atol = 1e-11;
    Integrator in(
        x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, o, 0.0, x.data());
    ASSERT_TRUE(in.Advance(0.5, x.data())) << in.error();
    v.Rhs(0.5, x.data(), xdot.data());
    if (ratio > 1.0) {
      EXPECT_NEAR(x[12 + 8], -1e-3 * std::atanh(0.5), 1e-8);
    } else {
      EXPECT_NEAR(xdot[12 + 8], -0.5 * 9.81, 1e-6);
    }
  }
}

TEST(Vehicle, WheelsetsRideTheVerticalIrregularities) {
  // Vehicle 1 at 20 m/s over a 40 m vertical wave, 5 mm on the left rail
  // and 2 mm on the right (a cross-level wave too): each wheelset's centre
  // follows the mean rail height and its roll the cross level
  // (z_l - z_r) / (2 b) (amplitudes 3.5 mm and 2 mrad), up to the varying
  // rail compression: dynamic loads of up to about 10 kN per wheel over
  // 1e8 N/m give 0.1 mm. Measured within 0.085 mm and 0.072 mrad, allowed
  // 0.15 mm and 0.15 mrad
  ContactSettings c;
  c.creep_model = CreepModel::kLinearKalker;
  const VehicleModel m = ManchesterVehicle1();
  RunConditions conditions = RunConditions::AtSpeed(20.0, c);
  IrregularityFileData d;
  const double pi = 3.141592653589793;
  for (double s = -20.0; s <= 100.0; s += 0.25) {
    d.s.push_back(s);
    d.vertical_left.push_back(5e-3 * std::sin(2.0 * pi * s / 40.0));
    d.vertical_right.push_back(2e-3 * std::sin(2.0 * pi * s / 40.0));
    d.lateral_left.push_back(0.0);
    d.lateral_right.push_back(0.0);
  }
  TrackInput track;
  track.irregularities = RailIrregularities(d, 1.0);
  const VehicleDynamics v(m, conditions, Table(), track);
  std::vector<double> x = v.InitialState();
  const double b = 0.5 * Table().data().running_circles_m;
  // the static height, without the rails' offsets at the start
  std::vector<double> z_static(7);
  for (int w = 3; w < 7; ++w) {
    const RailOffsets r = track.irregularities.At(v.Station(0.0, w));
    z_static[w] = x[StateLayout::Index(w, Coordinate::kZ)] - 0.5 * (r.z[0] + r.z[1]);
  }
  IntegratorOptions o;
  o.rtol = 1e-5;
  o.atol = 1e-8;
  Integrator in(
      x.size(), [&](double t, const double* s, double* dd) { return v.Rhs(t, s, dd); }, o, 0.0, x.data());
  double worst_z = 0.0, worst_roll = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double t = 0.01 * k;
    ASSERT_TRUE(in.Advance(t, x.data())) << in.error();
    for (int w = 3; w < 7; ++w) {
      const double* q = x.data() + StateLayout::Index(w, Coordinate::kX);
      const RailOffsets r = track.irregularities.At(v.Station(t, w) + q[0]);
      worst_z = std::max(worst_z, std::abs(q[2] - z_static[w] - 0.5 * (r.z[0] + r.z[1])));
      worst_roll = std::max(worst_roll, std::abs(q[3] - (r.z[0] - r.z[1]) / (2.0 * b)));
    }
  }
  EXPECT_LT(worst_z, 1.5e-4);
  EXPECT_LT(worst_roll, 1.5e-4);
  std::printf("vertical irregularities: wheelset height within %.4f mm, roll within %.4f mrad\n", worst_z * 1e3,
              worst_roll * 1e3);
}

TEST(Vehicle, EccentricWheelsLiftTheWheelsetOnceARevolution) {
  // the free wheelset with both wheels eccentric by 0.4 mm (harmonic, N = 1)
  // at 2 m/s: one revolution per 2 pi r0 / v = 1.45 s, far below the
  // wheelset's bounce on the rails (about 30 Hz), so its centre follows the
  // lift A sin(theta) quasi-statically; 1 % of A allowed for the tabulated
  // lift and the dynamics
  const auto file = std::filesystem::path(FLANGE_SOURCE_DIR) / "runtime/vehicles/free_wheelset.toml";
  VehicleModel m = ReadVehicleFile(file);
  RunConditions conditions = RunConditions::AtSpeed(2.0);
  const double amp = 0.4e-3, r0 = Table().data().r0_m;
  const WheelForm ecc = WheelForm::Harmonic(r0, amp, 1, 0.0);
  conditions.wheel_forms = {{ecc, ecc}};
  const VehicleDynamics v(m, conditions, Table());
  std::vector<double> x = v.InitialState();
  const double z0 = x[2] - ecc.Lift(0.0);
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, {}, 0.0, x.data());
  double worst = 0.0;
  for (int k = 1; k <= 150; ++k) {
    const double t = 0.01 * k;
    ASSERT_TRUE(in.Advance(t, x.data())) << in.error();
    const double theta = 2.0 * t / r0 + x[4];
    if (t > 0.3) worst = std::max(worst, std::abs(x[2] - z0 - amp * std::sin(theta)));
  }
  EXPECT_LT(worst, 0.01 * amp);
}

}  // namespace
}  // namespace flange::runtime
