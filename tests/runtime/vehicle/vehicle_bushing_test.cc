// Tests for the general bushing in runtime/vehicle: a linear element with
// full 6x6 stiffness and damping matrices, rotational damping and
// nonlinear characteristics with a clearance, between the track and a
// block whose CG is the element's point (so the generalised deflection is
// the block's own six coordinates). Against the bushing law itself and
// static equilibrium (force_elements.h).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "flange/runtime/vehicle/vehicle.h"
#include "runtime/block_model.h"
#include "runtime/runtime_table.h"

namespace flange::runtime {
namespace {

using testing::kBlock;
constexpr double kMass = 500.0;

using Vector6 = Eigen::Matrix<double, 6, 1>;

// a symmetric positive definite stiffness with every direction coupled:
// translations 1e6-2e6 N/m, rotations 1e5-3e5 N m/rad, couplings of a
// tenth of the geometric mean
LinearElement::Matrix6 CoupledStiffness() {
  const Vector6 diag = (Vector6() << 1e6, 2e6, 1.5e6, 1e5, 2e5, 3e5).finished();
  LinearElement::Matrix6 k;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      k(i, j) = i == j ? diag(i) : 0.1 * std::sqrt(diag(i) * diag(j)) * ((i + j) % 2 ? 1.0 : -1.0);
  return 0.5 * (k + k.transpose());
}

VehicleModel BlockOn(const LinearElement& bushing) {
  VehicleModel m = testing::WheelsetAndBlock(kMass);
  LinearElement e = bushing;
  e.body_b = kBlock;
  e.point = m.bodies[kBlock].position;
  e.preload = Eigen::Vector3d(0.0, 0.0, kMass * m.gravity);
  m.elements.push_back(e);
  return m;
}

// the block's six displacements q and rates set in the rest state
std::vector<double> BlockState(const VehicleDynamics& v, const Vector6& q, const Vector6& rate) {
  std::vector<double> x(static_cast<std::size_t>(v.StateSize()), 0.0);
  const std::size_t base = StateLayout::Index(kBlock, Coordinate::kX);
  for (std::size_t j = 0; j < 6; ++j) {
    x[base + j] = q(static_cast<Eigen::Index>(j));
    x[base + 6 + j] = rate(static_cast<Eigen::Index>(j));
  }
  return x;
}

TEST(Bushing, ItsForceAndMomentAreTheMatricesOnTheSixDeflections) {
  // (f, m) = (preload, 0) - K q - C q' with every coupling, to round-off
  LinearElement b;
  b.coupled = true;
  b.stiffness_matrix = CoupledStiffness();
  b.damping_matrix = 1e-2 * CoupledStiffness();
  const VehicleModel m = BlockOn(b);
  const VehicleDynamics v(m, RunConditions::AtSpeed(0.0), testing::S1002On60E1RuntimeTable());
  const Vector6 q = (Vector6() << 1e-3, -2e-3, 5e-4, 2e-3, -1e-3, 3e-3).finished();
  const Vector6 rate = (Vector6() << 0.01, 0.02, -0.01, 0.05, 0.03, -0.02).finished();
  const std::vector<double> x = BlockState(v, q, rate);
  ElementStates s;
  v.Elements(0.0, x.data(), &s);
  const Vector6 w = -(b.stiffness_matrix * q + b.damping_matrix * rate);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(s.linear[0].force(k), (k == 2 ? kMass * m.gravity : 0.0) + w(k), 1e-9 * std::abs(w(k)) + 1e-9);
    EXPECT_NEAR(s.linear[0].moment(k), w(3 + k), 1e-9 * std::abs(w(3 + k)));
  }
}

TEST(Bushing, HoldsAStaticLoadAtTheInverseOfItsStiffness) {
  // pushed along x and y at its CG (the element's point) the block stands
  // at q = K^-1 (Px, Py, 0, 0, 0, 0), turning too through the couplings:
  // there its accelerations vanish but for the push turning with the
  // block (its loads are in body axes), second order in the 1e-4 rad
  // rotations, allowed 1e-3 of P / m
  LinearElement b;
  b.coupled = true;
  b.stiffness_matrix = CoupledStiffness();
  VehicleModel m = BlockOn(b);
  const double px = 2e3, py = -1e3;
  ExternalForce push;
  push.name = "push";
  push.body = kBlock;
  push.point = m.bodies[kBlock].position;
  push.x = Curve{{0.0}, {px}, true};
  push.y = Curve{{0.0}, {py}, true};
  push.z = Curve{{0.0}, {0.0}, true};
  RunConditions pushed = RunConditions::AtSpeed(0.0);
  pushed.external.push_back(push);
  const VehicleDynamics v(m, pushed, testing::S1002On60E1RuntimeTable());
  const Vector6 q = b.stiffness_matrix.ldlt().solve((Vector6() << px, py, 0.0, 0.0, 0.0, 0.0).finished());
  EXPECT_GT(q.tail<3>().cwiseAbs().maxCoeff(), 1e-4);  // the couplings turn it
  const std::vector<double> x = BlockState(v, q, Vector6::Zero());
  std::vector<double> xdot(x.size());
  v.Rhs(0.0, x.data(), xdot.data());
  for (std::size_t j = 0; j < 3; ++j)
    EXPECT_NEAR(xdot[StateLayout::Index(kBlock, Coordinate::kX, true) + j], 0.0, 1e-3 * px / kMass) << j;
}

TEST(Bushing, AClearanceIsAFlatPartOfItsCharacteristic) {
  // laterally 10 mm of clearance, then 1e6 N/m (a bilinear stop), with a
  // vertical spring and rotational damping about z: inside the clearance
  // no lateral force, beyond it k (|y| - 10 mm), continued past the last
  // point with its slope; the yaw rate meets -c_rz r; all to round-off
  LinearElement b;
  b.stiffness = Eigen::Vector3d(0.0, 0.0, 1e6);
  b.rotational_damping = Eigen::Vector3d(0.0, 0.0, 4e3);
  b.characteristic[1] = Curve{{-0.03, -0.01, 0.01, 0.03}, {-2e4, 0.0, 0.0, 2e4}, false};
  const VehicleModel m = BlockOn(b);
  const VehicleDynamics v(m, RunConditions::AtSpeed(0.0), testing::S1002On60E1RuntimeTable());
  for (const auto& [y, force] : {std::pair{0.005, 0.0}, std::pair{-0.008, 0.0}, std::pair{0.02, -1e4},
                                 std::pair{-0.025, 1.5e4}, std::pair{0.04, -3e4}}) {
    const std::vector<double> x = BlockState(v, (Vector6() << 0.0, y, 0.0, 0.0, 0.0, 0.0).finished(),
                                             (Vector6() << 0.0, 0.0, 0.0, 0.0, 0.0, 0.1).finished());
    ElementStates s;
    v.Elements(0.0, x.data(), &s);
    EXPECT_NEAR(s.linear[0].force.y(), force, 1e-9 * std::abs(force) + 1e-9) << y;
    EXPECT_NEAR(s.linear[0].moment.z(), -400.0, 1e-9);
  }
}

TEST(Bushing, IsRefusedWhenMalformed) {
  LinearElement both;
  both.coupled = true;
  both.stiffness = Eigen::Vector3d(1.0, 0.0, 0.0);
  std::string why;
  EXPECT_FALSE(BlockOn(both).IsValid(&why));
  EXPECT_NE(why.find("not both"), std::string::npos) << why;
  LinearElement offset;
  offset.characteristic[0] = Curve{{-1.0, 1.0}, {1.0, 3.0}, false};
  EXPECT_FALSE(BlockOn(offset).IsValid(&why));
  EXPECT_NE(why.find("through 0 at 0"), std::string::npos) << why;
}

}  // namespace
}  // namespace flange::runtime
