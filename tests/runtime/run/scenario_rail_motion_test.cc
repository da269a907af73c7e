// Tests for a scenario's [rail_motion] and [track_stiffness]
// (scenario_rail_motion.cc): Vehicle 1 on a shaker rig against its bounce
// transfer function, a hump given as an expression against the same hump
// from an irregularity file, a programmed soft stretch against the static
// deflection, and the sections' refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "flange/formats/h5file.h"
#include "flange/formats/irregularity_file.h"
#include "flange/formats/results_schema.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/scenario_file.h"
#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "runtime/run/scenario_files.h"
#include "runtime/run_inputs.h"

namespace flange::runtime {
namespace {

using namespace scenario_testing;
using Complex = std::complex<double>;
namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;
const std::string kVehicle = "[vehicle]\ntype = \"manchester-vehicle1\"\n";

// Vehicle 1's bounce with every rail moving as Z_r e^(i w t). By symmetry
// (equal input at every wheel, the two bogies alike) bounce decouples from
// pitch and roll. Each wheel stands on its massless rail: the support's
// stiffness c in series with the Hertz spring k_H (linearised, 3/2 N over
// the approach), the support's damping d on the wheel's rate over the rail
// base (the massless rail has no rate of its own, wheel_rail_contact.cc):
// T = c k_H / (c + k_H) + i w d per wheel. The primary stage K1 =
// sum (k_z + i w c_z) between the front bogie and its two wheelsets, the
// secondary K2 between that bogie and the car body:
//   (-w^2 m_w + 2 T + K1/2) Z_w - K1/2 Z_b = 2 T Z_r
//   (-w^2 m_b + K1 + K2) Z_b - K1 Z_w - K2 Z_c = 0
//   (-w^2 m_c + 2 K2) Z_c - 2 K2 Z_b = 0
// Returns {Z_c, Z_b, Z_w} / Z_r.
std::array<Complex, 3> BounceResponse(double w, const ContactSettings& rail, double k_hertz) {
  const VehicleModel m = ManchesterVehicle1();
  auto body = [&](const std::string& name) {
    for (std::size_t i = 0; i < m.bodies.size(); ++i)
      if (m.bodies[i].name == name) return i;
    ADD_FAILURE() << name;
    return std::size_t{0};
  };
  const std::size_t car = body("car body"), bogie = body("front bogie"), wheelset = body("wheelset 1");
  Complex k1 = 0.0, k2 = 0.0;
  for (const LinearElement& e : m.elements) {
    const Complex k(e.stiffness.z(), w * e.damping.z());
    const int i = static_cast<int>(bogie), c = static_cast<int>(car);
    const int other = e.body_a == i ? e.body_b : e.body_b == i ? e.body_a : -2;
    if (other == c) k2 += k;
    else if (other >= 0 && m.bodies[static_cast<std::size_t>(other)].wheelset) k1 += k;
  }
  const double mc = m.bodies[car].mass, mb = m.bodies[bogie].mass, mw = m.bodies[wheelset].mass;
  const Complex track =
      1.0 / (1.0 / rail.rail_vertical_stiffness + 1.0 / k_hertz) + Complex(0.0, w * rail.rail_vertical_damping);
  const Complex dw = -w * w * mw + 2.0 * track + 0.5 * k1;
  const Complex car_per_bogie = 2.0 * k2 / (-w * w * mc + 2.0 * k2);
  const Complex zb = k1 * 2.0 * track / dw / (-w * w * mb + k1 + k2 - k2 * car_per_bogie - 0.5 * k1 * k1 / dw);
  return {car_per_bogie * zb, zb, (2.0 * track + 0.5 * k1 * zb) / dw};
}

// the amplitude and phase of series v (sampled at dt from t = 0) at w over
// [from, to), a whole number of periods: a least-squares sine fit
Complex Phasor(const std::vector<double>& v, double dt, double w, double from, double to) {
  Complex sum = 0.0;
  double mean = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double t = dt * static_cast<double>(i);
    if (t < from - 1e-9 || t >= to - 1e-9) continue;
    mean += v[i], ++n;
  }
  mean /= n;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double t = dt * static_cast<double>(i);
    if (t < from - 1e-9 || t >= to - 1e-9) continue;
    // v = Im(Z e^(i w t)) = |Z| sin(w t + phi)
    sum += (v[i] - mean) * Complex(std::sin(w * t), std::cos(w * t));
  }
  return 2.0 * sum / static_cast<double>(n);
}

TEST(ScenarioRailMotion, VehicleOneOnAShakerRigBouncesAsItsTransferFunctionSays) {
  // v = 0 (speed_mode rest), every rail moved as z = A sin(w t), A = 1 mm,
  // frictionless: at rest the creep forces act as viscous dampers (creepage
  // over the reference speed), and on the coned treads their vertical parts
  // would add a damping the linear chain lacks. After 8 s the start's
  // transient has decayed (car body bounce, zeta ~0.17 at 1.2 Hz: e^-10);
  // over the next whole periods the car body, the front bogie and the first
  // wheelset bounce as BounceResponse says, in amplitude within 0.3 % and
  // phase within 0.002 rad (the Hertz spring's nonlinearity and its
  // linearisation at t = 0; measured 0.09 % and 0.0005 rad). At 5 Hz the
  // wheelset already moves 2.2 % more than the rail, on the rail's support.
  for (double f : {1.0, 5.0}) {
    const double w = 2.0 * kPi * f;
    const std::string sine = "0.001 * sin(2 * pi * " + std::to_string(f) + " * t)";
    const Scenario s =
        ReadScenario(ScenarioFile(kVehicle + "[run]\nspeed_mode = \"rest\"\nduration = 12\n" +
                                  "[rail_motion]\nleft_z = \"" + sine + "\"\nright_z = \"" + sine + "\"\n"),
                     {"contact.friction=0"});
    EXPECT_EQ(s.settle_energy, 0.0);  // moving rails: no settling stop
    const auto out = Dir() / "shaker.h5";
    const RunSummary r = RunScenario(s, out);
    ASSERT_TRUE(r.ok) << r.status;
    h5::Reader h(out, h5::kResultsKind, h5::kResultsVersion);
    const double k_hertz = 1.5 * h.ReadDataset("/wheelset1/left/tread/normal_force").values.front() /
                           h.ReadDataset("/wheelset1/left/tread/approach").values.front();
    const std::array<Complex, 3> want = BounceResponse(w, s.contact, k_hertz);
    const char* bodies[3] = {"/bodies/car_body/z", "/bodies/front_bogie/z", "/bodies/wheelset_1/z"};
    for (std::size_t b = 0; b < 3; ++b) {
      const Complex got = Phasor(h.ReadDataset(bodies[b]).values, s.output_step, w, 8.0, 12.0) / 0.001;
      EXPECT_NEAR(std::abs(got) / std::abs(want[b]), 1.0, 0.003) << f << " Hz " << bodies[b];
      EXPECT_NEAR(std::arg(got / want[b]), 0.0, 0.002) << f << " Hz " << bodies[b];
    }
    // and the rails under the wheels are where the expression puts them
    const std::vector<double> z = h.ReadDataset("/wheelset3/right/irregularity_vertical").values;
    EXPECT_NEAR(z[400], 0.001 * std::sin(w * 400 * s.output_step), 1e-12);
  }
}

TEST(ScenarioRailMotion, TheShippedShakerRigDrivesTheBounceItsTransferFunctionSays) {
  // runtime/scenarios/vehicle1_shaker_rig.toml: every rail moved 1 mm at
  // 1.25 Hz, near the car body's bounce on its secondary, brought up over
  // 2 s from the saved rest state. Frictionless, as above: over five whole
  // periods from 8 s (the start's transient e^-8 decayed) the car body
  // and the front bogie bounce as BounceResponse says, in amplitude within
  // 0.3 % and phase within 0.002 rad (the car body moves 2.36 times the
  // rails there, its resonance). The report draws the rig's figure: the rails and the bodies.
  const fs::path scenario = fs::path(FLANGE_SOURCE_DIR) / "runtime" / "scenarios" / "vehicle1_shaker_rig.toml";
  const fs::path in = testing::RunInputs("shaker");
  const Scenario s =
      ReadScenario(scenario, {"contact.table=" + testing::HeaderTable(in, scenario).string(), "contact.friction=0"});
  const fs::path out = in / "shaker.h5";
  const RunSummary r = RunScenario(s, out);
  ASSERT_TRUE(r.ok) << r.status;
  h5::Reader h(out, h5::kResultsKind, h5::kResultsVersion);
  EXPECT_EQ(h.ReadNumberAttribute("/", "rails_moved_in_time"), 1.0);
  const double k_hertz = 1.5 * h.ReadDataset("/wheelset1/left/tread/normal_force").values.front() /
                         h.ReadDataset("/wheelset1/left/tread/approach").values.front();
  const double w = 2.0 * kPi * 1.25;
  const std::array<Complex, 3> want = BounceResponse(w, s.contact, k_hertz);
  const char* bodies[2] = {"/bodies/car_body/z", "/bodies/front_bogie/z"};
  for (std::size_t b = 0; b < 2; ++b) {
    const Complex got = Phasor(h.ReadDataset(bodies[b]).values, s.output_step, w, 8.0, 12.0) / 0.001;
    EXPECT_NEAR(std::abs(got) / std::abs(want[b]), 1.0, 0.003) << bodies[b];
    EXPECT_NEAR(std::arg(got / want[b]), 0.0, 0.002) << bodies[b];
  }
  const fs::path report = in / "report";
  fs::remove_all(report);
  testing::Flange("report " + out.string() + " -o " + report.string());
  EXPECT_GT(fs::file_size(report / "shaker_rig.png"), 1000u);
}

double Dip(double s, double from) {
  // a full cosine dip 8 mm deep over 10 m (the manual's slump, both ends
  // smooth)
  return s > from && s < from + 10.0 ? -0.004 * (1.0 - std::cos(2.0 * kPi * (s - from) / 10.0)) : 0.0;
}

TEST(ScenarioRailMotion, AHumpAsAnExpressionRunsAsTheSameHumpFromAFile) {
  // Vehicle 1 at 30 m/s over a dip in the left rail at 40 m and in the right
  // at 42 m: once programmed (rail_motion, an expression of s), once sampled
  // every 1 cm into an irregularity file. Every wheel load follows the same
  // history within 0.1 % of its swing over the dip (measured 0.03 %). What
  // sets the sampling: the dip's curvature jumps at its ends, kicking the
  // wheel on its Hertz and rail springs; a file's Catmull-Rom curve spreads
  // the jump over a sample (at 5 cm, 1.7 ms at 30 m/s, a third of the
  // wheel's 180 Hz period) and shifts the load right after it by 1 %.
  IrregularityFileData d;
  for (int i = 0; i <= 15000; ++i) {
    const double s = -30.0 + 0.01 * i;
    d.s.push_back(s);
    d.vertical_left.push_back(Dip(s, 40.0));
    d.vertical_right.push_back(Dip(s, 42.0));
    d.lateral_left.push_back(0.0);
    d.lateral_right.push_back(0.0);
  }
  WriteIrregularityFile(Dir() / "dip.h5", d);
  const std::string run = "[run]\nspeed = 30\nduration = 2.4\n";
  const Scenario from_file = ReadScenario(ScenarioFile(kVehicle + run + "[irregularities]\nfile = \"dip.h5\"\n"));
  ASSERT_TRUE(RunScenario(from_file, Dir() / "dip_file.h5").ok);
  const Scenario programmed = ReadScenario(
      ScenarioFile(kVehicle + run +
                   "[rail_motion]\nleft_z = \"(s > 40 && s < 50) ? -0.004 * (1 - cos(2 * pi * (s - 40) / 10)) : 0\"\n"
                   "right_z = \"(s > 42 && s < 52) ? -0.004 * (1 - cos(2 * pi * (s - 42) / 10)) : 0\"\n"));
  ASSERT_TRUE(RunScenario(programmed, Dir() / "dip_expression.h5").ok);
  h5::Reader a(Dir() / "dip_file.h5", h5::kResultsKind, h5::kResultsVersion);
  h5::Reader b(Dir() / "dip_expression.h5", h5::kResultsKind, h5::kResultsVersion);
  for (int k = 1; k <= 4; ++k)
    for (const char* side : {"left", "right"}) {
      const std::string q = "/wheelset" + std::to_string(k) + "/" + side + "/Q";
      const std::vector<double> qa = a.ReadDataset(q).values, qb = b.ReadDataset(q).values;
      ASSERT_EQ(qa.size(), qb.size());
      const auto [lo, hi] = std::minmax_element(qa.begin(), qa.end());
      double worst = 0.0;
      for (std::size_t i = 0; i < qa.size(); ++i) worst = std::max(worst, std::abs(qa[i] - qb[i]));
      EXPECT_GT(*hi - *lo, 5e3) << q;  // the dip moves the load
      EXPECT_LT(worst, 0.001 * (*hi - *lo)) << q;
    }
  // the programmed rails are recorded as the file's are
  const std::vector<double> za = a.ReadDataset("/wheelset2/left/irregularity_vertical").values,
                            zb = b.ReadDataset("/wheelset2/left/irregularity_vertical").values;
  for (std::size_t i = 0; i < za.size(); ++i) EXPECT_NEAR(za[i], zb[i], 1e-6);
}

TEST(ScenarioRailMotion, TheSectionsKeysAreCheckedByName) {
  auto error = [](const std::string& section) { return ErrorOf(ScenarioFile("[rail_motion]\n" + section)); };
  EXPECT_NE(error("").find("rail_motion needs left_z"), std::string::npos);
  EXPECT_NE(error("left_z = \"sin(\"\n").find("rail_motion.left_z = 'sin('"), std::string::npos);
  EXPECT_NE(error("right_y = \"v * t\"\n").find("rail_motion.right_y"), std::string::npos);
  EXPECT_NE(error("left_z = \"\"\n").find("empty rail_motion.left_z"), std::string::npos);
  EXPECT_NE(error("left_z = \"t\"\naxis = \"time\"\n").find("rail_motion.axis is for a point file"), std::string::npos);
  std::ofstream(Dir() / "shaker.txt") << "# t, left z, right z, left y, right y\n0 0 0 0 0\n1 0.001 0.001 0 0\n";
  EXPECT_NE(error("left_z = \"t\"\nfile = \"shaker.txt\"\n").find("not both"), std::string::npos);
  EXPECT_EQ(error("file = \"shaker.txt\"\n"), "");
  std::ofstream(Dir() / "short.txt") << "0 0 0 0\n1 0 0 0\n";
  EXPECT_NE(error("file = \"short.txt\"\n").find("short.txt"), std::string::npos);
  EXPECT_NE(error("file = \"shaker.txt\"\naxis = \"speed\"\n").find("rail_motion.axis"), std::string::npos);
  EXPECT_NE(error("left_z = \"t\"\nleft_zz = \"t\"\n").find("left_zz"), std::string::npos);
  // a point file over time moves the rails of a run at rest: no settling stop
  const Scenario s = ReadScenario(ScenarioFile("[rail_motion]\nfile = \"shaker.txt\"\n[run]\nspeed_mode = \"rest\"\n"));
  EXPECT_EQ(s.settle_energy, 0.0);
  EXPECT_TRUE(s.rail_motion.over_time());
}

TEST(ScenarioTrackStiffness, ASoftStretchLowersTheWheelsetByTheStaticDeflection) {
  // a wheelset carrying 100 kN at rest on its massless rails, inside and
  // outside a stretch programmed at half the rails' vertical stiffness
  // (TrackStiffness): inside it settles lower by Q (1/c' - 1/c), Q its
  // wheel load, c = 4.4e7 and c' = 2.2e7 N/m (the Hertz springs carry the
  // same load either way), within 0.5 % (the settling stop's 1e-3 J);
  // outside, where the expressions give 0 (the constants), it runs to the
  // bit as without them. A damping given equal to the constant changes
  // nothing either.
  const std::string base =
      "[vehicle]\naxle_load = 1e5\n[run]\nspeed_mode = \"rest\"\nduration = 2\n" + std::string(kExact);
  const std::string soft =
      "[track_stiffness]\nleft_z = \"(s > 20 && s < 30) ? 2.2e7 : 0\"\nright_z = \"(s > 20 && s < 30) ? 2.2e7 : 0\"\n";
  auto z = [&](const std::string& body, double start, const std::string& name) {
    const Scenario s = ReadScenario(ScenarioFile(base + body + "[track]\nstart = " + std::to_string(start) + "\n"));
    EXPECT_TRUE(RunScenario(s, Dir() / (name + ".h5")).ok) << name;
    return h5::Reader(Dir() / (name + ".h5"), h5::kResultsKind, h5::kResultsVersion)
        .ReadDataset("/bodies/wheelset/z")
        .values.back();
  };
  const double q = 0.5 * (1e5 + 1813.0 * 9.81);
  const double plain = z("", 25.0, "stiff_plain"), inside = z(soft, 25.0, "stiff_inside");
  EXPECT_NEAR((plain - inside) / (q * (1.0 / 2.2e7 - 1.0 / 4.4e7)), 1.0, 0.005);
  EXPECT_EQ(z(soft, 5.0, "stiff_outside"), z("", 5.0, "stiff_plain_5"));
  const std::string damping = "[track_stiffness]\ndamping_left_z = \"4e5\"\ndamping_right_z = \"4e5\"\n";
  EXPECT_EQ(z(damping, 25.0, "damping_same"), plain);
}

TEST(ScenarioTrackStiffness, TheSectionsKeysAreCheckedByName) {
  auto error = [](const std::string& section) { return ErrorOf(ScenarioFile("[track_stiffness]\n" + section)); };
  EXPECT_NE(error("").find("track_stiffness needs left_z"), std::string::npos);
  EXPECT_NE(error("left_z = \"2e7 *\"\n").find("track_stiffness.left_z = '2e7 *'"), std::string::npos);
  EXPECT_NE(error("left_y = \"t\"\n").find("track_stiffness.left_y"), std::string::npos);  // s only
  EXPECT_NE(error("damping_left_z = \"\"\n").find("empty track_stiffness.damping_left_z"), std::string::npos);
  EXPECT_NE(error("left_z = \"1e7\"\nleft_zz = \"1\"\n").find("left_zz"), std::string::npos);
  EXPECT_EQ(error("right_y = \"1.8e7 * (1 + 0.1 * sin(s))\"\n"), "");
}

}  // namespace
}  // namespace flange::runtime
