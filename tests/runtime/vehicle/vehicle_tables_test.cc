// Tests for runtime/vehicle with a contact table per wheelset: Vehicle 1
// with its third wheelset on turned wheels of another profile and radius
// (a 1:20 cone of r0 = 0.45 m on the same 60E1 rails at 1:40) and the
// others on S1002 of r0 = 0.46 m.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "flange/runtime/vehicle/vehicle.h"
#include "profiles/contact/fixtures.h"
#include "runtime/runtime_table.h"

namespace flange::runtime {
namespace {

const ContactTable& S1002() { return testing::S1002On60E1RuntimeTable(); }

// the cone's table, its nominal rolling radius 10 mm below the wheelsets' centre height
const ContactTable& Cone() {
  static const ContactTable t = [] {
    contact::TableGrid g;
    g.dalpha_count = 11;
    g.dalpha_max_rad = 0.01;
    return ContactTable(contact::BuildContactTable(
        contact::SymmetricSetup(contact::testing::Standard("cone20"), contact::testing::Standard("60e1"),
                                std::atan(1.0 / 40.0), 1435.0, 1360.0, 0.45),
        {}, g));
  }();
  return t;
}

constexpr std::size_t kCone = 2;  // the third wheelset

// Vehicle 1 at 30 m/s on linear Kalker
ContactSettings Kalker() {
  ContactSettings c;
  c.creep_model = CreepModel::kLinearKalker;
  return c;
}

std::vector<const ContactTable*> Mixed() { return {&S1002(), &S1002(), &Cone(), &S1002()}; }

void ExpectSameContacts(const WheelsetContacts& a, const WheelsetContacts& b, const char* what) {
  for (std::size_t side = 0; side < 2; ++side)
    for (std::size_t c = 0; c < 2; ++c) {
      SCOPED_TRACE(std::string(what) + " side " + std::to_string(side) + " candidate " + std::to_string(c));
      EXPECT_EQ(a[side][c].active, b[side][c].active);
      EXPECT_DOUBLE_EQ(a[side][c].normal, b[side][c].normal);
      EXPECT_DOUBLE_EQ(a[side][c].angle, b[side][c].angle);
      EXPECT_DOUBLE_EQ(a[side][c].xi, b[side][c].xi);
      EXPECT_DOUBLE_EQ(a[side][c].fy, b[side][c].fy);
    }
}

TEST(VehicleTables, EachWheelsetTakesItsContactsFromItsOwnTable) {
  // At any state a wheelset's contacts depend on its own motion and table
  // alone: in the mixed vehicle the cone wheelset's are those of an
  // all-cone vehicle and the others' those of the all-S1002 vehicle, in the
  // same state, to round-off. The state shifts every wheelset 4 mm left,
  // where the two profiles differ plainly (the cone's tread angle stays at
  // its 1:20 less the 1:40 inclination, S1002's has grown)
  const VehicleModel m = ManchesterVehicle1();
  const RunConditions conditions = RunConditions::AtSpeed(30.0, Kalker());
  const VehicleDynamics mixed(m, conditions, Mixed()), s1002(m, conditions, S1002()), cone(m, conditions, Cone());
  std::vector<double> x = mixed.InitialState();
  const StateLayout layout = mixed.Layout();
  for (int w : m.Wheelsets()) x[layout.Index(static_cast<std::size_t>(w), Coordinate::kY)] += 0.004;
  for (std::size_t k = 0; k < 4; ++k) {
    WheelsetContacts got, want;
    mixed.Contacts(0.0, x.data(), static_cast<int>(k), &got);
    (k == kCone ? cone : s1002).Contacts(0.0, x.data(), static_cast<int>(k), &want);
    ExpectSameContacts(got, want, k == kCone ? "cone wheelset" : "S1002 wheelset");
    EXPECT_EQ(&mixed.contact(k).table(), k == kCone ? &Cone() : &S1002());
  }
  WheelsetContacts on_cone, on_s1002;
  mixed.Contacts(0.0, x.data(), static_cast<int>(kCone), &on_cone);
  mixed.Contacts(0.0, x.data(), 0, &on_s1002);
  EXPECT_GT(std::abs(on_cone[0][0].angle - on_s1002[0][0].angle), 0.01);
}

TEST(VehicleTables, ASmallerWheelStandsLowerAndSpinsFaster) {
  // The cone wheelset's table has r0 = 0.45 m under a centre height of
  // 0.46 m: at rest its centre stands 10 mm lower than its table's rest
  // position says (exactly: the state is its displacement from the 0.46 m
  // centre), and it rolls at v / 0.45. Rolling at v / 0.46 instead would
  // give it a longitudinal creepage of 1 - 0.45 / 0.46 = 2.2e-2; at its
  // rest position rolling straight what is left is the centred contact's
  // rolling radius off the nominal one (the cone touches where the rail's
  // slope is 1:20, a few mm off the running circle: 0.2 mm of radius, 4.9e-4;
  // S1002 2.1e-4), allowed 1e-3
  const VehicleModel m = ManchesterVehicle1();
  const RunConditions conditions = RunConditions::AtSpeed(30.0, Kalker());
  const VehicleDynamics v(m, conditions, Mixed());
  const std::vector<double> x = v.InitialState();
  const StateLayout layout = v.Layout();
  const std::vector<int> ws = m.Wheelsets();
  double rest_z = 0.0, rest_roll = 0.0, s1002_z = 0.0;
  const WheelRailContact cone(Cone(), conditions.contact), s1002(S1002(), conditions.contact);
  const double load = v.StaticWheelLoad(ws[kCone]);
  cone.RestPosition(load, {0.0, 0.0}, &rest_z, &rest_roll);
  EXPECT_NEAR(x[layout.Index(static_cast<std::size_t>(ws[kCone]), Coordinate::kZ)], rest_z - 0.01, 1e-15);
  s1002.RestPosition(v.StaticWheelLoad(ws[0]), {0.0, 0.0}, &s1002_z, &rest_roll);
  EXPECT_NEAR(x[layout.Index(static_cast<std::size_t>(ws[0]), Coordinate::kZ)], s1002_z, 1e-15);
  for (std::size_t k = 0; k < 4; ++k) {
    WheelsetContacts c;
    v.Contacts(0.0, x.data(), static_cast<int>(k), &c);
    for (std::size_t side = 0; side < 2; ++side) {
      EXPECT_TRUE(c[side][0].active);
      EXPECT_LT(std::abs(c[side][0].xi), 1e-3) << "wheelset " << k + 1 << " side " << side;
    }
  }
}

TEST(VehicleTables, OneTablePerWheelsetIsRequired) {
  const VehicleModel m = ManchesterVehicle1();
  const RunConditions conditions = RunConditions::AtSpeed(30.0, Kalker());
  EXPECT_THROW(VehicleDynamics(m, conditions, std::vector<const ContactTable*>{&S1002(), &Cone()}),
               std::invalid_argument);
  EXPECT_THROW(VehicleDynamics(m, conditions, std::vector<const ContactTable*>{&S1002(), &S1002(), nullptr, &S1002()}),
               std::invalid_argument);
}

}  // namespace
}  // namespace flange::runtime
