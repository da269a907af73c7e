// Tests for a scenario's rails (runtime/scenario): the inertial rail's
// bodies (chosen by key, Table 1.1's keys per side, their recorded series,
// their saved state), and the rails' stiffness and friction along the track.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/runtime/contact/friction.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/run_setup.h"
#include "flange/runtime/run/scenario_file.h"
#include "runtime/run/scenario_files.h"

namespace flange::runtime {
namespace {

using namespace scenario_testing;

TEST(Scenario, TheInertialRailRunsSavesItsBodiesAndIsChosenByKey) {
  // contact.rail = "inertial": Vehicle 1 settles at rest with each rail body
  // at Q / c_z (the results' rail_vertical_deflection), saves its state with
  // the bodies', and a run at speed starts from it; a state saved on the
  // massless rail does not fit, and a rail model the runtime lacks is refused
  EXPECT_NE(ErrorOf(ScenarioFile(""), {"contact.rail=flexible"})
                .find("contact.rail: expected one of massless, inertial, got 'flexible'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(ScenarioFile(""), {"contact.rail_mass=0"}).find("contact.rail_mass"), std::string::npos);
  const auto state = Dir() / "inertial_state.h5";
  std::filesystem::remove(state);
  const std::string vehicle = "[vehicle]\ntype = \"manchester-vehicle1\"\n";
  const Scenario rest = ReadScenario(
      ScenarioFile(vehicle + "[run]\nspeed_mode = \"rest\"\nduration = 3\nsave_state = \"inertial_state.h5\"\n"),
      {"contact.rail=inertial"});
  EXPECT_EQ(rest.contact.rail_model, RailModel::kInertial);
  const auto out = Dir() / "inertial_rest.h5";
  const RunSummary r = RunScenario(rest, out);
  ASSERT_TRUE(r.ok) << r.status;
  h5::Reader f(out, h5::kResultsKind, h5::kResultsVersion);
  for (int k = 1; k <= 4; ++k)
    for (const char* side : {"left", "right"}) {
      const std::string g = "/wheelset" + std::to_string(k) + "/" + side + "/";
      const double q = f.ReadDataset(g + "Q").values.back(),
                   w = f.ReadDataset(g + "rail_vertical_deflection").values.back();
      EXPECT_NEAR(w / (q / rest.contact.rail_vertical_stiffness), 1.0, 0.005) << g;
    }
  const Scenario go = ReadScenario(
      ScenarioFile(vehicle + "[run]\nspeed = 20\nduration = 0.05\ninitial_state = \"inertial_state.h5\"\n"),
      {"contact.rail=inertial"});
  EXPECT_TRUE(RunScenario(go, Dir() / "inertial_go.h5").ok);
  const Scenario massless = ReadScenario(
      ScenarioFile(vehicle + "[run]\nspeed = 20\nduration = 0.05\ninitial_state = \"inertial_state.h5\"\n"));
  // a state with rail bodies is not taken on the massless rail
  EXPECT_NE(RunErrorOf(massless).find("internal states"), std::string::npos);
}

TEST(Scenario, KikPiotrowskisPatchesNeedTheInertialRailAndMultipointData) {
  // contact.normal = "kik-piotrowski" (vehicle_multipoint_test.cc runs it):
  // the spellings, and one line naming the key for each missing condition
  EXPECT_NE(ErrorOf(ScenarioFile(""), {"contact.normal=kalker"})
                .find("contact.normal: expected one of hertz, kik-piotrowski, got 'kalker'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(ScenarioFile(""), {"contact.interpenetration_factor=0"}).find("contact.interpenetration_factor"),
            std::string::npos);
  const std::string vehicle = "[vehicle]\ntype = \"manchester-vehicle1\"\n[run]\nspeed = 20\nduration = 0.01\n";
  const Scenario massless = ReadScenario(ScenarioFile(vehicle), {"contact.normal=kik-piotrowski"});
  EXPECT_EQ(massless.contact.normal_model, NormalModel::kKikPiotrowski);
  EXPECT_NE(RunErrorOf(massless).find("contact.normal: \"kik-piotrowski\" needs contact.rail = \"inertial\""),
            std::string::npos)
      << RunErrorOf(massless);
  const Scenario two_point =
      ReadScenario(ScenarioFile(vehicle), {"contact.normal=kik-piotrowski", "contact.rail=inertial"});
  EXPECT_NE(RunErrorOf(two_point).find("flange contact-table --multipoint N"), std::string::npos)
      << RunErrorOf(two_point);
}

TEST(Scenario, TheInertialRailsBodiesHaveTheirOwnTolerances) {
  // solver.atol_rail and atol_rail_rate reach the rail bodies' states and
  // no other; by default the smaller of atol and 1e-8 m, of atol_rate and
  // 1e-5 m/s (docs/commands/run.md "The inertial rail"); on the massless
  // rail, which has no rail states, giving them is warned about
  const std::string vehicle = "[vehicle]\ntype = \"manchester-vehicle1\"\n[solver]\natol = 1e-6\natol_rate = 1e-3\n";
  const RunSetup dflt = SetUpRun(ReadScenario(ScenarioFile(vehicle), {"contact.rail=inertial"}));
  const RunSetup set = SetUpRun(ReadScenario(
      ScenarioFile(vehicle), {"contact.rail=inertial", "solver.atol_rail=3e-7", "solver.atol_rail_rate=2e-4"}));
  const VehicleDynamics& v = *set.dynamics;
  for (std::size_t k = 0; k < 4; ++k)
    for (int side = 0; side < 2; ++side)
      for (int d = 0; d < kRailDofs; ++d) {
        const int q = v.RailState(k, side, d), r = v.RailRate(k, side, d);
        if (q < 0) continue;
        EXPECT_EQ(dflt.solver.atol_per_state[static_cast<std::size_t>(q)], 1e-8);
        EXPECT_EQ(dflt.solver.atol_per_state[static_cast<std::size_t>(r)], 1e-5);
        EXPECT_EQ(set.solver.atol_per_state[static_cast<std::size_t>(q)], 3e-7);
        EXPECT_EQ(set.solver.atol_per_state[static_cast<std::size_t>(r)], 2e-4);
      }
  // the vehicle's states keep the vehicle's: wheelset 1's y and its rate
  const int ws = v.model().Wheelsets().front();
  EXPECT_EQ(set.solver.atol_per_state[StateLayout::Index(static_cast<std::size_t>(ws), Coordinate::kY)], 1e-6);
  EXPECT_EQ(set.solver.atol_per_state[StateLayout::Index(static_cast<std::size_t>(ws), Coordinate::kY, true)], 1e-3);
  // tighter vehicle tolerances pull the rail's default with them
  EXPECT_EQ(ReadScenario(ScenarioFile(vehicle), {"solver.atol=1e-9", "solver.atol_rate=1e-7"}).atol_rail_rate, 1e-7);
  const Scenario massless = ReadScenario(ScenarioFile(vehicle), {"solver.atol_rail=1e-7"});
  ASSERT_EQ(massless.warnings.size(), 1u);
  EXPECT_NE(massless.warnings.front().find("solver.atol_rail is for the inertial rail"), std::string::npos);
}

TEST(Scenario, TheInertialRailTakesTable11sKeysPerSideAndRecordsItsBodies) {
  // Table 1.1's czleftrail halves the left rail bodies' support (2.2e7 N/m)
  // while the right ones keep rail_vertical_stiffness (4.4e7): at rest each
  // sinks by its load over its own stiffness and its support carries the
  // load (0.5 %: the settling and the creep forces' vertical share).
  // rail_dofs without "lateral" records no lateral series; roll's are there.
  EXPECT_NE(ErrorOf(ScenarioFile(""), {"contact.rail_dofs=[\"pitch\"]"})
                .find("contact.rail_dofs: \"pitch\" is not one of lateral, vertical, roll"),
            std::string::npos);
  EXPECT_NE(ErrorOf(ScenarioFile(""), {"contact.rail_dofs=[]"}).find("needs at least one"), std::string::npos);
  EXPECT_NE(ErrorOf(ScenarioFile(""), {"contact.canglrightrail=1"}).find("contact.canglrightrail"), std::string::npos);
  const Scenario rest = ReadScenario(
      ScenarioFile("[vehicle]\ntype = \"manchester-vehicle1\"\n[run]\nspeed_mode = \"rest\"\nduration = 2\n"),
      {"contact.rail=inertial", "contact.czleftrail=2.2e7", "contact.rail_dofs=[\"vertical\", \"roll\"]",
       "contact.mrightrail=200"});
  EXPECT_EQ(rest.contact.rail_bodies[0].mass, 150.0);
  EXPECT_EQ(rest.contact.rail_bodies[1].mass, 200.0);
  const auto out = Dir() / "inertial_table11.h5";
  ASSERT_TRUE(RunScenario(rest, out).ok);
  h5::Reader f(out, h5::kResultsKind, h5::kResultsVersion);
  for (int k = 1; k <= 4; ++k)
    for (const char* side : {"left", "right"}) {
      const std::string g = "/wheelset" + std::to_string(k) + "/" + side + "/";
      const double q = f.ReadDataset(g + "Q").values.back();
      const double c = side[0] == 'l' ? 2.2e7 : 4.4e7;
      EXPECT_NEAR(f.ReadDataset(g + "rail_body/vertical").values.back() * c / q, 1.0, 0.005) << g;
      EXPECT_NEAR(f.ReadDataset(g + "rail_body/vertical_support_force").values.back() / q, 1.0, 0.005) << g;
      EXPECT_TRUE(f.HasObject(g + "rail_body/roll_rate")) << g;
      EXPECT_FALSE(f.HasObject(g + "rail_body/lateral")) << g;
    }
}

TEST(Scenario, RailStiffnessAlongTheTrackSetsEachRailsDeflection) {
  // the left rail half as stiff (2.2e7 N/m) over the whole run, the right
  // one's column 0 (the constant 4.4e7): each wheel's vertical rail
  // deflection is its load over its rail's stiffness (eq. 1.2), so the left
  // ones sink twice as far; 0.5 % for the loads' small difference
  std::ofstream(Dir() / "stiff.txt") << "# s kz_left kz_right ky_left ky_right\n0 2.2e7 0 0 0\n1000 2.2e7 0 0 0\n";
  const Scenario s =
      ReadScenario(ScenarioFile("rail_stiffness_file = \"stiff.txt\"\n[vehicle]\ntype = "
                                "\"manchester-vehicle1\"\n[run]\nspeed = 10\nduration = 0.5\n"));
  const auto out = Dir() / "stiff.h5";
  ASSERT_TRUE(RunScenario(s, out).ok);
  h5::Reader f(out, h5::kResultsKind, h5::kResultsVersion);
  for (int k = 1; k <= 4; ++k) {
    const std::string w = "/wheelset" + std::to_string(k);
    const double zl = f.ReadDataset(w + "/left/rail_vertical_deflection").values.back();
    const double zr = f.ReadDataset(w + "/right/rail_vertical_deflection").values.back();
    const double ql = f.ReadDataset(w + "/left/Q").values.back(), qr = f.ReadDataset(w + "/right/Q").values.back();
    EXPECT_NEAR(zl * 2.2e7 / ql, 1.0, 5e-3) << k;
    EXPECT_NEAR(zr * 4.4e7 / qr, 1.0, 5e-3) << k;
  }
  // a negative stiffness is refused with its row
  std::ofstream(Dir() / "bad_stiff.txt") << "0 -1 0 0 0\n10 1 0 0 0\n";
  const Scenario bad =
      ReadScenario(ScenarioFile("rail_stiffness_file = \"bad_stiff.txt\"\n[vehicle]\ntype = "
                                "\"manchester-vehicle1\"\n[run]\nspeed = 10\nduration = 0.1\n"));
  EXPECT_NE(RunErrorOf(bad).find("row 1"), std::string::npos);
}

TEST(Scenario, FrictionAlongTheTrackAndInTimeSetsEachRailsCoefficient) {
  // §1.3.3's f_r(x), f_s(x) and f_r(t), f_s(t) per rail. Along the track:
  // 0.15 on the left running surface from s = 1 m, 0.3 before and on the
  // right; at 10 m/s the front bogie's wheelsets (s = 8 .. 16 m) run on the
  // low value, the rear ones (s = -11 .. -3 m) on 0.3. The law has no
  // sliding decrease (A = 1), so each tread contact reports the file's
  // value exactly.
  std::ofstream(Dir() / "mu_s.txt") << "# s fr_left fr_right fs_left fs_right\n-100 0.3 0.3 0.3 0.3\n"
                                       "-1 0.3 0.3 0.3 0.3\n1 0.15 0.3 0.15 0.3\n100 0.15 0.3 0.15 0.3\n";
  const std::string vehicle =
      "[vehicle]\ntype = \"manchester-vehicle1\"\n[run]\nspeed = 10\nduration = 0.5\n" + std::string(kExact);
  const Scenario along = ReadScenario(ScenarioFile("friction_file = \"mu_s.txt\"\n" + vehicle));
  ASSERT_TRUE(RunScenario(along, Dir() / "mu_s.h5").ok);
  {
    h5::Reader f(Dir() / "mu_s.h5", h5::kResultsKind, h5::kResultsVersion);
    for (int k = 1; k <= 4; ++k) {
      const std::string w = "/wheelset" + std::to_string(k);
      EXPECT_NEAR(f.ReadDataset(w + "/left/tread/friction").values.back(), k <= 2 ? 0.15 : 0.3, 1e-12) << k;
      EXPECT_NEAR(f.ReadDataset(w + "/right/tread/friction").values.back(), 0.3, 1e-12) << k;
    }
  }
  // in time: 0.3 until 0.2 s, falling linearly to 0.1 at 0.3 s (a patch of
  // rain), on both rails: 0.2 at 0.25 s
  std::ofstream(Dir() / "mu_t.txt")
      << "0 0.3 0.3 0.3 0.3\n0.2 0.3 0.3 0.3 0.3\n0.3 0.1 0.1 0.1 0.1\n10 0.1 0.1 0.1 0.1\n";
  const Scenario in_time =
      ReadScenario(ScenarioFile("friction_file = \"mu_t.txt\"\nfriction_axis = \"time\"\n" + vehicle));
  ASSERT_TRUE(RunScenario(in_time, Dir() / "mu_t.h5").ok);
  {
    h5::Reader f(Dir() / "mu_t.h5", h5::kResultsKind, h5::kResultsVersion);
    const std::vector<double> t = f.ReadDataset("/time").values;
    const std::vector<double> mu = f.ReadDataset("/wheelset3/right/tread/friction").values;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double expected = t[i] <= 0.2 ? 0.3 : t[i] >= 0.3 ? 0.1 : 0.3 - 2.0 * (t[i] - 0.2);
      ASSERT_NEAR(mu[i], expected, 1e-12) << t[i];
    }
  }
  // a negative coefficient is refused with its row, an unknown axis by its key
  std::ofstream(Dir() / "bad_mu.txt") << "0 0.3 0.3 0.3 0.3\n10 0.3 -0.1 0.3 0.3\n";
  EXPECT_NE(RunErrorOf(ReadScenario(ScenarioFile("friction_file = \"bad_mu.txt\"\n" + vehicle))).find("row 2"),
            std::string::npos);
  EXPECT_NE(ErrorOf(ScenarioFile("friction_axis = \"speed\"\n")).find("contact.friction_axis"), std::string::npos);
}

}  // namespace
}  // namespace flange::runtime
