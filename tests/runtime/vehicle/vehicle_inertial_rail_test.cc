// Tests for the inertial rail (§1.1.3.2 Table 1.1, §1.3.2): rail bodies
// under each wheel with their own lateral, vertical and roll states on a
// bushing to the track bed.
//   - at rest, each rail body is pressed down by its wheel's load: Q / c_z,
//     and rolled by its wheel's moment about the foot: M / c_theta;
//   - a rail body off its wheel oscillates as m w'' + d w' + c w = 0, with
//     the frequency sqrt(c/m - (d/2m)^2) / 2 pi and the decay d / 2m, and
//     rolls as J theta'' + d theta' + c theta = 0;
//   - a degree of freedom switched off holds the rail there rigidly;
//   - the bodies sit on their supports' base, which follows the
//     irregularities: w = b + Q / c_z;
//   - on a support much stiffer than the contact (c = 1e9 N/m, the
//     massless rail's limit of rigid rails), Vehicle 1 over ERRI-high
//     irregularities gives the massless rail's wheel forces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <vector>

#include "flange/formats/irregularity_file.h"
#include "flange/runtime/integrator/integrator.h"
#include "flange/runtime/track/rail_irregularities.h"
#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "flange/runtime/vehicle/vehicle.h"
#include "flange/runtime/vehicle/vehicle_file.h"
#include "runtime/runtime_table.h"

namespace flange::runtime {
namespace {

const ContactTable& Table() { return testing::S1002On60E1RuntimeTable(); }

ContactSettings Inertial() {
  ContactSettings c;
  c.rail_model = RailModel::kInertial;
  return c;
}

// v's state after `duration` at rest from its initial state
std::vector<double> Released(const VehicleDynamics& v, double duration) {
  std::vector<double> x = v.InitialState();
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, v.SolverOptions({}, 1e-5), 0.0,
      x.data());
  EXPECT_TRUE(in.Advance(duration, x.data())) << in.error();
  return x;
}

TEST(InertialRail, AVehicleAtRestDeflectsEachRailByItsWheelLoadOverTheStiffness) {
  // Vehicle 1 released at rest for 1 s: every rail body settles at Q / c_z
  // of the load its wheel puts on it (0.5 % asked; the rest is the
  // creep forces' vertical share and the settling)
  const ContactSettings c = Inertial();
  const VehicleDynamics v(ManchesterVehicle1(), RunConditions::AtSpeed(0.0, c), Table());
  ASSERT_EQ(v.StateSize(), v.model().StateSize() + 4 * v.RailStates());
  const std::vector<double> x = Released(v, 1.0);
  for (int k = 0; k < 4; ++k) {
    WheelsetContacts wc;
    v.Contacts(1.0, x.data(), k, &wc);
    std::array<double, 2> q{}, y{};
    WheelRailContact::WheelForces(wc, &q, &y);
    for (int side = 0; side < 2; ++side) {
      const double w = x[static_cast<std::size_t>(v.RailState(static_cast<std::size_t>(k), side, 1))];
      EXPECT_NEAR(w / (q[static_cast<std::size_t>(side)] / c.rail_vertical_stiffness), 1.0, 0.005)
          << "wheelset " << k + 1 << " side " << side;
      EXPECT_NEAR(wc[static_cast<std::size_t>(side)][0].rail_vertical, w, 1e-15);  // what the results record
    }
  }
}

// A rail body off its wheel (the free wheelset lifted 0.5 m, falling 0.2 m
// in the 0.2 s watched), displaced by 1e-3 along dof and released, rings
// alone: the period of its zero crossings and its envelope's decay.
void ExpectFreeRinging(const VehicleModel& m, const ContactSettings& c, int dof, double inertia, double stiffness,
                       double damping) {
  const VehicleDynamics v(m, RunConditions::AtSpeed(0.0, c), Table());
  std::vector<double> x = v.InitialState();
  x[StateLayout::Index(0, Coordinate::kZ)] += 0.5;
  const int w = v.RailState(0, 0, dof);
  for (int s = 0; s < 2; ++s)
    for (int d = 0; d < kRailDofs; ++d)
      if (v.RailState(0, s, d) >= 0) x[static_cast<std::size_t>(v.RailState(0, s, d))] = 0.0;
  x[static_cast<std::size_t>(w)] = 1e-3;
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, v.SolverOptions({}, 1e-6), 0.0,
      x.data());
  // the upward zero crossings of w over 0.2 s give the damped period
  const double decay = damping / (2.0 * inertia);
  const double omega_d = std::sqrt(stiffness / inertia - decay * decay);
  std::vector<double> crossings;
  double last = x[static_cast<std::size_t>(w)], t_last = 0.0, peak_late = 0.0;
  for (int k = 1; k <= 20000; ++k) {
    const double t = 1e-5 * k;
    ASSERT_TRUE(in.Advance(t, x.data())) << in.error();
    const double now = x[static_cast<std::size_t>(w)];
    if (last < 0.0 && now >= 0.0) crossings.push_back(t_last + (t - t_last) * (-last) / (now - last));
    if (t > 0.15) peak_late = std::max(peak_late, std::abs(now));
    last = now;
    t_last = t;
  }
  ASSERT_GE(crossings.size(), 10u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(period, 2.0 * std::numbers::pi / omega_d, 1e-3 * period);
  // the envelope decays as exp(-d t / 2m): at 0.15 .. 0.2 s at most that
  // of 0.15 s, and at least that of 0.2 s less a tenth of a period's drop
  EXPECT_LE(peak_late, 1e-3 * std::exp(-decay * 0.15) * 1.01);
  EXPECT_GE(peak_late, 1e-3 * std::exp(-decay * 0.2) * 0.99);
  // the other rail does not move
  EXPECT_EQ(x[static_cast<std::size_t>(v.RailState(0, 1, dof))], 0.0);
}

TEST(InertialRail, ARailBodyOffItsWheelRingsAtItsOwnFrequency) {
  const VehicleModel m =
      ReadVehicleFile(std::filesystem::path(FLANGE_SOURCE_DIR) / "runtime/vehicles/free_wheelset.toml");
  ContactSettings c = Inertial();
  c.rail_bodies[0].mass = c.rail_bodies[1].mass = 120.0;
  c.rail_vertical_stiffness = 4.0e7;
  c.rail_vertical_damping = 2.0e3;  // lightly damped, so that it rings
  ExpectFreeRinging(m, c, kRailVertical, 120.0, c.rail_vertical_stiffness, c.rail_vertical_damping);
}

TEST(InertialRail, ARailBodyOffItsWheelRollsAtItsOwnFrequency) {
  // the same for the roll about the rail foot: J theta'' + d theta' + c theta = 0
  const VehicleModel m =
      ReadVehicleFile(std::filesystem::path(FLANGE_SOURCE_DIR) / "runtime/vehicles/free_wheelset.toml");
  ContactSettings c = Inertial();
  c.rail_dofs = {true, true, true};
  for (RailBody& b : c.rail_bodies) {
    b.roll_inertia = 1.2;
    b.roll_stiffness = 8.0e5;
    b.roll_damping = 40.0;
  }
  ExpectFreeRinging(m, c, kRailRoll, 1.2, 8.0e5, 40.0);
}

TEST(InertialRail, AtRestEachRailRollsByItsWheelsMomentAboutTheFoot) {
  // Vehicle 1 at rest with the roll switched on: each rail's roll theta
  // balances its wheel's moment about the foot, c_theta theta = Y (h + z_c)
  // - Q y_c (1 % asked, the settling). The head tilts outward: the normal
  // force's lateral share Y = N sin(gamma) (gamma about 1/40 plus the
  // tread's cone) acts 172 mm above the foot and outweighs the vertical
  // load's lever y_c (under a millimetre). The head's lateral deflection,
  // the gauge's share, is the foot's plus h theta; the vertical deflection
  // is still Q / c_z.
  ContactSettings c = Inertial();
  c.rail_dofs = {true, true, true};
  const VehicleDynamics v(ManchesterVehicle1(), RunConditions::AtSpeed(0.0, c), Table());
  ASSERT_EQ(v.RailStates(), 12);
  const std::vector<double> x = Released(v, 1.0);
  for (int k = 0; k < 4; ++k) {
    WheelsetContacts wc;
    v.Contacts(1.0, x.data(), k, &wc);
    for (int side = 0; side < 2; ++side) {
      const std::size_t si = static_cast<std::size_t>(side);
      const double theta = x[static_cast<std::size_t>(v.RailState(static_cast<std::size_t>(k), side, kRailRoll))];
      const double moment = WheelRailContact::RailRollMoment(wc[si], side, c.rail_bodies[si].roll_depth);
      EXPECT_NEAR(theta * c.rail_bodies[si].roll_stiffness, moment, 0.01 * std::abs(moment))
          << "wheelset " << k + 1 << " side " << side;
      EXPECT_GT(theta, 0.0);
      const double u = x[static_cast<std::size_t>(v.RailState(static_cast<std::size_t>(k), side, kRailLateral))];
      EXPECT_NEAR(wc[si][0].rail_lateral, u + c.rail_bodies[si].roll_depth * theta, 1e-15);
      const VehicleDynamics::RailBodyState b = v.RailBodyAt(1.0, x.data(), static_cast<std::size_t>(k), side);
      EXPECT_NEAR(b.support[kRailRoll], moment, 0.01 * std::abs(moment));  // what the results record
      std::array<double, 2> q{}, y{};
      WheelRailContact::WheelForces(wc, &q, &y);
      EXPECT_NEAR(b.support[kRailVertical] / q[si], 1.0, 0.005);
    }
  }
}

TEST(InertialRail, ADegreeOfFreedomSwitchedOffHoldsTheRail) {
  // vertical only: four states per wheelset, no lateral give (the head's
  // lateral deflection recorded 0), the vertical still Q / c_z
  ContactSettings c = Inertial();
  c.rail_dofs = {false, true, false};
  const VehicleDynamics v(ManchesterVehicle1(), RunConditions::AtSpeed(0.0, c), Table());
  ASSERT_EQ(v.RailStates(), 4);
  EXPECT_EQ(v.RailState(0, 0, kRailLateral), -1);
  EXPECT_EQ(v.RailState(0, 1, kRailVertical), v.model().StateSize() + 1);
  EXPECT_EQ(v.RailRate(0, 1, kRailVertical), v.model().StateSize() + 3);
  const std::vector<double> x = Released(v, 0.5);
  WheelsetContacts wc;
  v.Contacts(0.5, x.data(), 0, &wc);
  std::array<double, 2> q{}, y{};
  WheelRailContact::WheelForces(wc, &q, &y);
  for (int side = 0; side < 2; ++side) {
    const std::size_t si = static_cast<std::size_t>(side);
    EXPECT_EQ(wc[si][0].rail_lateral, 0.0);
    EXPECT_NEAR(x[static_cast<std::size_t>(v.RailState(0, side, kRailVertical))] * c.rail_vertical_stiffness / q[si],
                1.0, 0.005);
  }
}

TEST(InertialRail, TheBodiesCarryTheIrregularitiesToTheContact) {
  // A slow run (5 m/s) over a 20 m vertical wave of 2 mm on both rails:
  // each rail body sits on its support's base, which follows the wave b,
  // pressed down by its wheel: w = b + Q / c_z (down, b = -z_irr). The
  // body moves with its base, so its damper sees only the deflection's
  // rate, and the wheel's load varies little at 5 m/s: 1e-5 m asked (under
  // 1 % of the 1.24 mm static deflection; measured 3.4e-6 m). Were the
  // wave in the contact instead (the bodies off the irregularities), w
  // would stay near Q / c_z and miss by up to the 2 mm amplitude. The
  // deflection the results record is the body's from its base.
  IrregularityFileData d;
  for (double s = -30.0; s <= 60.0; s += 0.25) {
    d.s.push_back(s);
    const double z = 2e-3 * std::sin(2.0 * std::numbers::pi * s / 20.0);
    d.vertical_left.push_back(z);
    d.vertical_right.push_back(z);
    d.lateral_left.push_back(0.0);
    d.lateral_right.push_back(0.0);
  }
  TrackInput track;
  track.irregularities = RailIrregularities(d, 1.0);
  const ContactSettings c = Inertial();
  const VehicleDynamics v(ManchesterVehicle1(), RunConditions::AtSpeed(5.0, c), Table(), track);
  std::vector<double> x = v.InitialState();
  Integrator in(
      x.size(), [&](double t, const double* s, double* dd) { return v.Rhs(t, s, dd); }, v.SolverOptions({}, 1e-5), 0.0,
      x.data());
  const int w = v.model().Wheelsets()[0];
  double worst = 0.0, swing = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.1 * k;
    ASSERT_TRUE(in.Advance(t, x.data())) << in.error();
    WheelsetContacts wc;
    v.Contacts(t, x.data(), 0, &wc);
    std::array<double, 2> q{}, y{};
    WheelRailContact::WheelForces(wc, &q, &y);
    const RailOffsets r =
        v.Rails(t, v.Station(t, w) + x[StateLayout::Index(static_cast<std::size_t>(w), Coordinate::kX)], 0);
    for (std::size_t side = 0; side < 2; ++side) {
      const double body = x[static_cast<std::size_t>(v.RailState(0, static_cast<int>(side), kRailVertical))];
      worst = std::max(worst, std::abs(body - (-r.z[side] + q[side] / c.rail_vertical_stiffness)));
      swing = std::max(swing, std::abs(r.z[side]));
      EXPECT_NEAR(wc[side][0].rail_vertical, body + r.z[side], 1e-15);
    }
  }
  EXPECT_GT(swing, 1.9e-3);  // the wave was under the wheels
  EXPECT_LT(worst, 1e-5);
  std::printf("bodies on the wave: within %.2e m of b + Q / c_z\n", worst);
}

// Q and Y of every wheel every 5 ms over `duration` at 50 m/s on a track
// whose rails carry the sum of sines below, on the rail model of c
std::vector<std::array<double, 16>> WheelForcesOverIrregularRails(ContactSettings c, double duration) {
  c.creep_model = CreepModel::kLinearKalker;
  c.rail_vertical_stiffness = c.rail_lateral_stiffness = 1e9;  // far stiffer than the contact
  IrregularityFileData d;
  // wavelengths 3 .. 50 m, amplitudes of the ERRI-high range, fixed phases
  const double pi = std::numbers::pi;
  const std::array<double, 5> length{50.0, 23.0, 11.0, 6.1, 3.3}, amp{3e-3, 1.5e-3, 0.8e-3, 0.4e-3, 0.2e-3};
  for (double s = -30.0; s <= 50.0 * duration + 30.0; s += 0.25) {
    double lat = 0.0, vert_l = 0.0, vert_r = 0.0;
    for (std::size_t k = 0; k < length.size(); ++k) {
      lat += amp[k] * std::sin(2.0 * pi * s / length[k] + 0.7 * static_cast<double>(k));
      vert_l += amp[k] * std::sin(2.0 * pi * s / length[k] + 1.9 * static_cast<double>(k));
      vert_r += amp[k] * std::sin(2.0 * pi * s / length[k] + 1.3 + 0.4 * static_cast<double>(k));
    }
    d.s.push_back(s);
    d.vertical_left.push_back(vert_l);
    d.vertical_right.push_back(vert_r);
    d.lateral_left.push_back(lat);
    d.lateral_right.push_back(lat);
  }
  TrackInput track;
  track.irregularities = RailIrregularities(d, 1.0);
  const VehicleDynamics v(ManchesterVehicle1(), RunConditions::AtSpeed(50.0, c), Table(), track);
  std::vector<double> x = v.InitialState();
  IntegratorOptions o;
  o.rtol = 1e-4;
  Integrator in(
      x.size(), [&](double t, const double* s, double* dd) { return v.Rhs(t, s, dd); }, v.SolverOptions(o, 1e-5), 0.0,
      x.data());
  std::vector<std::array<double, 16>> out;
  for (int k = 1; 0.005 * k <= duration + 1e-9; ++k) {
    const double t = 0.005 * k;
    EXPECT_TRUE(in.Advance(t, x.data())) << in.error();
    std::array<double, 16> row{};
    for (int w = 0; w < 4; ++w) {
      WheelsetContacts wc;
      v.Contacts(t, x.data(), w, &wc);
      std::array<double, 2> q{}, y{};
      WheelRailContact::WheelForces(wc, &q, &y);
      for (std::size_t side = 0; side < 2; ++side) {
        row[4 * static_cast<std::size_t>(w) + side] = q[side];
        row[4 * static_cast<std::size_t>(w) + 2 + side] = y[side];
      }
    }
    out.push_back(row);
  }
  return out;
}

TEST(InertialRail, OnAStiffSupportItGivesTheMasslessRailsWheelForces) {
  // the two rail models in the limit where they are one (rigid rails: the
  // contact's Hertz spring alone, the rail bodies' motion negligible). Over
  // 1..6 s: the mean Q within 0.5 % of the static load, the RMS of Y within
  // 2 % (measured on ERRI high over 20 s: 0.1 %; the docs' band for the
  // default, softer support is wider, see docs/commands/run.md)
  ContactSettings massless;
  const auto a = WheelForcesOverIrregularRails(massless, 6.0);
  const auto b = WheelForcesOverIrregularRails(Inertial(), 6.0);
  ASSERT_EQ(a.size(), b.size());
  const double load = 54.5e3;
  double worst_rms = 0.0, worst_mean = 0.0;
  for (std::size_t j = 0; j < 16; ++j) {
    double mean_a = 0.0, mean_b = 0.0, sq_a = 0.0, sq_b = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 200; i < a.size(); ++i, ++n) {
      mean_a += a[i][j];
      mean_b += b[i][j];
      sq_a += a[i][j] * a[i][j];
      sq_b += b[i][j] * b[i][j];
    }
    mean_a /= static_cast<double>(n);
    mean_b /= static_cast<double>(n);
    const bool is_q = j % 4 < 2;
    worst_mean = std::max(worst_mean, std::abs(mean_b - mean_a) / load);
    if (!is_q) {
      const double ra = std::sqrt(sq_a / static_cast<double>(n)), rb = std::sqrt(sq_b / static_cast<double>(n));
      worst_rms = std::max(worst_rms, std::abs(rb / ra - 1.0));
    }
    if (is_q) {
      EXPECT_NEAR(mean_b, mean_a, 0.005 * load) << "Q of wheel " << j;
    } else {
      const double rms_a = std::sqrt(sq_a / static_cast<double>(n)), rms_b = std::sqrt(sq_b / static_cast<double>(n));
      EXPECT_NEAR(rms_b / rms_a, 1.0, 0.02)
          << "Y of wheel " << j << ": RMS " << rms_a << " massless, " << rms_b << " inertial";
      EXPECT_NEAR(mean_b, mean_a, 0.005 * load) << "Y of wheel " << j;
    }
  }
  std::printf("stiff support: means within %.3f %% of the static load, RMS of Y within %.2f %%\n", 100.0 * worst_mean,
              100.0 * worst_rms);
}

}  // namespace
}  // namespace flange::runtime
