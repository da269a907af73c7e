// Tests of the shipped locomotive (runtime/vehicles/bobo_locomotive.toml,
// representative) in its shipped scenarios: it pulls away along its
// tractive effort curve, its wheels slip when the effort exceeds adhesion,
// and it brakes to a stop within v0^2 M_eff / (2 F), which the report draws;
// and of its axle-hung variant (bobo_locomotive_axle_hung.toml): motors as
// jointed bodies, geared to their axles, their noses on the bogie frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/run_setup.h"
#include "flange/runtime/run/scenario_file.h"
#include "flange/runtime/run/start_forces.h"
#include "runtime/run_inputs.h"
#include "runtime/vehicle/longitudinal.h"

namespace flange::runtime {
namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(FLANGE_SOURCE_DIR) / "runtime" / "scenarios";

// the shipped scenario on the locomotive's table (its header's command)
Scenario Locomotive(const std::string& name, std::vector<std::string> sets) {
  const fs::path in = testing::RunInputs("locomotive");
  const fs::path file = kScenarios / (name + ".toml");
  sets.push_back("contact.table=" + testing::HeaderTable(in, file).string());
  if (name == "locomotive_traction" || name == "locomotive_axle_hung_traction")
    sets.push_back("irregularities.file=" + (in / "erri_high.h5").string());
  return ReadScenario(file, sets);
}

std::vector<double> Series(const fs::path& file, const std::string& path) {
  return h5::Reader(file, h5::kResultsKind, h5::kResultsVersion).ReadDataset(path).values;
}

double HalfThrottleEffort(double v) {
  // bobo_traction.txt's position 2 of 4: min(150 kN, 2.7 MW / v)
  return std::min(150e3, 2.7e6 / v);
}

// runs s into out and checks its pull-away at half throttle: the effort
// within 1 % of the curve at every output, the speed gained within 1 % of
// the integral of (F - R) / M_eff
void ExpectPullAway(const Scenario& s, const fs::path& out) {
  ASSERT_TRUE(RunScenario(s, out).ok);
  const std::vector<double> v = Series(out, "/speed"), f = Series(out, "/traction/tractive_effort"),
                            r = Series(out, "/resistance");
  double worst = 0.0, impulse = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    worst = std::max(worst, std::abs(f[i] / HalfThrottleEffort(v[i]) - 1.0));
    if (i > 0) impulse += 0.5 * s.output_step * (f[i] - r[i] + f[i - 1] - r[i - 1]);
  }
  EXPECT_LT(worst, 0.01);
  const double m_eff = flange::testing::EffectiveMass(*SetUpRun(s).dynamics);
  EXPECT_GT(v.back() - v.front(), 8.0);  // it does pull away
  EXPECT_NEAR((v.back() - v.front()) / (impulse / m_eff), 1.0, 0.01);
}

TEST(Locomotive, PullsAwayAlongItsTractiveEffortCurve) {
  // locomotive_traction.toml for 8 s (20 to about 30 m/s) on its ERRI-high
  // track. The effort recorded is the characteristic at each wheel's
  // circumferential speed: within 1 % of the curve at the car body's speed
  // (the creepage, ~0.3 %, and the table's linear steps between its rows,
  // 0.15 %). The speed gained matches the integral of (F - R) / M_eff, R
  // the running resistance from the creep forces, within 1 % (the car
  // body's surge on its traction rods and the start's settling; measured
  // 0.45 % and 0.04 %).
  const Scenario s = Locomotive("locomotive_traction", {"run.duration=8"});
  const fs::path out = testing::RunInputs("locomotive") / "traction.h5";
  ExpectPullAway(s, out);
}

TEST(Locomotive, AxleHungMotorsPullAwayAlongTheCurve) {
  // The same pull-away with the drive as bodies: the effort at each
  // wheel's speed within 1 % of the curve, and the speed gained the
  // integral of (F - R) / M_eff within 1 %, M_eff now holding the rotors'
  // J (i / r0)^2 as the geared bodies they are (measured 0.52 % and
  // 0.06 %). The start is consistent (VehicleDynamics::SettleJoints): the
  // gear meshes start at their steady force: within 1 % of the straight
  // line fitted to the next second (the effort falls with the speed; the
  // irregularities move it), measured 0.23 %. Without the suspension's
  // preload along x the start was 8.3 % short of it (the wheelsets pulled
  // ahead of their bogies); without the consistent start at all the mesh
  // starts at 0, and the effort is 0.74 % off the curve instead of 0.52 %.
  const Scenario s = Locomotive("locomotive_axle_hung_traction", {"run.duration=8"});
  const fs::path out = testing::RunInputs("locomotive") / "axle_hung.h5";
  ExpectPullAway(s, out);
  const std::vector<double> t = Series(out, "/time"), mesh = Series(out, "/elements/motor_1_gear/mesh_force");
  // the least-squares line through (t, mesh) over 0.2 .. 1.2 s, at t = 0
  double n = 0.0, st = 0.0, sf = 0.0, stt = 0.0, stf = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 0.2 && t[i] <= 1.2) n += 1.0, st += t[i], sf += mesh[i], stt += t[i] * t[i], stf += t[i] * mesh[i];
  const double slope = (n * stf - st * sf) / (n * stt - st * st), steady = (sf - slope * st) / n;
  EXPECT_GT(std::abs(steady), 30e3);  // N: the mesh carries the drive
  EXPECT_NEAR(mesh.front() / steady, 1.0, 0.01);
}

TEST(Locomotive, AxleHungMotorsHangTheirTorqueOnTheirNoses) {
  // At a held speed (the controller takes the effort) each motor unit,
  // turning about its axle, balances the gear wheel's torque F_w r0 (F_w a
  // quarter of the effort) by its nose: the nose force is its static share
  // (m_casing g a_casing + m_rotor g a_gear) / a_nose plus or minus F_w r0
  // / a_nose, more on the motors behind their axles (1, 3), less on those
  // ahead (2, 4): the weight transfer of nose-suspended drives. Means over
  // a second within 1 % of the transfer (measured 0.02-0.28 %).
  const Scenario s = Locomotive("locomotive_axle_hung_traction", {"run.duration=3", "run.speed_mode=controller"});
  const fs::path out = testing::RunInputs("locomotive") / "axle_hung_held.h5";
  ASSERT_TRUE(RunScenario(s, out).ok);
  const std::vector<double> t = Series(out, "/time"), f = Series(out, "/traction/tractive_effort");
  auto mean = [&](const std::vector<double>& y) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= 2.0) sum += y[i], ++n;
    return sum / n;
  };
  const double g = 9.81, r0 = 0.625, a_nose = 0.95;
  const double static_nose = (1900.0 * g * 0.35 + 600.0 * g * 0.5) / a_nose;
  const double transfer = 0.25 * mean(f) * r0 / a_nose;
  EXPECT_GT(transfer, 15e3);  // N: it pulls
  for (int k = 1; k <= 4; ++k) {
    const double nose = mean(Series(out, "/elements/motor_" + std::to_string(k) + "_nose/force_z"));
    const double sign = k % 2 == 1 ? 1.0 : -1.0;
    EXPECT_NEAR(nose, static_nose + sign * transfer, 0.01 * transfer) << "motor " << k;
  }
}

TEST(Locomotive, AxleHungStartForcesListTheGearsAndJoints) {
  // flange-run --forces-at-start: the four meshes already carrying the
  // drive at the settled start (more than 30 kN each: the wheel's share
  // of the 135 kN effort through r0 / r_gear, 51 kN, less what turns the
  // rotor and the wheelset, which alone take up the effort in the first
  // instant), the first motor's as its run records it at t = 0, and each
  // joint's reaction beside the elements
  const Scenario s = Locomotive("locomotive_axle_hung_traction", {"run.duration=0.01"});
  const RunSetup setup = SetUpRun(s);
  const StartForces f = ForcesAtStart(*setup.dynamics, setup.x0);
  const fs::path out = testing::RunInputs("locomotive") / "axle_hung_start.h5";
  ASSERT_TRUE(RunScenario(s, out).ok);
  const double recorded = Series(out, "/elements/motor_1_gear/mesh_force").front();
  int gears = 0, joints = 0;
  for (const StartForceRow& r : f.rows) {
    if (r.kind == "gear") {
      ++gears;
      EXPECT_GT(std::abs(r.force.z()), 30e3) << r.name;
    }
    if (r.name == "motor 1 gear") {
      // the results' compact storage keeps about six digits
      EXPECT_NEAR(std::abs(r.force.z()), std::abs(recorded), 1e-5 * std::abs(recorded));
    }
    if (r.kind == "joint") ++joints;
  }
  EXPECT_EQ(gears, 4);
  EXPECT_EQ(joints, 8);
}

TEST(Locomotive, ItsWheelsSlipWhenTheEffortExceedsAdhesion) {
  // full throttle, 270 kN at 20 m/s, on a wet rail (friction 0.2: mu N =
  // 165 kN): every wheelset spins up past 0.5 m/s of slip, each wheel's
  // creep force at the friction limit (adhesion_use 1 within 3 %), and the
  // effort, read at the spinning wheels' speed, falls below the curve at
  // the car body's
  const Scenario s =
      Locomotive("locomotive_traction", {"run.duration=3", "traction.throttle=4", "contact.friction=0.2"});
  const fs::path out = testing::RunInputs("locomotive") / "slip.h5";
  ASSERT_TRUE(RunScenario(s, out).ok);
  const double r0 = 0.625, v_end = Series(out, "/speed").back();
  for (int k = 1; k <= 4; ++k) {
    const std::string b = "/bodies/wheelset_" + std::to_string(k) + "/";
    const double slip = Series(out, b + "pitch_rate").back() * r0 - Series(out, b + "x_rate").back();
    EXPECT_GT(slip, 0.5) << b;
    for (const char* side : {"left", "right"})
      EXPECT_NEAR(Series(out, "/wheelset" + std::to_string(k) + "/" + side + "/adhesion_use").back(), 1.0, 0.03)
          << k << side;
  }
  EXPECT_LT(Series(out, "/traction/tractive_effort").back(), 2.0 * HalfThrottleEffort(v_end));
}

TEST(Locomotive, BrakesToAStopWithinTheDistanceItsEffectiveMassGives) {
  // locomotive_braking.toml: 160 kN on its discs from 30 m/s. The car body
  // stops within v0^2 M_eff / (2 F) (253 m), less the running resistance's
  // share: 1 % asked (measured 0.01 %).
  const Scenario s = Locomotive("locomotive_braking", {});
  const fs::path out = testing::RunInputs("locomotive") / "braking.h5";
  ASSERT_TRUE(RunScenario(s, out).ok);
  const std::vector<double> v = Series(out, "/speed");
  double run = 0.0;
  for (std::size_t i = 1; i < v.size(); ++i) run += 0.5 * s.output_step * (v[i] + v[i - 1]);
  const double m_eff = flange::testing::EffectiveMass(*SetUpRun(s).dynamics);
  const double v0 = 30.0, force = 160e3;
  EXPECT_NEAR(run / (v0 * v0 * m_eff / (2.0 * force)), 1.0, 0.01);
  // stopped by 17 s: the car body then rocks on its traction rods (their
  // 93 kN let go, about 0.1 m/s at 2 Hz) about a standstill, neither
  // creeping on nor rolling back
  const std::size_t from = static_cast<std::size_t>(17.0 / s.output_step);
  double mean = 0.0;
  for (std::size_t i = from; i < v.size(); ++i) mean += v[i] / static_cast<double>(v.size() - from);
  EXPECT_LT(std::abs(mean), 0.005);
  // and the report draws it: its speed and braking force, each wheel's
  // adhesion use
  const fs::path report = testing::RunInputs("locomotive") / "braking_report";
  fs::remove_all(report);
  testing::Flange("report " + out.string() + " -o " + report.string());
  for (const char* figure : {"traction_and_brakes.png", "adhesion_use.png", "wheel_forces_4.png"})
    EXPECT_GT(fs::file_size(report / figure), 1000u) << figure;
}

}  // namespace
}  // namespace flange::runtime
