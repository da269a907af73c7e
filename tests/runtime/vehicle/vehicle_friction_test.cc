// Tests for the friction elements in runtime/vehicle: a block resting on
// a vertical spring (its weight the spring's preload) and held along x by
// a friction element whose limit is mu times that spring's force, pushed
// along x. Against the closed forms of the elasto-plastic (Dahl) law and
// Coulomb's limit (force_elements.h).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flange/runtime/integrator/integrator.h"
#include "flange/runtime/vehicle/vehicle.h"
#include "runtime/block_model.h"
#include "runtime/runtime_table.h"

namespace flange::runtime {
namespace {

constexpr double kMass = 1000.0, kMu = 0.3, kStiffness = 1e6;  // kg, 1, N/m
using testing::kBlock;

// a wheelset at rest (every model has one) and the block on its spring,
// with a damper c (N s/m) along x
VehicleModel Block(double damping_x) {
  VehicleModel m = testing::WheelsetAndBlock(kMass);
  const BodyDef& b = m.bodies[kBlock];
  LinearElement spring;
  spring.name = "spring";
  spring.body_b = kBlock;
  spring.point = b.position;
  spring.stiffness = Eigen::Vector3d(0.0, 0.0, 1e6);
  spring.damping = Eigen::Vector3d(damping_x, 0.0, 2.0 * std::sqrt(1e6 * kMass));  // vertically critical
  spring.preload = Eigen::Vector3d(0.0, 0.0, kMass * m.gravity);
  m.elements.push_back(spring);
  FrictionElement f;
  f.name = "wedge";
  f.body_b = kBlock;
  f.point = b.position;
  f.axis = 0;
  f.coefficient = kMu;
  f.normal = {ForceSource::kLinear, 0, 2};
  f.stiffness = kStiffness;
  m.frictions.push_back(f);
  return m;
}

// at rest, the block pushed along x by `push` (N against s)
RunConditions Pushed(const VehicleModel& m, const Curve& push) {
  RunConditions c = RunConditions::AtSpeed(0.0);
  ExternalForce e;
  e.name = "push";
  e.body = kBlock;
  e.point = m.bodies[kBlock].position;
  e.x = push;
  e.y = e.z = Curve{{0.0}, {0.0}, true};
  c.external.push_back(e);
  return c;
}

struct BlockRun {
  std::vector<double> x, xdot;
  ElementStates elements;
};

BlockRun RunFor(const VehicleModel& m, const RunConditions& conditions, double duration) {
  const VehicleDynamics v(m, conditions, testing::S1002On60E1RuntimeTable());
  BlockRun r;
  r.x = v.InitialState();
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  Integrator in(
      r.x.size(), [&](double t, const double* s, double* d) { return v.Rhs(t, s, d); }, o, 0.0, r.x.data());
  EXPECT_TRUE(in.Advance(duration, r.x.data())) << in.error();
  r.xdot.resize(r.x.size());
  v.Rhs(duration, r.x.data(), r.xdot.data());
  v.Elements(duration, r.x.data(), &r.elements);
  return r;
}

TEST(FrictionElement, StickBelowItsLimitAtTheDahlDisplacement) {
  // pushed up slowly (over 2 s) to half the limit mu m g and held: the
  // block stops (no creep) where the loading curve F = F_lim (1 - exp(-k d
  // / F_lim)) carries the push, d = -(F_lim / k) ln(1 - P / F_lim) =
  // F_lim ln 2 / k (2.04 mm). Critically damped along x, so the loading is
  // monotonic; the damper's share during the ramp is gone by the end of
  // the 2 s hold (its rate below 1e-8 m/s), allowed 1e-4 of d
  const double limit = kMu * kMass * VehicleModel().gravity, push = 0.5 * limit;
  const VehicleModel m = Block(2.0 * std::sqrt(kStiffness * kMass));
  const BlockRun r = RunFor(m, Pushed(m, Curve{{0.0, 2.0}, {0.0, push}, true}), 4.0);
  const StateLayout layout{m.bodies.size()};
  const double d = r.x[layout.Index(kBlock, Coordinate::kX)];
  EXPECT_NEAR(d, limit * std::log(2.0) / kStiffness, 1e-4 * d);
  EXPECT_LT(std::abs(r.x[layout.Index(kBlock, Coordinate::kX, true)]), 1e-8);
  EXPECT_NEAR(-r.elements.frictions[0].force.x(), push, 1e-4 * push);
}

TEST(FrictionElement, SlipsAtMuTimesItsNormalForceAbove) {
  // pushed with 1.5 mu m g at once and without a damper: the element
  // carries at most F_lim and within a few F_lim / k of sliding it carries
  // F_lim to 1 - exp(-k d / F_lim); after 0.5 s (d about 0.2 m) the block
  // accelerates at (P - F_lim) / m = 0.5 mu g, the element carrying
  // F_lim = mu N with N the spring's force (the weight, once the block's
  // start 2 um low, where the wheelset's rest sinks the bodies, has
  // settled), both to 1e-5 of F_lim: the force is k (d - z) of d and z near
  // 0.2 m, which the integrator's relative 1e-8 holds to some 1e-9 m, 1e-3 N
  const double limit = kMu * kMass * VehicleModel().gravity, push = 1.5 * limit;
  const VehicleModel m = Block(0.0);
  const BlockRun r = RunFor(m, Pushed(m, Curve{{0.0}, {push}, true}), 0.5);
  const StateLayout layout{m.bodies.size()};
  EXPECT_GT(r.x[layout.Index(kBlock, Coordinate::kX)], 0.15);
  const double normal = r.elements.linear[0].force.z();
  EXPECT_NEAR(normal, kMass * m.gravity, 1e-6 * normal);
  EXPECT_NEAR(-r.elements.frictions[0].force.x(), kMu * normal, 1e-5 * limit);
  EXPECT_NEAR(r.xdot[layout.Index(kBlock, Coordinate::kX, true)], (push - kMu * normal) / kMass, 1e-5 * limit / kMass);
}

TEST(FrictionElement, InAPlaneItsLimitBoundsTheResultant) {
  // the same element acting in x and y, pushed with 1.5 F_lim at 30
  // degrees off x: it slides along the push, carrying F_lim along it (the
  // components F_lim cos 30 and F_lim sin 30 to 1e-6 of F_lim)
  const double limit = kMu * kMass * VehicleModel().gravity, push = 1.5 * limit, c = std::cos(M_PI / 6),
               s = std::sin(M_PI / 6);
  VehicleModel m = Block(0.0);
  m.frictions[0].axis2 = 1;
  RunConditions pushed = Pushed(m, Curve{{0.0}, {push * c}, true});
  pushed.external[0].y = Curve{{0.0}, {push * s}, true};
  const BlockRun r = RunFor(m, pushed, 0.5);
  EXPECT_NEAR(-r.elements.frictions[0].force.x(), limit * c, 1e-6 * limit);
  EXPECT_NEAR(-r.elements.frictions[0].force.y(), limit * s, 1e-6 * limit);
}

}  // namespace
}  // namespace flange::runtime
