// Tests of the cog railway (§1.5): the representative rack railcar
// (runtime/vehicles/rack_railcar.toml) climbing onto a 125 per mille rack
// gradient in its shipped scenario (rack_railcar_gradient.toml), its four
// pinions driven by the PI speed control of §1.5.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/run_setup.h"
#include "flange/runtime/run/scenario_file.h"
#include "runtime/run_inputs.h"

namespace flange::runtime {
namespace {

namespace fs = std::filesystem;
const fs::path kScenario = fs::path(FLANGE_SOURCE_DIR) / "runtime" / "scenarios" / "rack_railcar_gradient.toml";

Scenario RackRailcar(std::vector<std::string> sets) {
  const fs::path in = testing::RunInputs("cog");
  sets.push_back("contact.table=" + testing::HeaderTable(in, kScenario).string());
  return ReadScenario(kScenario, sets);
}

std::vector<double> Series(const fs::path& file, const std::string& path) {
  return h5::Reader(file, h5::kResultsKind, h5::kResultsVersion).ReadDataset(path).values;
}

// the grade's pull on the whole railcar: M g sin(atan(0.125))
double GradePull(const VehicleDynamics& v) {
  double mass = 0.0;
  for (const BodyDef& b : v.model().bodies) mass += b.mass;
  return mass * v.model().gravity * 0.125 / std::sqrt(1.0 + 0.125 * 0.125);
}

// the four racks' forces along the track on the pinions at output i (their
// mesh forces: the line of action along -x, the pinion pushed forward)
double RackForces(const fs::path& out, std::size_t i) {
  double f = 0.0;
  for (int k = 1; k <= 4; ++k) f += Series(out, "/elements/rack_" + std::to_string(k) + "/mesh_force")[i];
  return f;
}

TEST(CogRailway, HoldsItsSetSpeedOnTheGradient) {
  // The PI control's integral holds the speed error at zero once the whole
  // railcar is on the grade (its rear axle past the vertical arc's end at
  // s = 90 m from t = 17.8 s): over the last 8 s the speed stays within
  // 1e-4 of v* (the loop's w = 2 rad/s settles the arc's transient to
  // e^(-0.7 * 2 * 10) = 1e-6 of it), the racks carry the grade's pull on
  // the railcar within 0.1 % (what the free-rolling wheels' creep
  // resistance adds: 0.01 % here), and each pinion rolls on its rack: its
  // spin beyond v / r_p below 1e-5 v / r_p, its rack force steady (its
  // standard deviation below 1e-3 of its mean: without the solver's
  // stability limit detection BDF 3-5 rang the meshes at 200 Hz, +-15 %).
  const fs::path out = testing::RunInputs("cog") / "gradient.h5";
  const Scenario s = RackRailcar({});
  ASSERT_TRUE(RunScenario(s, out).ok);
  const std::vector<double> t = Series(out, "/time"), v = Series(out, "/speed");
  const double pull = GradePull(*SetUpRun(s).dynamics), r_p = 24 * 0.1 / (2 * std::numbers::pi);
  double worst_speed = 0.0, worst_spin = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 28.0) continue;
    worst_speed = std::max(worst_speed, std::abs(v[i] / 5.0 - 1.0));
    for (int k = 1; k <= 4; ++k)
      worst_spin = std::max(
          worst_spin, std::abs(Series(out, "/bodies/pinion_" + std::to_string(k) + "/pitch_rate")[i]) * r_p / 5.0);
  }
  EXPECT_LT(worst_speed, 1e-4);
  EXPECT_LT(worst_spin, 1e-5);
  for (int k = 1; k <= 4; ++k) {
    const std::vector<double> f = Series(out, "/elements/rack_" + std::to_string(k) + "/mesh_force");
    double sum = 0.0, sum2 = 0.0, n = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= 28.0) sum += f[i], sum2 += f[i] * f[i], n += 1.0;
    const double mean = sum / n;
    EXPECT_LT(std::sqrt(std::max(0.0, sum2 / n - mean * mean)), 1e-3 * mean) << "rack " << k;
  }
  EXPECT_NEAR(RackForces(out, t.size() - 1) / pull, 1.0, 1e-3);
  // the drives' effort as the results give it: the racks' forces
  EXPECT_NEAR(Series(out, "/traction/tractive_effort").back() / RackForces(out, t.size() - 1), 1.0, 1e-3);
  // and the report draws it: speed and effort, the racks' forces
  const fs::path report = testing::RunInputs("cog") / "report";
  fs::remove_all(report);
  testing::Flange("report " + out.string() + " -o " + report.string());
  for (const char* figure : {"traction_and_brakes.png", "meshes.png", "wheel_forces_4.png"})
    EXPECT_GT(fs::file_size(report / figure), 1000u) << figure;
}

TEST(CogRailway, StartsOnTheGradientWithoutAJump) {
  // Started with the whole railcar on the grade, M0 balances the grade's
  // pull (GradeBalanceTorque) and the consistent start sets each pinion
  // against its rack at its share: the racks' forces at t = 0 are the
  // pull within 0.5 % (the wheels' rolling resistance and the suspension's
  // first milliseconds aside), and the speed stays within 1 % of v* over
  // the first 2 s (unbalanced, the railcar would lose 2.4 m/s): the start
  // does not preload the traction rods along x with the car body's share
  // of the pull (39 kN on 2 x 10 MN/m, 2 mm), so the car body swings by
  // that at 4 Hz, +-0.05 m/s.
  const fs::path out = testing::RunInputs("cog") / "on_grade.h5";
  const Scenario s = RackRailcar({"track.start=100", "run.duration=2"});
  ASSERT_TRUE(RunScenario(s, out).ok);
  const double pull = GradePull(*SetUpRun(s).dynamics);
  EXPECT_NEAR(RackForces(out, 0) / pull, 1.0, 5e-3);
  double worst = 0.0;
  for (double v : Series(out, "/speed")) worst = std::max(worst, std::abs(v / 5.0 - 1.0));
  EXPECT_LT(worst, 1e-2);
}

TEST(CogRailway, RefusesAControlThatCannotHold) {
  // the PI control sets the torques itself: not with a throttle, and not
  // beside the speed controller that would hold the vehicle on v* too
  EXPECT_THROW(RackRailcar({"traction.throttle=1"}), InputError);
  const Scenario s = RackRailcar({"run.speed_mode=controller"});
  EXPECT_THROW(SetUpRun(s), InputError);
}

}  // namespace
}  // namespace flange::runtime
