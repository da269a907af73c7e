// Tests for runtime/vehicle_file: the shipped vehicle files against the
// built-in model and their static loads, bipolar and friction elements,
// and bad files refused with the line.
#include "flange/runtime/vehicle/vehicle_file.h"

#include <gtest/gtest.h>
#include "flange/runtime/vehicle/vehicle.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "flange/contact/table.h"
#include "flange/formats/error.h"
#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "profiles/contact/fixtures.h"

namespace flange::runtime {
namespace {

const ContactTable& Table() {
  static const ContactTable t(contact::testing::S1002On60E1Table());
  return t;
}

TEST(VehicleFile, ShippedManchesterFileHoldsThePublishedVehicle1) {
  // Iwnicki (ed.), Manchester Benchmarks for Rail Vehicle Simulation, VSD 30
  // (1998) 295-313, as runtime/vehicles/sources/manchester-vehicle1.md
  // transcribes it: the masses and inertias (kg, kg m^2), the suspension's
  // stiffness (N/m, N m/rad) and damping (N s/m) per element, the bump
  // stops' clearance and characteristic. The built-in Vehicle 1 is this
  // file compiled in, so it is the same model, bit for bit.
  const auto file = std::filesystem::path(FLANGE_SOURCE_DIR) / "runtime/vehicles/manchester_vehicle1.toml";
  const VehicleModel f = ReadVehicleFile(file), b = ManchesterVehicle1();
  struct Body {
    const char* name;
    double mass, ixx, iyy, izz, x, z;
    bool wheelset;
  };
  const Body published[] = {{"car body", 32000, 56800, 1970000, 1970000, 0.0, 1.8, false},
                            {"front bogie", 2615, 1722, 1476, 3067, 9.5, 0.6, false},
                            {"rear bogie", 2615, 1722, 1476, 3067, -9.5, 0.6, false},
                            {"wheelset 1", 1813, 1120, 112, 1120, 10.78, 0.46, true},
                            {"wheelset 2", 1813, 1120, 112, 1120, 8.22, 0.46, true},
                            {"wheelset 3", 1813, 1120, 112, 1120, -8.22, 0.46, true},
                            {"wheelset 4", 1813, 1120, 112, 1120, -10.78, 0.46, true}};
  ASSERT_EQ(f.bodies.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    const BodyDef& d = f.bodies[i];
    EXPECT_EQ(d.name, published[i].name);
    EXPECT_EQ(d.mass, published[i].mass) << d.name;
    EXPECT_EQ(d.ixx, published[i].ixx) << d.name;
    EXPECT_EQ(d.iyy, published[i].iyy) << d.name;
    EXPECT_EQ(d.izz, published[i].izz) << d.name;
    EXPECT_NEAR(d.position.x(), published[i].x, 1e-12) << d.name;
    EXPECT_NEAR(d.position.z(), published[i].z, 1e-12) << d.name;
    EXPECT_EQ(d.wheelset, published[i].wheelset) << d.name;
  }
  // eight primary elements per axle box, four secondary per bogie side; the
  // anti-roll bar (940 kN m/rad) and bogie yaw stiffness (10.5 kN m/rad)
  // shared by the two sides of each bogie
  ASSERT_EQ(f.elements.size(), 12u);
  int primary = 0, secondary = 0;
  for (const LinearElement& e : f.elements) {
    if (e.stage == "primary") {
      ++primary;
      EXPECT_NEAR((e.stiffness - Eigen::Vector3d(31.391e6, 3.884e6, 1.22e6)).norm(), 0.0, 1e-3) << e.name;
      EXPECT_NEAR((e.damping - Eigen::Vector3d(15e3, 2e3, 4e3)).norm(), 0.0, 1e-9) << e.name;
      EXPECT_NEAR(std::abs(e.point.y()), 1.0, 1e-12) << e.name;
    } else {
      ++secondary;
      EXPECT_EQ(e.stage, "secondary") << e.name;
      EXPECT_NEAR((e.stiffness - Eigen::Vector3d(160e3, 160e3, 430e3)).norm(), 0.0, 1e-6) << e.name;
      EXPECT_NEAR((e.damping - Eigen::Vector3d(0.0, 32e3, 20e3)).norm(), 0.0, 1e-9) << e.name;
      EXPECT_NEAR((e.rotational - Eigen::Vector3d(470e3, 0.0, 5.25e3)).norm(), 0.0, 1e-6) << e.name;
      EXPECT_NEAR(e.point.z(), 0.8275, 1e-12) << e.name;
    }
  }
  EXPECT_EQ(primary, 8);
  EXPECT_EQ(secondary, 4);
  ASSERT_EQ(f.stops.size(), 2u);
  for (const BumpStop& s : f.stops) {
    EXPECT_EQ(s.axis, 1) << s.name;
    EXPECT_NEAR(s.clearance, 0.025, 1e-12) << s.name;
    const std::vector<double> d = {0.030, 0.035, 0.040, 0.045, 0.050, 0.055, 0.060, 0.065},
                              force = {600.0, 1760.0, 3730.0, 6870.0, 11580.0, 17170.0, 29200.0, 230000.0};
    ASSERT_EQ(s.displacement.size(), d.size()) << s.name;
    for (std::size_t k = 0; k < d.size(); ++k) {
      EXPECT_NEAR(s.displacement[k], d[k], 1e-12) << s.name;
      EXPECT_NEAR(s.force[k], force[k], 1e-9) << s.name;
    }
  }
  ASSERT_EQ(f.sensors.size(), 3u);
  // the built-in model: the same file, the same numbers
  ASSERT_EQ(b.bodies.size(), f.bodies.size());
  ASSERT_EQ(b.elements.size(), f.elements.size());
  for (std::size_t i = 0; i < f.elements.size(); ++i) {
    EXPECT_EQ(b.elements[i].name, f.elements[i].name);
    EXPECT_EQ(b.elements[i].stiffness, f.elements[i].stiffness);
    EXPECT_EQ(b.elements[i].preload, f.elements[i].preload);
  }
  // overrides replace parameters before evaluation
  const VehicleModel heavy = ReadVehicleFile(file, {{"m_car", "40000"}});
  EXPECT_DOUBLE_EQ(heavy.bodies[0].mass, 40000.0);
}

TEST(VehicleFile, ShippedBogieCarriesItsCarBodyShareOnItsWheels) {
  // the Vehicle 1 bogie with half the car body (16 t) as a dead load at the
  // secondary height: the preloads carry bogie and load through the primary
  // springs, so each wheel takes (m_bogie g + m_car g / 2) / 4 + m_ws g / 2
  // exactly (symmetric), and the secondary springs to the track none of it
  const auto file = std::filesystem::path(FLANGE_SOURCE_DIR) / "runtime/vehicles/manchester_bogie.toml";
  const VehicleModel m = ReadVehicleFile(file);
  RunConditions conditions = RunConditions::AtSpeed(50.0);
  ASSERT_EQ(m.bodies.size(), 3u);
  ASSERT_EQ(m.loads.size(), 1u);
  const double g = 9.81, share = (2615.0 * g + 16000.0 * g) / 4.0 + 1813.0 * g / 2.0;
  const VehicleDynamics v(m, conditions, Table());
  for (int w : m.Wheelsets()) EXPECT_NEAR(v.StaticWheelLoad(w) / share, 1.0, 1e-12) << w;
  for (const LinearElement& e : m.elements)
    if (e.body_a == -1) {
      EXPECT_EQ(e.preload.z(), 0.0) << e.name;
    }
  // at rest the bogie stays where the preloads put it: no vertical acceleration
  std::vector<double> x = v.InitialState(), xdot(x.size());
  v.Rhs(0.0, x.data(), xdot.data());
  EXPECT_NEAR(xdot[8], 0.0, 1e-6);   // bogie z''
  EXPECT_NEAR(xdot[10], 0.0, 1e-6);  // bogie pitch''
}

TEST(VehicleFile, FreeWheelsetRestsOnItsWheels) {
  // the shipped free wheelset: each wheel carries half its weight at rest
  const auto file = std::filesystem::path(FLANGE_SOURCE_DIR) / "runtime/vehicles/free_wheelset.toml";
  const VehicleModel m = ReadVehicleFile(file);
  RunConditions conditions = RunConditions::AtSpeed(0.0);
  ASSERT_EQ(m.bodies.size(), 1u);
  const VehicleDynamics v(m, conditions, Table());
  std::vector<double> x = v.InitialState();
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, {}, 0.0, x.data());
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
      ReadVehicleFile(dir / "v.toml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string ws =
      "[[body]]\nname = \"w\"\nmass = 1813\ninertia = [1, 1, 1]\nposition = [0, 0, 0.46]\nwheelset = true\n";
  EXPECT_NE(error("[[body]]\nname = \"b\"\nmass = -5\ninertia = [1, 1, 1]\nposition = [0, 0, 1]\n" + ws)
                .find("mass and inertias must be positive"),
            std::string::npos);
  // a body of a milligram made the solver's step collapse: outside the physical range
  EXPECT_NE(error("[[body]]\nname = \"b\"\nmass = 1e-6\ninertia = [1, 1, 1]\nposition = [0, 0, 1]\n" + ws)
                .find("body 'b'.mass = 1e-06 kg is outside the physical range [1, 1e+07] kg"),
            std::string::npos);
  EXPECT_NE(error("[[body]]\nname = \"b\"\nmass = 100\ninertia = [1e-6, 1, 1]\nposition = [0, 0, 1]\n" + ws)
                .find("body 'b'.inertia 1e-06 kg m^2 is outside the physical range"),
            std::string::npos);
  EXPECT_NE(error("[parameters]\nm = \"2 * q\"\n[[body]]\nname = \"b\"\nmass = \"m\"\ninertia = [1, 1, 1]\nposition = "
                  "[0, 0, 1]\n" +
                  ws)
                .find("unknown name 'q'"),
            std::string::npos);
  EXPECT_NE(error(ws + "[[element]]\na = \"w\"\nb = \"nobody\"\npoint = [0, 0, 0]\n").find("unknown body 'nobody'"),
            std::string::npos);
  EXPECT_NE(error(ws + "colour = 3\n").find("unknown key"), std::string::npos);
  EXPECT_THROW(ReadVehicleFile(dir / "v.toml", {{"nope", "1"}}), InputError);
  const std::string bip =
      ws + "[[bipolar]]\nname = \"rod\"\na = \"track\"\nb = \"w\"\npoint_a = [1, 0, 0.46]\npoint_b = [0, 0, 0.46]\n";
  EXPECT_NE(error(bip + "stiffness = 1e6\nextension = [0, 1]\nextension_force = [0, 5]\n").find("not both"),
            std::string::npos);
  EXPECT_NE(error(bip + "extension = [0, 0]\nextension_force = [0, 5]\n").find("must increase"), std::string::npos);
  EXPECT_NE(error(ws + "[[friction]]\na = \"track\"\nb = \"w\"\npoint = [0, 0, 0]\naxis = \"y\"\nforce = -3\n")
                .find("force must be >= 0"),
            std::string::npos);
  const std::string wedge = ws + "[[friction]]\na = \"track\"\nb = \"w\"\npoint = [0, 0, 0]\n";
  EXPECT_NE(error(wedge + "normal = \"spring\"\ncoefficient = 0.3\n")
                .find("no element, bump stop or bipolar element named 'spring'"),
            std::string::npos);
  EXPECT_NE(error(wedge + "force = 1\ncoefficient = 0.3\n").find("a coefficient needs normal"), std::string::npos);
  EXPECT_NE(error(wedge + "force = 1\nsecond_axis = \"y\"\n").find("second_axis must differ"), std::string::npos);
  EXPECT_NE(error(wedge + "force = 1\nstiffness = -1\n").find("stiffness must be >= 0"), std::string::npos);
}

// the model of a vehicle file holding `text`
VehicleModel FromText(const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("flange_vehfile2_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "v.toml") << text;
  return ReadVehicleFile(dir / "v.toml");
}

TEST(VehicleFile, ReadsBipolarAndFrictionElements) {
  const VehicleModel m = FromText(
      "[parameters]\nk = 2e6\n"
      "[[body]]\nname = \"w\"\nmass = 1813\ninertia = [1, 1, 1]\nposition = [0, 0, 0.46]\nwheelset = true\n"
      "[[bipolar]]\nname = \"rod\"\na = \"track\"\nb = \"w\"\npoint_a = [1, 0, 0.46]\npoint_b = [0, 0, 0.46]\n"
      "stiffness = \"k\"\nrate = [-1, 0, 1]\nrate_force = [-300, 0, 100]\npreload = 50\n"
      "[[friction]]\nname = \"lenoir\"\na = \"track\"\nb = \"w\"\npoint = [0, 0.5, 0.46]\naxis = \"z\"\nforce = "
      "800\n");
  ASSERT_EQ(m.bipolars.size(), 1u);
  EXPECT_DOUBLE_EQ(m.bipolars[0].force_of_extension.At(1e-3), 2e3);
  EXPECT_DOUBLE_EQ(m.bipolars[0].force_of_rate.At(-0.5), -150.0);
  EXPECT_DOUBLE_EQ(m.bipolars[0].preload, 50.0);
  ASSERT_EQ(m.frictions.size(), 1u);
  EXPECT_EQ(m.frictions[0].axis, 2);
  EXPECT_DOUBLE_EQ(m.frictions[0].force, 800.0);
  EXPECT_DOUBLE_EQ(m.frictions[0].velocity, 1e-3);
  EXPECT_FALSE(m.frictions[0].elastic());
  EXPECT_EQ(m.frictions[0].normal.kind, ForceSource::kNone);
}

TEST(VehicleFile, ReadsAGeneralBushing) {
  // a 6 x 6 stiffness (with an expression and a coupling), a lateral
  // clearance characteristic and rotational damping; refused: the matrix
  // with the diagonal keys, a matrix of 5 rows, a characteristic off 0 at 0
  const std::string head =
      "[parameters]\nk = 2e6\n"
      "[[body]]\nname = \"w\"\nmass = 1813\ninertia = [1, 1, 1]\nposition = [0, 0, 0.46]\nwheelset = true\n"
      "[[element]]\nname = \"bush\"\na = \"track\"\nb = \"w\"\npoint = [0, 0, 0.46]\n";
  std::string matrix = "stiffness_matrix = [";
  for (int i = 0; i < 6; ++i) {
    matrix += "[";
    for (int j = 0; j < 6; ++j)
      matrix += std::string(i == j                                     ? "\"k\""
                            : (i == 0 && j == 4) || (i == 4 && j == 0) ? "3e4"
                                                                       : "0") +
                (j < 5 ? ", " : "]");
    matrix += i < 5 ? ", " : "]\n";
  }
  const VehicleModel m = FromText(head + matrix);
  ASSERT_EQ(m.elements.size(), 1u);
  EXPECT_TRUE(m.elements[0].coupled);
  EXPECT_DOUBLE_EQ(m.elements[0].stiffness_matrix(2, 2), 2e6);
  EXPECT_DOUBLE_EQ(m.elements[0].stiffness_matrix(4, 0), 3e4);
  const VehicleModel c = FromText(head +
                                  "stiffness = [1e6, 0, 1e6]\nrotational_damping = [0, 0, 4e3]\n"
                                  "characteristic_y = [[-0.03, -2e4], [-0.01, 0], [0.01, 0], [0.03, 2e4]]\n");
  EXPECT_FALSE(c.elements[0].coupled);
  EXPECT_DOUBLE_EQ(c.elements[0].rotational_damping.z(), 4e3);
  EXPECT_DOUBLE_EQ(c.elements[0].characteristic[1].At(0.02), 1e4);
  EXPECT_TRUE(c.elements[0].characteristic[0].empty());
  auto error = [&](const std::string& text) -> std::string {
    try {
      FromText(head + text);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error(matrix + "stiffness = [1, 1, 1]\n").find("not both"), std::string::npos);
  EXPECT_NE(error("damping_matrix = [[0, 0, 0, 0, 0, 0]]\n").find("must have 6 rows of 6 values"), std::string::npos);
  EXPECT_NE(error("characteristic_x = [[-1, 0], [1, 2]]\n").find("must pass through 0 at 0"), std::string::npos);
  EXPECT_NE(error("characteristic_rz = [[0, 0, 1]]\n").find("every row must hold 2 values"), std::string::npos);
}

TEST(VehicleFile, ReadsAFrictionWedgeFollowingItsSpring) {
  // a friction element in the x-z plane whose limit is 0.35 times the
  // vertical force of the element "column spring", elasto-plastic
  const VehicleModel m = FromText(
      "[[body]]\nname = \"w\"\nmass = 1813\ninertia = [1, 1, 1]\nposition = [0, 0, 0.46]\nwheelset = true\n"
      "[[friction]]\nname = \"wedge\"\na = \"track\"\nb = \"w\"\npoint = [0, 0.5, 0.46]\naxis = \"x\"\n"
      "second_axis = \"z\"\nnormal = \"column spring\"\nnormal_axis = \"y\"\ncoefficient = 0.35\n"
      "stiffness = 2e7\n"
      "[[element]]\nname = \"column spring\"\na = \"track\"\nb = \"w\"\npoint = [0, 0.5, 0.46]\n"
      "stiffness = [0, 1e6, 0]\n");
  ASSERT_EQ(m.frictions.size(), 1u);
  const FrictionElement& f = m.frictions[0];
  EXPECT_EQ(f.axis, 0);
  EXPECT_EQ(f.axis2, 2);
  EXPECT_EQ(f.normal.kind, ForceSource::kLinear);
  EXPECT_EQ(f.normal.index, 0);
  EXPECT_EQ(f.normal.axis, 1);
  EXPECT_DOUBLE_EQ(f.coefficient, 0.35);
  EXPECT_DOUBLE_EQ(f.force, 0.0);
  EXPECT_TRUE(f.elastic());
  EXPECT_EQ(m.FrictionSliders(), 2);
  EXPECT_DOUBLE_EQ(f.Limit(-1e4), 3500.0);
}

}  // namespace
}  // namespace flange::runtime
