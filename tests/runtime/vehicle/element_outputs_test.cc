// Tests for the force elements' outputs (vehicle.h Elements, start_forces.h):
// on Vehicle 1 at its start the vertical forces of each suspension stage sum
// to the weight they carry; a linear element reports the force the
// equations use; a series damper's force equals its spring's; a bump stop
// reports contact beyond its clearance only.
#include "flange/runtime/run/start_forces.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "flange/runtime/vehicle/state_layout.h"
#include "flange/runtime/vehicle/vehicle.h"
#include "profiles/contact/fixtures.h"

namespace flange::runtime {
namespace {

const ContactTable& Table() {
  static const ContactTable t(contact::testing::S1002On60E1Table());
  return t;
}

TEST(ElementOutputs, Vehicle1StagesCarryTheirWeightsAtTheStart) {
  // Vehicle 1 (Manchester benchmark): car body 32 000 kg on the secondary
  // springs, two bogies of 2 615 kg with it on the primary springs
  const VehicleDynamics v(ManchesterVehicle1(), RunConditions::AtSpeed(0.0), Table());
  const StartForces f = ForcesAtStart(v, v.InitialState());
  const double g = v.model().gravity;
  ASSERT_EQ(f.stages.size(), 2u);
  const StartStage& primary = f.stages[0];
  const StartStage& secondary = f.stages[1];
  EXPECT_EQ(primary.name, "primary");
  EXPECT_EQ(primary.elements, 8);
  EXPECT_EQ(secondary.elements, 6);  // four springs and the two lateral bump stops
  EXPECT_NEAR(primary.weight, (32000.0 + 2 * 2615.0) * g, 1e-6);
  EXPECT_NEAR(secondary.weight, 32000.0 * g, 1e-6);
  // the bodies start sunk by the wheelsets' mean rail compression, so every
  // spring is at its preload: the sums are the weights to rounding
  EXPECT_NEAR(primary.vertical / primary.weight, 1.0, 1e-12);
  EXPECT_NEAR(secondary.vertical / secondary.weight, 1.0, 1e-12);
  for (const StartForceRow& r : f.rows) EXPECT_NEAR(r.force.z(), r.static_vertical, 1e-6) << r.name;
}

TEST(ElementOutputs, ALinearElementReportsTheForceTheEquationsUse) {
  const VehicleDynamics v(ManchesterVehicle1(), RunConditions::AtSpeed(0.0), Table());
  std::vector<double> x = v.InitialState();
  // the car body 5 mm lower than at the start, sinking at 0.1 m/s: each
  // secondary spring gives kz 5 mm and its damper cz 0.1 m/s more
  x[StateLayout::Index(0, Coordinate::kZ)] -= 5e-3;
  x[StateLayout::Index(0, Coordinate::kZ, true)] = -0.1;
  ElementStates s;
  v.Elements(0.0, x.data(), &s);
  std::size_t k = 0;
  while (v.model().elements[k].name != "secondary front bogie left") ++k;
  const LinearElement& e = v.model().elements[k];
  ASSERT_EQ(e.body_b, 0);
  EXPECT_NEAR(s.linear[k].force.z(), e.preload.z() + e.stiffness.z() * 5e-3 + e.damping.z() * 0.1, 1e-6);
  EXPECT_NEAR(s.linear[k].deflection.z(), -5e-3, 1e-12);
  EXPECT_NEAR(s.linear[k].rate.z(), -0.1, 1e-12);
  // the bump stops touch only beyond their 25 mm clearance
  EXPECT_FALSE(s.stops[0].contact);
  x[StateLayout::Index(0, Coordinate::kY)] = 0.03;
  v.Elements(0.0, x.data(), &s);
  EXPECT_TRUE(s.stops[0].contact);
  EXPECT_NEAR(s.stops[0].force.y(), -600.0, 1e-6);  // 30 mm: the curve's first point, pushing back
}

TEST(ElementOutputs, ASeriesDampersForceEqualsItsSpringsForce) {
  // a yaw damper on end bushes (series stiffness) between bogie and car body,
  // with a nonlinear damper: in the state equation g(e_d') = k_s (e - e_d)
  VehicleModel m = ManchesterVehicle1();
  RunConditions conditions = RunConditions::AtSpeed(0.0);
  BipolarElement d;
  d.name = "yaw damper";
  d.body_a = 1;
  d.body_b = 0;
  d.point_a = Eigen::Vector3d(9.5, 1.3, 0.6);
  d.point_b = Eigen::Vector3d(7.5, 1.3, 0.6);
  d.force_of_rate.x = {-0.1, -0.01, 0.01, 0.1};
  d.force_of_rate.y = {-8000.0, -4000.0, 4000.0, 8000.0};
  d.series_stiffness = 5e6;
  m.bipolars.push_back(d);
  const VehicleDynamics v(m, conditions, Table());
  std::vector<double> x = v.InitialState();
  x[StateLayout::Index(0, Coordinate::kYaw)] = 1e-3;  // the car body yawed: the damper stretched
  x[StateLayout::kPerBody * m.bodies.size()] = 2e-4;  // its own extension lagging
  ElementStates s;
  v.Elements(0.0, x.data(), &s);
  const ElementState& b = s.bipolars[0];
  EXPECT_GT(std::abs(b.series_force), 100.0);
  EXPECT_NEAR(b.damper_force, b.series_force, 1e-9 * std::abs(b.series_force));
  EXPECT_NEAR(b.tension, b.series_force, 1e-9);  // no spring of its own, no preload
  EXPECT_NEAR(b.series_force, 5e6 * (b.deflection.x() - 2e-4), 1e-6);
}

}  // namespace
}  // namespace flange::runtime
