// Tests of trains (train_model.h, coupling.h): coaches coupled by buffers
// and draw gear balance each coupling's forces, keep a tightened coupling's
// buffers at their preload at rest, close a gap between different speeds
// along the buffers' characteristic with the pair's momentum kept, and
// write in-train forces that reproduce a coach's motion when replayed on
// it alone (§1.4.2.2.5, §1.4.2.6).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/run_setup.h"
#include "flange/runtime/run/scenario_file.h"
#include "runtime/run_inputs.h"
#include "runtime/vehicle/longitudinal.h"

namespace flange::runtime {
namespace {

namespace fs = std::filesystem;
const std::string kVehicle1 = std::string(FLANGE_SOURCE_DIR) + "/runtime/vehicles/manchester_vehicle1.toml";

// a linear buffer pair (2 MN/m to its 105 mm stroke, then solid) and draw gear (3 MN/m)
const char* const kCurves =
    "buffer = [[0.0, 0.0], [0.105, 2.1e5], [0.115, 4.0e6]]\n"
    "draw = [[0.0, 0.0], [0.06, 1.8e5], [0.065, 4.0e6]]\n";

struct Train {
  int coaches = 3;
  std::vector<double> speeds;  // m/s per coach (empty: the run's)
  std::string coupling;        // extra [[coupling]] keys
  std::string track = "[track]\nstart = 64.0\n";
  std::string run = "[run]\nspeed = 40.0\nduration = 1.0\noutput_step = 0.001\n";
  std::string solver = "[solver]\nrtol = 1e-7\natol = 1e-9\natol_rate = 1e-7\n";
  std::string extra;
};

fs::path Folder() {
  const fs::path d = testing::RunInputs("train");
  return d;
}

// the train's scenario in the test's folder
fs::path Write(const Train& t, const std::string& name) {
  const fs::path table = Folder() / "s1002_60e1.h5";
  std::string text;
  for (int k = 1; k <= t.coaches; ++k) {
    text += "[[train]]\nname = \"car" + std::to_string(k) + "\"\nfile = \"" + kVehicle1 + "\"\n";
    if (k > 1) text += "spacing = 26.0\n";
    if (!t.speeds.empty()) text += "speed = " + std::to_string(t.speeds[static_cast<std::size_t>(k - 1)]) + "\n";
  }
  for (int k = 1; k < t.coaches; ++k)
    text += "[[coupling]]\nfront = \"car" + std::to_string(k) + "\"\nrear = \"car" + std::to_string(k + 1) +
            "\"\nfront_point = [-12.0, 0.0, 1.06]\nrear_point = [12.0, 0.0, 1.06]\n" + kCurves + t.coupling;
  text += "[contact]\ntable = \"" + table.string() + "\"\ncreep_model = \"fastsim\"\nfriction = 0.3\n";
  text += t.track + t.run + t.solver + t.extra;
  const fs::path file = Folder() / (name + ".toml");
  std::ofstream(file) << text;
  return file;
}

std::vector<double> Series(const fs::path& file, const std::string& path) {
  return h5::Reader(file, h5::kResultsKind, h5::kResultsVersion).ReadDataset(path).values;
}

// the run's state at time t (empty when the solver stops)
std::vector<double> StateAt(const RunSetup& setup, double t) {
  const VehicleDynamics& v = *setup.dynamics;
  std::vector<double> x = setup.x0;
  Integrator in(
      x.size(), [&](double tt, const double* a, double* d) { return v.Rhs(tt, a, d); }, setup.solver, 0.0, x.data());
  return in.Advance(t, x.data()) ? x : std::vector<double>{};
}

// the relative buffer curve of kCurves at compression c (m)
double BufferCurve(double c) {
  if (c <= 0.0) return 0.0;
  return c <= 0.105 ? 2e6 * c : 2.1e5 + (4.0e6 - 2.1e5) / 0.01 * (c - 0.105);
}

// four coaches in a buffer impact (the third 0.5 m/s faster): the set-up,
// the state at 0.05 s (empty when the solver stops) and increments for
// difference quotients there
struct Impact {
  explicit Impact(const std::string& name) : setup(SetUpRun(ReadScenario(Write(Four(), name), {}))) {
    x = StateAt(setup, 0.05);
    for (double xi : x) inc.push_back(1e-7 * std::max(1e-3, std::abs(xi)));
  }
  static Train Four() {
    Train t;
    t.coaches = 4;
    t.speeds = {40.0, 40.0, 40.5, 40.0};
    t.track = "[track]\nstart = 90.0\n";
    return t;
  }
  RunSetup setup;
  std::vector<double> x, inc;
};

TEST(Train, EachCouplingsForcesOnItsTwoCoachesBalance) {
  // Newton's third law: with a buffer impact under way (car3 0.5 m/s
  // faster), the couplings' share of every body's force, m (a - a without
  // couplings), sums to zero over the train along x, y and z to round-off
  // (1e-9 of the largest tension) on tangent track, where the bodies'
  // frames coincide. In a curve the force on each coach is recorded in its
  // own body's axes, turned from the coupling's frame by the small angle
  // between them (about 26 m / 1200 m): the two magnitudes agree to its
  // square, 2e-4.
  Train t;
  t.speeds = {40.0, 40.0, 40.5};
  const RunSetup setup = SetUpRun(ReadScenario(Write(t, "balance"), {}));
  const VehicleDynamics& v = *setup.dynamics;
  std::vector<double> x = StateAt(setup, 0.05);
  ASSERT_FALSE(x.empty());
  VehicleModel loose = v.model();
  loose.couplings.clear();
  const VehicleDynamics apart(loose, v.conditions(), setup.tables->For(loose), v.track());
  std::vector<double> with(x.size()), without(x.size());
  v.Rhs(0.05, x.data(), with.data());
  apart.Rhs(0.05, x.data(), without.data());
  ElementStates e;
  v.Elements(0.05, x.data(), &e);
  double largest = 0.0;
  for (const ElementState& c : e.couplings) largest = std::max(largest, std::abs(c.tension));
  EXPECT_GT(largest, 1e4);  // the impact is under way
  for (Coordinate c : {Coordinate::kX, Coordinate::kY, Coordinate::kZ}) {
    double sum = 0.0;
    for (std::size_t i = 0; i < loose.bodies.size(); ++i) {
      const std::size_t r = StateLayout::Index(i, c, true);
      sum += loose.bodies[i].mass * (with[r] - without[r]);
    }
    EXPECT_LT(std::abs(sum), 1e-9 * largest) << static_cast<int>(c);
  }
  // in the curve
  Train curved;
  curved.track = "[track]\nlead_in = 70.0\ntransition = 30.0\nradius = 1200.0\ncurve_length = 400.0\nstart = 64.0\n";
  curved.run = "[run]\nspeed = 40.0\nduration = 2.5\noutput_step = 0.01\n";
  curved.speeds = {40.0, 40.0, 40.5};
  const fs::path out = Folder() / "balance_curve.h5";
  ASSERT_TRUE(RunScenario(ReadScenario(Write(curved, "balance_curve"), {}), out).ok);
  for (const char* c : {"car1_car2", "car2_car3"}) {
    const std::string g = std::string("/elements/") + c + "/";
    const std::vector<double> ax = Series(out, g + "front_force_x"), ay = Series(out, g + "front_force_y"),
                              bx = Series(out, g + "rear_force_x"), by = Series(out, g + "rear_force_y");
    for (std::size_t i = 0; i < ax.size(); ++i) {
      const double a = std::hypot(ax[i], ay[i]), b = std::hypot(bx[i], by[i]);
      EXPECT_NEAR(a, b, 2e-4 * std::max(a, 1.0)) << c << " at record " << i;
    }
  }
  // the report draws the couplings' forces and strokes; a render, every coach
  const fs::path report = Folder() / "balance_report";
  fs::remove_all(report);
  testing::Flange("report " + out.string() + " -o " + report.string());
  for (const char* figure : {"couplings_tension.png", "couplings_stroke.png", "wheel_forces_12.png"})
    EXPECT_GT(fs::file_size(report / figure), 1000u) << figure;
  const fs::path shot = Folder() / "balance_bird.png";
  testing::Flange("render snapshot " + out.string() + " --time 2 --camera bird -o " + shot.string());
  EXPECT_GT(fs::file_size(shot), 1000u);
}

TEST(Train, AtRestKeepsItsBuffersAtTheirPreload) {
  // three coaches at rest, their screw couplings tightened to 30 kN (with
  // friction in the gear): over 1 s the buffers stay at 30 kN and the draw
  // gear balances them (the net tension below 1 N), so nothing moves
  Train t;
  t.coupling = "preload = 30e3\nfriction = 0.2\n";
  t.run = "[run]\nspeed_mode = \"rest\"\nduration = 1.0\noutput_step = 0.01\nsettle_energy = 0\n";
  t.solver = "[solver]\nrtol = 1e-6\natol = 1e-9\n";
  const fs::path out = Folder() / "rest.h5";
  ASSERT_TRUE(RunScenario(ReadScenario(Write(t, "rest"), {}), out).ok);
  for (const char* c : {"car1_car2", "car2_car3"}) {
    const std::string g = std::string("/elements/") + c + "/";
    for (double f : Series(out, g + "buffer_force")) EXPECT_NEAR(f, 30e3, 1.0) << c;
    for (double f : Series(out, g + "tension")) EXPECT_LT(std::abs(f), 1.0) << c;
  }
}

TEST(Train, CoachesAtDifferentSpeedsCloseAlongTheBuffersCharacteristic) {
  // car2 starts 1 m/s faster than car1, their buffers touching: the stroke
  // starts closing at 1 m/s, the buffers' force is their characteristic at
  // the compression, and the pair's momentum (sum of m x' and the wheels'
  // I_y / r0 spin) is kept through the impact to 1e-4 of mu dv, the
  // impulse's scale (only the rolling resistance acts from outside). The
  // buffers store at most the relative motion's energy, mu dv^2 / 2 with mu
  // of the coaches' effective masses, and more than the car bodies' alone
  // would give them: the impact lasts about the buffers' half period,
  // pi sqrt(mu / k) = 0.3 s, long against the secondary suspension's
  // longitudinal period, so the bogies take part (measured 70 %).
  Train t;
  t.coaches = 2;
  t.speeds = {40.0, 41.0};
  t.run = "[run]\nspeed = 40.0\nduration = 0.5\noutput_step = 0.001\n";
  const Scenario s = ReadScenario(Write(t, "closing"), {});
  const RunSetup setup = SetUpRun(s);
  const VehicleDynamics& v = *setup.dynamics;
  const VehicleModel& m = v.model();
  auto momentum = [&](const std::vector<double>& x) {
    double p = 0.0;
    for (std::size_t i = 0; i < m.bodies.size(); ++i)
      p += m.bodies[i].mass * x[StateLayout::Index(i, Coordinate::kX, true)];
    const std::vector<int> ws = m.Wheelsets();
    for (std::size_t k = 0; k < ws.size(); ++k) {
      const std::size_t w = static_cast<std::size_t>(ws[k]);
      p += m.bodies[w].iyy / v.contact(k).r0() * x[StateLayout::Index(w, Coordinate::kPitch, true)];
    }
    return p;
  };
  std::vector<double> x = setup.x0;
  const double p0 = momentum(x);
  Integrator in(
      x.size(), [&](double tt, const double* a, double* d) { return v.Rhs(tt, a, d); }, setup.solver, 0.0, x.data());
  double stored = 0.0, previous_c = 0.0;
  ElementStates e;
  for (int i = 1; i <= 500; ++i) {
    ASSERT_TRUE(in.Advance(0.001 * i, x.data()));
    v.Elements(0.001 * i, x.data(), &e);
    const ElementState& c = e.couplings[0];
    if (i == 1) {
      EXPECT_NEAR(c.rate.x(), -1.0, 0.01);  // closing
    }
    EXPECT_NEAR(c.buffer, BufferCurve(-c.deflection.x()), 1e-6 * std::max(c.buffer, 1.0));
    const double comp = -c.deflection.x();
    if (comp > previous_c) stored = std::max(stored, 0.5 * 2e6 * comp * comp);
    previous_c = comp;
  }
  // each coach's effective mass: M + sum of I_y / r0^2
  double m1 = 0.0, m2 = 0.0;
  for (const TrainMember& t2 : m.members) {
    double eff = 0.0;
    for (int i = t2.first_body; i < t2.first_body + t2.bodies; ++i) {
      const BodyDef& b = m.bodies[static_cast<std::size_t>(i)];
      eff += b.mass + (b.wheelset ? b.iyy / (b.position.z() * b.position.z()) : 0.0);
    }
    (t2.first_body == 0 ? m1 : m2) = eff;
  }
  const double mu = m1 * m2 / (m1 + m2), energy = 0.5 * mu * 1.0;
  EXPECT_LT(std::abs(momentum(x) - p0), 1e-4 * mu * 1.0);
  EXPECT_LT(stored, energy);
  const double body = m.bodies[0].mass, bodies_mu = body * body / (2.0 * body);
  EXPECT_GT(stored, 0.5 * bodies_mu * 1.0);
}

TEST(Train, ReplayedInTrainForcesReproduceTheCoach) {
  // a train run writes each coach's coupling forces as [[coupler]] files;
  // car2 run alone with them follows its motion in the train within the
  // integrator's tolerance over 1.5 s (rtol 1e-7; the forces linear
  // between 1 ms records): x within 0.1 mm, y within 2 um
  Train t;
  t.speeds = {40.0, 40.0, 40.5};
  t.coupling = "preload = 30e3\n";
  t.track = "[track]\nlead_in = 70.0\ntransition = 30.0\nradius = 1200.0\ncurve_length = 400.0\nstart = 64.0\n";
  t.run = "[run]\nspeed = 40.0\nduration = 1.5\noutput_step = 0.001\n";
  t.extra = "[output]\nin_train_forces = \"replay\"\n";
  const fs::path out = Folder() / "replayed.h5";
  ASSERT_TRUE(RunScenario(ReadScenario(Write(t, "replayed"), {}), out).ok);
  // car2 alone: its origin 26 m behind the train's
  std::ifstream couplers(Folder() / "replay" / "car2_couplers.toml");
  const std::string tables((std::istreambuf_iterator<char>(couplers)), std::istreambuf_iterator<char>());
  ASSERT_NE(tables.find("car2-car3"), std::string::npos);
  const std::string alone = "[vehicle]\ntype = \"file\"\nfile = \"" + kVehicle1 + "\"\n[contact]\ntable = \"" +
                            (Folder() / "s1002_60e1.h5").string() +
                            "\"\ncreep_model = \"fastsim\"\nfriction = 0.3\n"
                            "[track]\nlead_in = 70.0\ntransition = 30.0\nradius = 1200.0\ncurve_length = 400.0\n"
                            "start = 38.0\n" +
                            t.run + t.solver + tables;
  std::ofstream(Folder() / "replay" / "alone.toml") << alone;
  const fs::path single = Folder() / "alone.h5";
  ASSERT_TRUE(RunScenario(ReadScenario(Folder() / "replay" / "alone.toml", {}), single).ok);
  const std::vector<std::pair<std::string, double>> compared = {
      {"car_body/x", 1e-4}, {"car_body/y", 2e-6}, {"wheelset_1/y", 2e-6}, {"rear_bogie/y", 2e-6}};
  for (const auto& [series, tolerance] : compared) {
    const std::vector<double> a = Series(out, "/bodies/car2_" + series), b = Series(single, "/bodies/" + series);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    EXPECT_LT(worst, tolerance) << series;
  }
}

TEST(Train, ALocomotiveHaulsItsCoachesWithTheTensionsNewtonGives) {
  // the representative Bo-Bo locomotive (its own 1250 mm wheels' table) at
  // half throttle pulling two Vehicle 1 coaches away from 20 m/s on tangent
  // track: every vehicle shares one acceleration a, so the draw gear behind
  // the locomotive pulls both coaches, T1 = (M1 + M2) a + R1 + R2, and the
  // one behind the first coach the second, T2 = M2 a + R2 (M the coaches'
  // effective masses with their wheels' I_y / r0^2, R their running
  // resistance, small here). Over the last 2 s of 4 (the start's surge in
  // the couplings settled) the mean tensions match within 3 % (the
  // couplings' remaining longitudinal oscillation and the resistances).
  const fs::path scenarios = fs::path(FLANGE_SOURCE_DIR) / "runtime" / "scenarios";
  const fs::path loco_table = testing::HeaderTable(Folder(), scenarios / "locomotive_traction.toml");
  Train t;
  t.coaches = 2;
  t.coupling = "preload = 30e3\nfriction = 0.1\n";
  t.track = "[track]\nstart = 60.0\n";
  t.run = "[run]\nspeed = 20.0\nduration = 4.0\noutput_step = 0.005\n";
  t.solver = "[solver]\nrtol = 1e-5\natol = 1e-7\natol_rate = 1e-5\n";
  t.extra = "[traction]\ncharacteristics_file = \"" + (scenarios / "bobo_traction.txt").string() +
            "\"\nn_throttle_positions = 4\nspeed_units = \"km/h\"\nthrottle = 2\n"
            "wheelsets = [\"loco.wheelset 1\", \"loco.wheelset 2\", \"loco.wheelset 3\", \"loco.wheelset 4\"]\n";
  std::string text;
  {
    std::ifstream f(Write(t, "hauling"));
    text.assign((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  }
  // the locomotive ahead of the coaches: 8.5 m to its buffers' pivots, 21 m to the first coach's centre
  const std::string loco = "[[train]]\nname = \"loco\"\nfile = \"" +
                           (fs::path(FLANGE_SOURCE_DIR) / "runtime" / "vehicles" / "bobo_locomotive.toml").string() +
                           "\"\ntable = \"" + loco_table.string() +
                           "\"\n[[coupling]]\nfront = \"loco\"\nrear = \"car1\"\n"
                           "front_point = [-7.5, 0.0, 1.06]\nrear_point = [12.0, 0.0, 1.06]\n" +
                           kCurves + t.coupling;
  // car1 now follows the locomotive
  const std::size_t first = text.find("file = \"" + kVehicle1 + "\"\n") + kVehicle1.size() + 10;
  text.insert(first, "spacing = 21.5\n");
  const fs::path file = Folder() / "hauling.toml";
  std::ofstream(file) << loco + text;
  const Scenario s = ReadScenario(file, {});
  const fs::path out = Folder() / "hauling.h5";
  ASSERT_TRUE(RunScenario(s, out).ok);
  const RunSetup setup = SetUpRun(s);
  const VehicleModel& m = setup.dynamics->model();
  double coach[2] = {0.0, 0.0};
  for (std::size_t k = 1; k < 3; ++k)
    for (int i = m.members[k].first_body; i < m.members[k].first_body + m.members[k].bodies; ++i) {
      const BodyDef& b = m.bodies[static_cast<std::size_t>(i)];
      coach[k - 1] += b.mass + (b.wheelset ? b.iyy / (b.position.z() * b.position.z()) : 0.0);
    }
  const std::vector<double> v = Series(out, "/speed"), t1 = Series(out, "/elements/loco_car1/tension"),
                            t2 = Series(out, "/elements/car1_car2/tension");
  const std::size_t from = v.size() / 2, to = v.size() - 1;
  const double a = (v[to] - v[from]) / (s.output_step * static_cast<double>(to - from));
  double m1 = 0.0, m2 = 0.0;
  for (std::size_t i = from; i <= to; ++i) {
    m1 += t1[i] / static_cast<double>(to - from + 1);
    m2 += t2[i] / static_cast<double>(to - from + 1);
  }
  EXPECT_GT(a, 0.1);  // it does pull away
  EXPECT_NEAR(m1 / ((coach[0] + coach[1]) * a), 1.0, 0.03);
  EXPECT_NEAR(m2 / (coach[1] * a), 1.0, 0.03);
  // a train's traction names its powered wheelsets
  std::string unnamed = loco + text;
  unnamed.erase(unnamed.find("wheelsets = ["),
                unnamed.find("]", unnamed.find("wheelsets = [")) + 2 - unnamed.find("wheelsets = ["));
  std::ofstream(Folder() / "unnamed.toml") << unnamed;
  try {
    (void)SetUpRun(ReadScenario(Folder() / "unnamed.toml", {}));
    ADD_FAILURE() << "a train's traction without its wheelsets ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("powered wheelsets by name"), std::string::npos) << e.what();
  }
}

std::string Refusal(const std::string& text) {
  const fs::path file = Folder() / "refused.toml";
  std::ofstream(file) << text;
  try {
    (void)ReadScenario(file, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Train, ScenarioRefusesWhatDoesNotMakeATrain) {
  const std::string a = "[[train]]\nname = \"a\"\ntype = \"manchester-vehicle1\"\n";
  const std::string b = "[[train]]\nname = \"b\"\ntype = \"manchester-vehicle1\"\nspacing = 26\n";
  const std::string c = "[[train]]\nname = \"c\"\ntype = \"manchester-vehicle1\"\nspacing = 26\n";
  const std::string coupling = std::string("front_point = [-12, 0, 1]\nrear_point = [12, 0, 1]\n") + kCurves;
  EXPECT_NE(Refusal(a + c + "[[coupling]]\nfront = \"a\"\nrear = \"x\"\n" + coupling).find("no vehicle 'x'"),
            std::string::npos);
  EXPECT_NE(Refusal(a + b + c + "[[coupling]]\nfront = \"a\"\nrear = \"c\"\n" + coupling).find("right behind it"),
            std::string::npos);
  EXPECT_NE(Refusal(a + "[vehicle]\ntype = \"file\"\n").find("leave [vehicle] out"), std::string::npos);
  EXPECT_NE(Refusal(a + b.substr(0, b.find("spacing"))).find("needs spacing"), std::string::npos);
  const std::string table = "[contact]\ntable = \"" + (Folder() / "s1002_60e1.h5").string() + "\"\n";
  EXPECT_NE(Refusal(table + "[solver]\njacobian = \"per-vehicle\"\n").find("is for a train"), std::string::npos);
  EXPECT_NE(Refusal(a + b + "[[coupling]]\nfront = \"a\"\nrear = \"b\"\nslack = 0.01\npreload = 1e3\n" + coupling)
                .find("no slack"),
            std::string::npos);
}

TEST(Train, NewtonMatrixHasOneBlockPerCoach) {
  // solver.jacobian = "per-vehicle", the default of a train on one
  // solver: every state of a coach in its coach's block
  Train t;
  const Scenario s = ReadScenario(Write(t, "blocks"), {});
  EXPECT_TRUE(s.vehicle_blocks);
  const RunSetup setup = SetUpRun(s);
  const VehicleModel& m = setup.dynamics->model();
  ASSERT_EQ(m.members.size(), 3u);
  const std::vector<int> block = setup.solver.block_of;
  for (std::size_t k = 0; k < m.members.size(); ++k)
    for (int i = m.members[k].first_body; i < m.members[k].first_body + m.members[k].bodies; ++i)
      for (Coordinate c : kAllCoordinates) {
        EXPECT_EQ(block[StateLayout::Index(static_cast<std::size_t>(i), c)], static_cast<int>(k));
        EXPECT_EQ(block[StateLayout::Index(static_cast<std::size_t>(i), c, true)], static_cast<int>(k));
      }
  EXPECT_EQ(m.bodies[7].name, "car2.car body");
}

TEST(Train, PerVehicleJacobianIsThePlainOnesBlocksToTheBit) {
  // four coaches in a buffer impact: the per-vehicle Jacobian perturbs the
  // columns of coaches two apart together, and each coach's rows do not
  // depend on the other coach's states, so its block entries are the plain
  // column-by-column Jacobian's exactly; outside the blocks it holds zeros
  const Impact impact("jacobian");
  const VehicleDynamics& v = *impact.setup.dynamics;
  const std::vector<double>& x = impact.x;
  ASSERT_FALSE(x.empty());
  const std::size_t n = x.size();
  const std::vector<double>& inc = impact.inc;
  std::vector<double> work(3 * n), plain(n * n), grouped(n * n, 1.0);
  ASSERT_EQ(v.Jacobian(0.05, x.data(), nullptr, inc.data(), plain.data(), work.data()), 0);
  const VehicleDynamics::ColumnGroups g = v.VehicleColumnGroups();
  EXPECT_EQ(g.columns.size(), 2 * g.rows[0].size());  // two evaluations per column of one coach
  ASSERT_EQ(v.VehicleBlockJacobian(g, 0.05, x.data(), inc.data(), grouped.data(), work.data()), 0);
  std::size_t coupled = 0;
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      if (g.member[i] == g.member[j]) {
        ASSERT_EQ(grouped[j * n + i], plain[j * n + i]) << "row " << i << " column " << j;
      } else {
        ASSERT_EQ(grouped[j * n + i], 0.0);
        if (plain[j * n + i] != 0.0) ++coupled;
      }
    }
  EXPECT_GT(coupled, 0u);  // the couplings do reach the neighbours' rows
}

TEST(Train, OnItsVehiclesOwnSolversItFollowsTheOneSystemRun) {
  // a train's default: each coach on its own solver (solver.partition =
  // "vehicles", partitioned_integrator.h). Through a buffer impact (car3
  // 0.5 m/s faster, the couplings' tensions reaching 69 and 92 kN) it
  // follows the one system's run at the same tight tolerances (rtol 1e-7):
  // the car bodies laterally to 0.01 um, along the track to 1 um and
  // 0.02 mm/s, the tensions to 5e-5 of their largest (measured 2.3e-10 m,
  // 1.3e-7 m, 3.9e-6 m/s and 0.33 N), each coach at its own steps (298
  // each against the one system's 293)
  Train t;
  t.speeds = {40.0, 40.0, 40.5};
  t.run = "[run]\nspeed = 40.0\nduration = 0.5\noutput_step = 0.005\n";
  const fs::path parts = Folder() / "parts.h5", one = Folder() / "one.h5";
  const Scenario s = ReadScenario(Write(t, "parts"), {});
  EXPECT_TRUE(s.partition_vehicles);
  const RunSummary p = RunScenario(s, parts);
  ASSERT_TRUE(p.ok) << p.status;
  t.solver += "partition = \"none\"\n";
  const RunSummary o = RunScenario(ReadScenario(Write(t, "one"), {}), one);
  ASSERT_TRUE(o.ok) << o.status;
  auto largest_difference = [&](const std::string& path, double* largest) {
    const std::vector<double> a = Series(parts, path), b = Series(one, path);
    double d = 0.0;
    *largest = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      d = std::max(d, std::abs(a[i] - b[i]));
      *largest = std::max(*largest, std::abs(b[i]));
    }
    return d;
  };
  double peak = 0.0;
  for (const char* c : {"car1", "car2", "car3"}) {
    const std::string body = std::string("/bodies/") + c + "_car_body/";
    const double dy = largest_difference(body + "y", &peak), dx = largest_difference(body + "x", &peak),
                 dv = largest_difference(body + "x_rate", &peak);
    EXPECT_LT(dy, 1e-8) << c;
    EXPECT_LT(dx, 1e-6) << c;
    EXPECT_LT(dv, 2e-5) << c;
    std::printf("%s: car body y %.2e m, x %.2e m, x rate %.2e m/s apart\n", c, dy, dx, dv);
  }
  for (const char* c : {"car1_car2", "car2_car3"}) {
    const double d = largest_difference(std::string("/elements/") + c + "/tension", &peak);
    EXPECT_LT(d, 5e-5 * peak) << c;
    std::printf("%s: tension %.3g N apart, of %.3g N\n", c, d, peak);
  }
  std::printf("steps: %ld on the coaches' own solvers, %ld on one system\n", p.stats.steps, o.stats.steps);
  EXPECT_GT(peak, 5e4);  // the impact reached the last coupling
}

TEST(Train, OneCoachAloneIsItsRowsOfTheWholeTrainToTheBit) {
  // the partitioned integration evaluates each coach alone (its wheelsets'
  // contacts, the elements on its bodies, the couplings reading the
  // neighbours' states): the same sums in the same order as the whole
  // train's, so its rows and its Jacobian block are the whole train's exactly
  const Impact impact("members");
  const VehicleDynamics& v = *impact.setup.dynamics;
  const std::vector<double>& x = impact.x;
  ASSERT_FALSE(x.empty());
  const std::size_t n = x.size();
  const std::vector<double>& inc = impact.inc;
  std::vector<double> whole(n), alone(n), work(3 * n), grouped(n * n);
  ASSERT_EQ(v.Rhs(0.05, x.data(), whole.data()), 0);
  const VehicleDynamics::ColumnGroups g = v.VehicleColumnGroups();
  ASSERT_EQ(v.VehicleBlockJacobian(g, 0.05, x.data(), inc.data(), grouped.data(), work.data()), 0);
  for (std::size_t m = 0; m < g.rows.size(); ++m) {
    const std::vector<int>& rows = g.rows[m];
    std::fill(alone.begin(), alone.end(), std::nan(""));
    ASSERT_EQ(v.MemberRhs(static_cast<int>(m), 0.05, x.data(), alone.data()), 0);
    for (int i : rows) ASSERT_EQ(alone[static_cast<std::size_t>(i)], whole[static_cast<std::size_t>(i)]) << i;
    std::vector<double> block(rows.size() * rows.size());
    ASSERT_EQ(v.MemberJacobian(static_cast<int>(m), rows, 0.05, x.data(), inc.data(), block.data(), work.data()), 0);
    for (std::size_t c = 0; c < rows.size(); ++c)
      for (std::size_t r = 0; r < rows.size(); ++r)
        ASSERT_EQ(block[c * rows.size() + r],
                  grouped[static_cast<std::size_t>(rows[c]) * n + static_cast<std::size_t>(rows[r])])
            << "coach " << m << " row " << rows[r] << " column " << rows[c];
  }
}

}  // namespace
}  // namespace flange::runtime
