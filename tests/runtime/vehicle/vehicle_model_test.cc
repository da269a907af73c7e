// Tests for runtime/vehicle_model: the preloads of static equilibrium and
// the fit of a contact table to the vehicle's profiles and radius.
#include "flange/runtime/vehicle/vehicle_model.h"

#include <gtest/gtest.h>
#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "flange/runtime/vehicle/vehicle.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "flange/contact/table.h"
#include "flange/formats/error.h"
#include "profiles/contact/fixtures.h"

namespace flange::runtime {
namespace {

const ContactTable& Table() {
  static const ContactTable t(contact::testing::S1002On60E1Table());
  return t;
}

TEST(Vehicle, PreloadsCarryEveryBodyEvenly) {
  const VehicleModel m = ManchesterVehicle1();
  const double g = m.gravity;
  // secondary springs: a quarter of the car body each; primary: an eighth
  // of the car body and a quarter of the bogie each
  for (const LinearElement& e : m.elements) {
    if (e.body_b == 0) EXPECT_NEAR(e.preload.z(), 32000.0 * g / 4.0, 1e-6) << e.name;
    else EXPECT_NEAR(e.preload.z(), (32000.0 / 2.0 + 2615.0) * g / 4.0, 1e-6) << e.name;
  }
}

TEST(Vehicle, TableMustFitTheVehiclesProfilesAndRadius) {
  // Vehicle 1 says S1002 on 60E1 (names compared without case) with its
  // wheelset centres at r0 = 0.46 m, as the table has them
  VehicleModel m = ManchesterVehicle1();
  EXPECT_EQ(TableMismatch(m, Table()), "");
  m.wheel_profile = "S1002";
  EXPECT_EQ(TableMismatch(m, Table()), "");
  m.rail_profile = "uic54";
  EXPECT_NE(TableMismatch(m, Table())
                .find("the table's left rail profile is '60e1' but vehicle 'Manchester benchmark "
                      "Vehicle 1' runs on 'uic54'"),
            std::string::npos);
  m.rail_profile.clear();
  m.bodies[4].position.z() += 2e-3;  // a wheelset 2 mm higher: a larger wheel than the table's
  EXPECT_NE(TableMismatch(m, Table())
                .find("wheelset 'wheelset 2' has its centre at z = 0.4620 m but the table's "
                      "wheels have r0 = 0.4600 m"),
            std::string::npos)
      << TableMismatch(m, Table());
}

}  // namespace
}  // namespace flange::runtime
