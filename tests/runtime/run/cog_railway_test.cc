// Tests of the cog railway (§1.5): the representative rack railcar
// (runtime/vehicles/rack_railcar.toml) climbing onto a 125 per mille rack
// gradient in its shipped scenario (rack_railcar_gradient.toml), its four
// pinions driven by the PI speed control of §1.5.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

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

// the one line that reading or setting up the railcar's run refuses it with ("" when it does not)
std::string SetUpError(std::vector<std::string> sets) {
  try {
    (void)SetUpRun(RackRailcar(std::move(sets)));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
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

// the same over the whole run
std::vector<double> RackForces(const fs::path& out) {
  std::vector<double> f = Series(out, "/elements/rack_1/mesh_force");
  for (int k = 2; k <= 4; ++k) {
    const std::vector<double> one = Series(out, "/elements/rack_" + std::to_string(k) + "/mesh_force");
    for (std::size_t i = 0; i < f.size(); ++i) f[i] += one[i];
  }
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
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 28.0) worst_speed = std::max(worst_speed, std::abs(v[i] / 5.0 - 1.0));
  for (int k = 1; k <= 4; ++k) {
    const std::vector<double> spin = Series(out, "/bodies/pinion_" + std::to_string(k) + "/pitch_rate");
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= 28.0) worst_spin = std::max(worst_spin, std::abs(spin[i]) * r_p / 5.0);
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
  // against its rack at its share, and preloads the suspension along x so
  // that every body starts accelerating as the car body (the traction
  // rods with the car body's share of the pull, 39 kN on 2 x 10 MN/m, the
  // primary with each wheelset's), each wheelset rolling at the creepage
  // its load needs: the racks' forces at t = 0 are the pull
  // within 0.5 % (the wheels' rolling resistance aside), and the speed
  // stays within 0.2 % of v* over the first 2 s (measured 0.074 %; 0.41 %
  // without the preload, the car body swinging 2 mm at 4 Hz; unbalanced,
  // the railcar would lose 2.4 m/s).
  const fs::path out = testing::RunInputs("cog") / "on_grade.h5";
  const Scenario s = RackRailcar({"track.start=100", "run.duration=2"});
  ASSERT_TRUE(RunScenario(s, out).ok);
  const double pull = GradePull(*SetUpRun(s).dynamics);
  EXPECT_NEAR(RackForces(out, 0) / pull, 1.0, 5e-3);
  double worst = 0.0;
  for (double v : Series(out, "/speed")) worst = std::max(worst, std::abs(v / 5.0 - 1.0));
  EXPECT_LT(worst, 2e-3);
  // Started on the vertical arc, where the grade differs under each body,
  // the racks' forces follow the growing pull without ringing: none moves
  // by more than 500 N between outputs 5 ms apart (measured 214 N;
  // without the preload the front bogie's wheelsets and pinions rang along
  // x at 23 Hz, +-6 kN, up to 7.3 kN between outputs)
  const fs::path arc = testing::RunInputs("cog") / "on_arc.h5";
  ASSERT_TRUE(RunScenario(RackRailcar({"track.start=50", "run.duration=2"}), arc).ok);
  double jump = 0.0;
  for (int k = 1; k <= 4; ++k) {
    const std::vector<double> f = Series(arc, "/elements/rack_" + std::to_string(k) + "/mesh_force");
    for (std::size_t i = 1; i < f.size(); ++i) jump = std::max(jump, std::abs(f[i] - f[i - 1]));
  }
  EXPECT_LT(jump, 500.0);
}

TEST(CogRailway, ClimbsFromTheLevelOntoItsRackSection) {
  // The rack begins at s = 25 m on the level, 15 m before the grade's
  // vertical arc (track.rack): each pinion's force and drive are nil until
  // it reaches the rack, so the railcar coasts until its front pinion meets
  // it (t = 0.44 s), and every pinion is in full mesh before the arc's
  // grade has grown. Once the whole railcar is on the grade it holds v* as
  // on a rack along the whole run: over the last 8 s of 30 s its speed
  // within 1e-4 of v* and the racks' forces the grade's pull within 0.1 %
  // (as HoldsItsSetSpeedOnTheGradient).
  const fs::path out = testing::RunInputs("cog") / "rack_section_climb.h5";
  const Scenario s = RackRailcar({"track.rack=[[25, 1000]]", "run.duration=30"});
  ASSERT_TRUE(RunScenario(s, out).ok);
  const std::vector<double> t = Series(out, "/time"), v = Series(out, "/speed");
  const std::vector<double> effort = Series(out, "/traction/tractive_effort");
  for (int k = 1; k <= 4; ++k) {
    const std::string rack = "/elements/rack_" + std::to_string(k);
    const std::vector<double> e = Series(out, rack + "/engagement"), f = Series(out, rack + "/mesh_force");
    EXPECT_EQ(e.front(), 0.0) << k;
    EXPECT_EQ(e.back(), 1.0) << k;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (e[i] == 0.0) {
        ASSERT_EQ(f[i], 0.0) << k << " at t = " << t[i];
      }
  }
  EXPECT_EQ(effort.front(), 0.0);  // no pinion meshes at the start: no drive
  double worst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 22.0) worst = std::max(worst, std::abs(v[i] / 5.0 - 1.0));
  EXPECT_LT(worst, 1e-4);
  EXPECT_NEAR(RackForces(out).back() / GradePull(*SetUpRun(s).dynamics), 1.0, 1e-3);
}

TEST(CogRailway, APinionEntersOutOfPhaseAndFindsTheNextGap) {
  // On the level (the grade moved 200 m away) through a rack from s = 30 to
  // 80 m, its entry and exit 3 m each. Pinion 1 starts turned 0.2 rad on
  // its bearings ([initial] "pinion 1 bearings.coordinate", kept by the
  // consistent start): its teeth r_p 0.2 = 76.4 mm ahead of the rack's
  // teeth, nearer the next gap (100 mm) than its own. In the entry the
  // entry piece's springs turn it into that gap: in full mesh its
  // coordinate is within 1 mm (at the pitch circle) of 0.1 / r_p, and the
  // force of the capture stays with the springs: below 10 kN (4.0 kN
  // here), a fifth or less of what an entry as stiff as the teeth gives
  // (track.rack_entry_stiffness = k_rack, the share then the depth itself:
  // 40 kN, the teeth's 2e8 N/m acting on the 23.6 mm mismatch already at a
  // shallow depth). Off the rack, before and after, every mesh force and
  // the drives' effort are nil, and pinion 1 turns on freely at the spin
  // it left the rack with (within 1e-3 rad/s).
  const auto run = [](const std::string& name, std::vector<std::string> more) {
    std::vector<std::string> sets = {"track.grade_lead_in=200", "track.rack=[[30, 80]]", "run.duration=25",
                                     "initial.pinion 1 bearings.coordinate=0.2"};
    sets.insert(sets.end(), more.begin(), more.end());
    const fs::path out = testing::RunInputs("cog") / name;
    EXPECT_TRUE(RunScenario(RackRailcar(sets), out).ok);
    return out;
  };
  const fs::path out = run("rack_section_level.h5", {});
  const double r_p = 24 * 0.1 / (2 * std::numbers::pi);
  const std::vector<double> t = Series(out, "/time"), effort = Series(out, "/traction/tractive_effort");
  const std::vector<double> turn = Series(out, "/elements/pinion_1_bearings/coordinate");
  const std::vector<double> e1 = Series(out, "/elements/rack_1/engagement");
  const std::vector<double> f1 = Series(out, "/elements/rack_1/mesh_force");
  const std::vector<double> spin = Series(out, "/bodies/pinion_1/pitch_rate");
  EXPECT_NEAR(turn.front(), 0.2, 2e-6);  // as given, to the digits the results keep at rtol 1e-4
  std::vector<double> depth(t.size(), 0.0);
  for (int k = 1; k <= 4; ++k) {
    const std::string rack = "/elements/rack_" + std::to_string(k);
    const std::vector<double> e = Series(out, rack + "/engagement"), f = Series(out, rack + "/mesh_force");
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (e[i] == 0.0) {
        ASSERT_EQ(f[i], 0.0) << k << " at t = " << t[i];
      }
      depth[i] += e[i];
    }
  }
  bool all_off = false;
  std::size_t meshed = 0, left = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (e1[i] == 1.0 && left == 0) meshed = i;
    if (meshed > 0 && e1[i] == 0.0 && left == 0) left = i;
    if (depth[i] == 0.0 && meshed > 0) {
      all_off = true;
      ASSERT_EQ(effort[i], 0.0) << t[i];
    }
  }
  ASSERT_GT(meshed, 0u);
  ASSERT_GT(left, meshed);
  EXPECT_TRUE(all_off);
  EXPECT_NEAR(turn[meshed] * r_p, 0.1, 1e-3);
  for (std::size_t i = left; i < t.size(); ++i) EXPECT_NEAR(spin[i], spin[left], 1e-3) << t[i];
  double peak = 0.0, stiff = 0.0;
  for (double f : f1) peak = std::max(peak, std::abs(f));
  for (double f :
       Series(run("rack_section_stiff_entry.h5", {"track.rack_entry_stiffness=2e8"}), "/elements/rack_1/mesh_force"))
    stiff = std::max(stiff, std::abs(f));
  EXPECT_LT(peak, 10e3);
  EXPECT_GT(stiff, 5.0 * peak);
}

TEST(CogRailway, RefusesRackSectionsItCannotUse) {
  // sections out of order, an entry without a rack, and a rack under a
  // vehicle without pinions
  EXPECT_NE(SetUpError({"track.rack=[[30, 80], [70, 100]]"}).find("rack section 2 [70, 100] must begin after"),
            std::string::npos);
  EXPECT_NE(SetUpError({"track.rack=[[30, 33]]"}).find("shorter than its entry and exit"), std::string::npos);
  EXPECT_NE(SetUpError({"track.rack_entry=2"}).find("give track.rack"), std::string::npos);
  EXPECT_NE(SetUpError({"track.rack=[[30, 80, 90]]"}).find("must hold 2 finite numbers"), std::string::npos);
  const fs::path vehicle1 = fs::path(FLANGE_SOURCE_DIR) / "runtime" / "scenarios" / "vehicle1_tangent.toml";
  const fs::path in = testing::RunInputs("cog");
  const Scenario plain = ReadScenario(
      vehicle1, {"contact.table=" + testing::HeaderTable(in, kScenario).string(), "track.rack=[[30, 80]]"});
  try {
    (void)SetUpRun(plain);
    ADD_FAILURE() << "a rack under Vehicle 1";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("need a vehicle with a rack pinion"), std::string::npos);
  }
}

TEST(CogRailway, InitialJointCoordinatesAreCheckedByName) {
  // [initial] names a joint's coordinate as JOINT.coordinate (and its rate
  // as coordinate_rate); a body on a joint moves with it and is refused
  EXPECT_NE(SetUpError({"initial.pinion 9 bearings.coordinate=0.1"}).find("no joint 'pinion 9 bearings'"),
            std::string::npos);
  EXPECT_NE(SetUpError({"initial.pinion 1.pitch=0.1"}).find("body 'pinion 1' hangs on a joint"), std::string::npos);
  EXPECT_NE(SetUpError({"initial.pinion 1 bearings.coordinate=4"}).find("within pi rad"), std::string::npos);
  EXPECT_NE(SetUpError({"initial.fixed=[\"pinion 1 bearings.coordinate\"]"}).find("is not BODY.C"), std::string::npos);
  // given, the consistent start keeps it (the others it settles)
  const RunSetup set = SetUpRun(RackRailcar({"initial.pinion 2 bearings.coordinate_rate=0.5"}));
  EXPECT_EQ(set.x0[static_cast<std::size_t>(set.dynamics->joints().StateOf(1) + 1)], 0.5);
  const RunSetup given = SetUpRun(RackRailcar({"initial.pinion 2 bearings.coordinate=0.25"}));
  EXPECT_EQ(given.x0[static_cast<std::size_t>(given.dynamics->joints().StateOf(1))], 0.25);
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
