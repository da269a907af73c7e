// Tests for runtime/vehicle: the Manchester Vehicle 1 model on the S1002 /
// 60E1 table: preloads, static wheel loads in the v = 0 mode, and a run at
// 50 m/s on tangent track.
#include "flange/runtime/vehicle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "flange/contact/table.h"
#include "profiles/contact/fixtures.h"
#include "flange/runtime/integrator.h"
#include "flange/runtime/vehicle_file.h"
#include "flange/formats/error.h"
#include <filesystem>
#include <fstream>

namespace flange::runtime {
namespace {

const ContactTable& Table() {
  static const ContactTable t = [] {
    const contact::WheelsetSetup s = contact::testing::Pair("s1002", "60e1", std::atan(1.0 / 40.0));
    contact::TableGrid g;
    g.dalpha_count = 11;
    g.dalpha_max_rad = 0.01;
    return ContactTable(contact::BuildContactTable(s, {}, g));
  }();
  return t;
}

TEST(Vehicle, PreloadsCarryEveryBodyEvenly) {
  const VehicleModel m = ManchesterVehicle1({}, 0.0);
  const double g = m.gravity;
  // secondary springs: a quarter of the car body each; primary: an eighth
  // of the car body and a quarter of the bogie each
  for (const LinearElement& e : m.elements) {
    if (e.body_b == 0) EXPECT_NEAR(e.preload.z(), 32000.0 * g / 4.0, 1e-6) << e.name;
    else EXPECT_NEAR(e.preload.z(), (32000.0 / 2.0 + 2615.0) * g / 4.0, 1e-6) << e.name;
  }
}

TEST(Vehicle, StaticWheelLoadsAreTheWeightShares) {
  // v = 0 mode: released at rest, every wheel carries an eighth of the
  // vehicle's weight (the issue asks for 0.5 %)
  ContactSettings c;
  c.creep_model = CreepModel::kFastsim;
  const VehicleModel m = ManchesterVehicle1(c, 0.0);
  const VehicleDynamics v(m, Table());
  std::vector<double> x = v.InitialState();
  Integrator in(x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, {}, 0.0, x.data());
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
  const VehicleModel m = ManchesterVehicle1(c, 50.0);
  const VehicleDynamics v(m, Table());
  std::vector<double> x = v.InitialState();
  x[12 * 3 + 1] = 2e-3;  // front wheelset 2 mm off centre
  Integrator in(x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, {}, 0.0, x.data());
  const auto t0 = std::chrono::steady_clock::now();
  double peak = 0.0;
  for (int k = 1; k <= 400; ++k) {
    ASSERT_TRUE(in.Advance(0.005 * k, x.data())) << in.error();
    for (int w = 3; w < 7; ++w) peak = std::max(peak, std::abs(x[static_cast<std::size_t>(12 * w + 1)]));
    for (double s : x) ASSERT_TRUE(std::isfinite(s));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(peak, 0.01);  // stays within the flange clearance region
  std::printf("Vehicle 1, 2 s at 50 m/s: %.1fx real time (this build), %ld steps, peak wheelset shift %.2f mm\n",
              2.0 / wall, in.Stats().steps, peak * 1e3);
}

TEST(VehicleFile, ShippedManchesterFileMatchesTheBuiltInModel) {
  const auto file = std::filesystem::path(FLANGE_SOURCE_DIR) / "runtime/vehicles/manchester_vehicle1.toml";
  const VehicleModel f = ReadVehicleFile(file, {}, {}, 50.0), b = ManchesterVehicle1({}, 50.0);
  ASSERT_EQ(f.bodies.size(), b.bodies.size());
  ASSERT_EQ(f.elements.size(), b.elements.size());
  ASSERT_EQ(f.stops.size(), b.stops.size());
  for (std::size_t i = 0; i < f.bodies.size(); ++i) {
    EXPECT_EQ(f.bodies[i].name, b.bodies[i].name);
    EXPECT_DOUBLE_EQ(f.bodies[i].mass, b.bodies[i].mass);
    EXPECT_DOUBLE_EQ(f.bodies[i].izz, b.bodies[i].izz);
    EXPECT_NEAR((f.bodies[i].position - b.bodies[i].position).norm(), 0.0, 1e-12);
    EXPECT_EQ(f.bodies[i].wheelset, b.bodies[i].wheelset);
  }
  for (const LinearElement& fe : f.elements) {
    const auto it = std::find_if(b.elements.begin(), b.elements.end(), [&](const LinearElement& e) { return e.name == fe.name; });
    ASSERT_NE(it, b.elements.end()) << fe.name;
    EXPECT_EQ(fe.body_a, it->body_a) << fe.name;
    EXPECT_EQ(fe.body_b, it->body_b) << fe.name;
    EXPECT_NEAR((fe.point - it->point).norm(), 0.0, 1e-12) << fe.name;
    EXPECT_NEAR((fe.stiffness - it->stiffness).norm(), 0.0, 1e-6) << fe.name;
    EXPECT_NEAR((fe.damping - it->damping).norm(), 0.0, 1e-9) << fe.name;
    EXPECT_NEAR((fe.rotational - it->rotational).norm(), 0.0, 1e-9) << fe.name;
    EXPECT_NEAR(fe.preload.z(), it->preload.z(), 1e-6) << fe.name;
  }
  // overrides replace parameters before evaluation
  const VehicleModel heavy = ReadVehicleFile(file, {{"m_car", "40000"}}, {}, 50.0);
  EXPECT_DOUBLE_EQ(heavy.bodies[0].mass, 40000.0);
}

TEST(VehicleFile, FreeWheelsetRestsOnItsWheels) {
  // the shipped free wheelset: each wheel carries half its weight at rest
  const auto file = std::filesystem::path(FLANGE_SOURCE_DIR) / "runtime/vehicles/free_wheelset.toml";
  const VehicleModel m = ReadVehicleFile(file, {}, {}, 0.0);
  ASSERT_EQ(m.bodies.size(), 1u);
  const VehicleDynamics v(m, Table());
  std::vector<double> x = v.InitialState();
  Integrator in(x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, {}, 0.0, x.data());
  ASSERT_TRUE(in.Advance(0.5, x.data())) << in.error();
  WheelsetContacts wc;
  v.Contacts(0.0, x.data(), 0, &wc);
  std::array<double, 2> q, y;
  WheelRailContact::WheelForces(wc, &q, &y);
  EXPECT_NEAR(q[0] / (0.5 * 1813.0 * 9.81), 1.0, 0.005);
  EXPECT_NEAR(q[1] / (0.5 * 1813.0 * 9.81), 1.0, 0.005);
}

TEST(VehicleFile, BadFilesAreRefusedWithTheLine) {
  const auto dir = std::filesystem::temp_directory_path() / ("flange_vehfile_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto error = [&](const std::string& text) -> std::string {
    std::ofstream(dir / "v.toml") << text;
    try {
      ReadVehicleFile(dir / "v.toml", {}, {}, 10.0);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string ws = "[[body]]\nname = \"w\"\nmass = 1813\ninertia = [1, 1, 1]\nposition = [0, 0, 0.46]\nwheelset = true\n";
  EXPECT_NE(error("[[body]]\nname = \"b\"\nmass = -5\ninertia = [1, 1, 1]\nposition = [0, 0, 1]\n" + ws).find("mass and inertias must be positive"), std::string::npos);
  EXPECT_NE(error("[parameters]\nm = \"2 * q\"\n[[body]]\nname = \"b\"\nmass = \"m\"\ninertia = [1, 1, 1]\nposition = [0, 0, 1]\n" + ws).find("unknown name 'q'"), std::string::npos);
  EXPECT_NE(error(ws + "[[element]]\na = \"w\"\nb = \"nobody\"\npoint = [0, 0, 0]\n").find("unknown body 'nobody'"), std::string::npos);
  EXPECT_NE(error(ws + "colour = 3\n").find("unknown key"), std::string::npos);
  EXPECT_THROW(ReadVehicleFile(dir / "v.toml", {{"nope", "1"}}, {}, 10.0), InputError);
}

}  // namespace
}  // namespace flange::runtime
