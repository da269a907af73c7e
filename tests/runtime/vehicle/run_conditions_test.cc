// Tests for runtime/vehicle/run_conditions: one vehicle model, read once,
// runs under any number of conditions. The model is the vehicle only, so
// the same object under two speeds and two creep models must give exactly
// what a freshly read model gives under each (nothing of one run stays in
// the model), each run its own frame speed and creep law; conditions that
// do not fit the model are refused in one line.
#include "flange/runtime/vehicle/run_conditions.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "flange/runtime/integrator/integrator.h"
#include "flange/runtime/vehicle/vehicle.h"
#include "flange/runtime/vehicle/vehicle_file.h"
#include "runtime/runtime_table.h"

namespace flange::runtime {
namespace {

const std::filesystem::path kVehicle1 =
    std::filesystem::path(FLANGE_SOURCE_DIR) / "runtime/vehicles/manchester_vehicle1.toml";

RunConditions With(double speed, CreepModel creep) {
  ContactSettings c;
  c.creep_model = creep;
  return RunConditions::AtSpeed(speed, c);
}

// 0.3 s from the front wheelset 2 mm off centre: the final state
std::vector<double> RunOffCentre(const VehicleDynamics& v) {
  std::vector<double> x = v.InitialState();
  x[StateLayout::Index(3, Coordinate::kY)] = 2e-3;
  IntegratorOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-9;
  Integrator in(
      x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, v.SolverOptions(o, 1e-6), 0.0,
      x.data());
  EXPECT_TRUE(in.Advance(0.3, x.data())) << in.error();
  return x;
}

TEST(RunConditions, OneModelRunsUnderTwoSpeedsAndTwoCreepModels) {
  const VehicleModel model = ReadVehicleFile(kVehicle1);  // read once
  const ContactTable& table = testing::S1002On60E1RuntimeTable();
  const VehicleDynamics slow(model, With(30.0, CreepModel::kLinearKalker), table),
      fast(model, With(50.0, CreepModel::kFastsim), table);
  // each frame at its own speed: a body's station moves v t exactly
  EXPECT_EQ(slow.Station(2.0, 0) - slow.Station(0.0, 0), 60.0);
  EXPECT_EQ(fast.Station(2.0, 0) - fast.Station(0.0, 0), 100.0);
  EXPECT_EQ(slow.conditions().contact.creep_model, CreepModel::kLinearKalker);
  EXPECT_EQ(fast.conditions().contact.creep_model, CreepModel::kFastsim);
  const std::vector<double> a = RunOffCentre(slow), b = RunOffCentre(fast);
  // the same runs from a model read afresh for each: the same bits
  const VehicleDynamics slow_again(ReadVehicleFile(kVehicle1), With(30.0, CreepModel::kLinearKalker), table),
      fast_again(ReadVehicleFile(kVehicle1), With(50.0, CreepModel::kFastsim), table);
  EXPECT_EQ(a, RunOffCentre(slow_again));
  EXPECT_EQ(b, RunOffCentre(fast_again));
  // and the two conditions are two runs: the front wheelset's lateral
  // motion differs (another speed, another creep law)
  const std::size_t y = StateLayout::Index(3, Coordinate::kY);
  EXPECT_GT(std::abs(a[y] - b[y]), 1e-6);
}

TEST(RunConditions, ConditionsThatDoNotFitTheModelAreRefused) {
  const VehicleModel model = ReadVehicleFile(kVehicle1);
  const ContactTable& table = testing::S1002On60E1RuntimeTable();
  RunConditions c = RunConditions::AtSpeed(10.0);
  EXPECT_EQ(c.Mismatch(model), "");
  c.controller.body = 7;  // Vehicle 1 has bodies 0..6
  EXPECT_NE(c.Mismatch(model).find("unknown body"), std::string::npos) << c.Mismatch(model);
  EXPECT_THROW(VehicleDynamics(model, c, table), std::invalid_argument);
  c = RunConditions::AtSpeed(10.0);
  c.controller.gain = -1.0;
  EXPECT_NE(c.Mismatch(model).find("gain"), std::string::npos);
  c = RunConditions::AtSpeed(10.0);
  c.wheel_forms.assign(3, {WheelForm(), WheelForm()});  // four wheelsets
  EXPECT_NE(c.Mismatch(model).find("one pair per wheelset"), std::string::npos);
  c = RunConditions::AtSpeed(10.0);
  ExternalForce e;
  e.name = "coupler";
  e.body = -1;
  c.external.push_back(e);
  EXPECT_NE(c.Mismatch(model).find("'coupler' acts on an unknown body"), std::string::npos);
}

}  // namespace
}  // namespace flange::runtime
