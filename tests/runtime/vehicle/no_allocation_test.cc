// The right-hand side, its Jacobian and the integrator's steps never touch
// the heap (DESIGN.md: "the right-hand side never allocates").
//
// Counting: this test binary replaces malloc, calloc, realloc and the
// aligned allocators (forwarding to glibc's own), so it sees every heap
// allocation, Eigen's temporaries (which use malloc, not operator new) and
// the C libraries' included, not only operator new. Built with
// -DFLANGE_EIGEN_NO_MALLOC=ON the runtime and this test also define
// EIGEN_RUNTIME_NO_MALLOC, and Eigen itself asserts (in builds with
// assertions) on any allocation inside the measured stretches.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "flange/contact/table.h"
#include "flange/runtime/integrator/integrator.h"
#include "flange/runtime/run/train_model.h"
#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "flange/runtime/vehicle/vehicle.h"
#include "flange/runtime/vehicle/wheelset_dynamics.h"
#include "profiles/contact/fixtures.h"
#include "runtime/runtime_table.h"

#if !defined(__SANITIZE_ADDRESS__)
#define FLANGE_COUNT_MALLOC 1
namespace {
std::atomic<long> g_allocations{0};
}
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  ++g_allocations;
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
int posix_memalign(void** p, std::size_t align, std::size_t n) {
  ++g_allocations;
  *p = __libc_memalign(align, n);
  return *p ? 0 : ENOMEM;
}
void* aligned_alloc(std::size_t align, std::size_t n) {
  ++g_allocations;
  return __libc_memalign(align, n);
}
void* memalign(std::size_t align, std::size_t n) {
  ++g_allocations;
  return __libc_memalign(align, n);
}
}
#endif

namespace flange::runtime {
namespace {

// Counts allocations over its lifetime (and forbids Eigen's where built so).
class NoHeap {
 public:
  NoHeap() : start_(Count()) { Allow(false); }
  ~NoHeap() { Allow(true); }
  NoHeap(const NoHeap&) = delete;
  NoHeap& operator=(const NoHeap&) = delete;
  long allocations() const { return Count() - start_; }
  static long Count() {
#ifdef FLANGE_COUNT_MALLOC
    return g_allocations.load();
#else
    return 0;
#endif
  }

 private:
  static void Allow(bool on) {
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(on);
#else
    (void)on;
#endif
  }
  long start_;
};

const ContactTable& Table() {
  static const ContactTable t(contact::testing::S1002On60E1Table());
  return t;
}

TEST(NoAllocation, TheCounterSeesMallocAndNew) {
#ifndef FLANGE_COUNT_MALLOC
  GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
#endif
  const long a = NoHeap::Count();
  void* volatile p = std::malloc(24);
  std::free(p);
  const long b = NoHeap::Count();
  {
    std::vector<double> v(16);
    v[3] = 1.0;
  }
  Eigen::MatrixXd m = Eigen::MatrixXd::Random(4, 4);
  EXPECT_EQ(b - a, 1);
  EXPECT_GE(NoHeap::Count() - b, 2);  // operator new and Eigen's aligned malloc
  EXPECT_NE(m(0, 0), 2.0);
}

// Every element type, wheel form, series damper, coupler, twisting axle and
// independent wheels on Vehicle 1, in a canted curve with irregularities,
// rails moved by expressions and stiffness and friction along the track.
struct Everything {
  VehicleModel model;
  RunConditions conditions;
  TrackInput track;
  explicit Everything(CreepModel creep, RailModel rail = RailModel::kMassless,
                      NormalModel normal = NormalModel::kHertz) {
    ContactSettings s;
    s.creep_model = creep;
    s.rail_model = rail;
    s.normal_model = normal;
    model = ManchesterVehicle1();
    conditions = RunConditions::AtSpeed(30.0, s);
    conditions.controller.gain = 1e5;
    const int body = 0, bogie = 1;  // car body, front bogie
    BipolarElement series;
    series.name = "series yaw damper";
    series.body_a = bogie;
    series.body_b = body;
    series.point_a = Eigen::Vector3d(9.5, 1.2, 0.8);
    series.point_b = Eigen::Vector3d(8.0, 1.2, 0.8);
    series.force_of_extension = Curve{{0.0, 1.0}, {0.0, 1e5}, false};
    series.force_of_rate = Curve{{-1.0, 0.0, 1.0}, {-2e4, 0.0, 2e4}, false};
    series.series_stiffness = 5e6;
    model.bipolars.push_back(series);
    FrictionElement damper;
    damper.name = "friction damper";
    damper.body_a = bogie;
    damper.body_b = body;
    damper.point = Eigen::Vector3d(9.5, -1.0, 0.9);
    damper.axis = 2;
    damper.force = 2e3;
    damper.velocity = 0.01;
    model.frictions.push_back(damper);
    // a friction wedge: elasto-plastic in a plane, its limit following the first element's vertical force
    FrictionElement wedge = damper;
    wedge.name = "wedge";
    wedge.axis = 0;
    wedge.axis2 = 2;
    wedge.force = 0.0;
    wedge.coefficient = 0.3;
    wedge.normal = {ForceSource::kLinear, 0, 2};
    wedge.stiffness = 1e7;
    model.frictions.push_back(wedge);
    model.loads.push_back({"payload", body, Eigen::Vector3d(1.0, 0.2, 1.5), Eigen::Vector3d(0.0, 0.0, -5e3)});
    ExternalForce coupler;
    coupler.name = "front coupler";
    coupler.body = body;
    coupler.point = Eigen::Vector3d(12.0, 0.0, 1.0);
    coupler.x = Curve{{0.0, 1.0}, {0.0, 1e4}, true};
    coupler.y = Curve{{0.0, 1.0}, {0.0, 1e3}, true};
    coupler.z = Curve{{0.0, 1.0}, {0.0, 0.0}, true};
    conditions.external.push_back(coupler);
    const std::vector<int> ws = model.Wheelsets();
    model.bodies[static_cast<std::size_t>(ws[1])].axle_torsion = 6e6;  // twisting axle
    model.bodies[static_cast<std::size_t>(ws[1])].axle_torsion_damping = 100.0;
    model.bodies[static_cast<std::size_t>(ws[2])].axle_torsion = 0.0;  // independent wheels
    conditions.wheel_forms.assign(ws.size(), {WheelForm(), WheelForm()});
    conditions.wheel_forms[0][0] = WheelForm::NewFlat(0.46, 1e-3, 0.5);
    conditions.wheel_forms[3][1] = WheelForm::Harmonic(0.46, 2e-4, 3, 0.0);
    ComputePreloads(&model);
    IrregularityFileData d;
    for (int i = 0; i <= 800; ++i) {
      d.s.push_back(0.25 * i);
      d.vertical_left.push_back(1e-3 * std::sin(0.3 * i));
      d.vertical_right.push_back(1e-3 * std::cos(0.2 * i));
      d.lateral_left.push_back(5e-4 * std::sin(0.1 * i));
      d.lateral_right.push_back(5e-4 * std::sin(0.1 * i));
    }
    SimpleCurve c;
    c.lead_in = 10.0;
    c.cant = 0.1;
    track.geometry = TrackGeometry::FromCurve(c);
    track.irregularities = RailIrregularities(d, 1.0);
    // rails moved by expressions (muparser's bytecode) and by a point list
    track.motion = RailMotion::FromExpressions(
        {"1e-4 * sin(2 * pi * 3 * t) * wheelset", "", "", "(s > 50 && s < 60) ? 1e-3 * sin(pi * (s - 50) / 10) : 0"});
    // and programmed over the file's (TrackStiffness), stiffness and damping
    track.programmed = ProgrammedTrackStiffness::FromExpressions(
        {"4.4e7 * (1 + 0.1 * sin(s))", "", "", "1.8e7", "4e5 + 1e3 * s", "", "1e5", ""});
    for (std::size_t side = 0; side < 2; ++side) {
      track.stiffness.vertical[side] = Curve{{0.0, 200.0}, {4e7, 5e7}, true};
      track.friction.running[side] = Curve{{0.0, 200.0}, {0.3, 0.2}, true};
      track.friction.side[side] = Curve{{0.0, 200.0}, {0.3, 0.1}, true};
    }
    track.start = 40.0;  // in the entry transition
  }
};

// The heap allocations of 100 right-hand sides and one Jacobian of v,
// front wheelset 10 mm off centre.
int AllocationsOfRhsAndJacobian(const VehicleDynamics& v) {
  std::vector<double> x = v.InitialState(), xdot(x.size());
  x[StateLayout::Index(3, Coordinate::kY, true)] = 0.01;
  const std::size_t n = x.size();
  std::vector<double> inc(n, 1e-7), jac(n * n), work(3 * n);
  const NoHeap guard;
  for (int i = 0; i < 100; ++i) v.Rhs(0.01 * i, x.data(), xdot.data());
  v.Jacobian(0.5, x.data(), xdot.data(), inc.data(), jac.data(), work.data());
  return static_cast<int>(guard.allocations());
}

TEST(NoAllocation, RightHandSideAndJacobianOfEveryElementAndCreepModel) {
  for (CreepModel m : {CreepModel::kLinearKalker, CreepModel::kFastsim, CreepModel::kPolach, CreepModel::kMueller,
                       CreepModel::kMinov}) {
    const Everything e(m);
    const VehicleDynamics v(e.model, e.conditions, Table(), e.track);
    ASSERT_GT(e.model.InternalStates(), 2);  // the series damper and the twist are in the state
    EXPECT_EQ(AllocationsOfRhsAndJacobian(v), 0) << "creep model " << static_cast<int>(m);
  }
}

TEST(NoAllocation, RightHandSideAndJacobiansOfATrain) {
  // two Vehicle 1 coaches joined by buffers and a tightened draw gear with
  // friction: the couplings in the right-hand side, the plain Jacobian and
  // the per-vehicle one (its column groups made before), and each coach's
  // rows and block alone
  Scenario s;
  s.train = {{"a", VehicleKind::kManchesterVehicle1, {}, {}, 0.0, {}, {}},
             {"b", VehicleKind::kManchesterVehicle1, {}, {}, 26.0, {}, {}}};
  CouplingInput c;
  c.front = "a";
  c.rear = "b";
  c.name = "a-b";
  c.front_point = Eigen::Vector3d(-12.0, 0.0, 1.0);
  c.rear_point = Eigen::Vector3d(12.0, 0.0, 1.0);
  c.buffer = {{0.0, 0.0}, {0.1, 2e5}};
  c.draw = {{0.0, 0.0}, {0.06, 1.8e5}};
  c.preload = 3e4;
  c.friction = 0.2;
  s.couplings = {c};
  const VehicleModel train = ComposeTrain(s, TrainVehicles(s));
  const VehicleDynamics v(train, RunConditions::AtSpeed(30.0, ContactSettings{}), Table());
  std::vector<double> x = v.InitialState(), xdot(x.size());
  x[StateLayout::Index(7, Coordinate::kX, true)] = 0.3;  // the rear coach closing
  const std::size_t n = x.size();
  std::vector<double> inc(n, 1e-7), jac(n * n), work(3 * n);
  const VehicleDynamics::ColumnGroups groups = v.VehicleColumnGroups();
  const NoHeap guard;
  for (int i = 0; i < 100; ++i) v.Rhs(0.01 * i, x.data(), xdot.data());
  v.Jacobian(0.5, x.data(), xdot.data(), inc.data(), jac.data(), work.data());
  v.VehicleBlockJacobian(groups, 0.5, x.data(), inc.data(), jac.data(), work.data());
  // each coach alone, as the partitioned integration evaluates it
  for (int m = 0; m < 2; ++m) {
    v.MemberRhs(m, 0.5, x.data(), xdot.data());
    v.MemberJacobian(m, groups.rows[static_cast<std::size_t>(m)], 0.5, x.data(), inc.data(), jac.data(), work.data());
  }
  EXPECT_EQ(guard.allocations(), 0);
}

TEST(NoAllocation, RightHandSideAndJacobianWithJointsAndGears) {
  // Vehicle 1 with an axle-hung motor on its first wheelset: a casing on
  // a revolute joint about the axle, its nose on a spring to the bogie, a
  // rotor turning in it and geared to the axle, driven by traction; in a
  // curve (the joints' frame offsets)
  VehicleModel m = ManchesterVehicle1();
  const int w = 3, bogie = 1;
  const Eigen::Vector3d axle = m.bodies[w].position, motor = axle + Eigen::Vector3d(-0.5, 0.0, 0.0);
  BodyDef casing;
  casing.name = "casing";
  casing.mass = 1500.0;
  casing.ixx = casing.iyy = casing.izz = 150.0;
  casing.position = axle + Eigen::Vector3d(-0.3, 0.0, 0.0);
  BodyDef rotor = casing;
  rotor.name = "rotor";
  rotor.mass = 600.0;
  rotor.iyy = 15.0;
  rotor.position = motor;
  rotor.rotor = true;
  m.bodies.push_back(casing);
  m.bodies.push_back(rotor);
  const int c = static_cast<int>(m.bodies.size()) - 2, r = c + 1;
  m.joints.push_back({"axle bearing", JointType::kRevolute, w, c, axle, Eigen::Vector3d::UnitY()});
  m.joints.push_back({"rotor bearing", JointType::kRevolute, c, r, motor, Eigen::Vector3d::UnitY()});
  Gear g;
  g.name = "drive";
  g.body_a = r;
  g.body_b = w;
  g.centre_a = motor;
  g.centre_b = axle;
  g.radius_a = 0.1;
  g.radius_b = 0.4;
  g.stiffness = 2e9;
  g.damping = 2e5;
  m.gears.push_back(g);
  LinearElement nose;
  nose.name = "nose";
  nose.body_a = bogie;
  nose.body_b = c;
  nose.point = axle + Eigen::Vector3d(-0.8, 0.0, 0.0);
  nose.stiffness = Eigen::Vector3d(0.0, 0.0, 5e6);
  m.elements.push_back(nose);
  ComputePreloads(&m);
  RunConditions conditions = RunConditions::AtSpeed(30.0, ContactSettings{});
  conditions.traction.characteristics = {Curve{{0.0, 100.0}, {2e4, 2e4}}};
  conditions.traction.throttle_times = {0.0};
  conditions.traction.throttle_positions = {1};
  conditions.traction.wheelsets = {{r, c}};
  TrackInput track;
  SimpleCurve curve;
  curve.lead_in = 50.0;
  curve.transition = 60.0;
  curve.radius = 600.0;
  curve.cant = 0.1;
  track.geometry = TrackGeometry::FromCurve(curve);
  const VehicleDynamics v(m, conditions, Table(), track);
  std::vector<double> x = v.InitialState(), xdot(x.size());
  x[StateLayout::Index(3, Coordinate::kY, true)] = 0.01;
  x[static_cast<std::size_t>(v.joints().StateOf(0) + 1)] = 0.05;
  const std::size_t n = x.size();
  std::vector<double> inc(n, 1e-7), jac(n * n), work(3 * n);
  ElementStates states;
  v.Elements(0.0, x.data(), &states);
  const NoHeap guard;
  for (int i = 0; i < 100; ++i) v.Rhs(0.05 * i, x.data(), xdot.data());
  v.Jacobian(2.0, x.data(), xdot.data(), inc.data(), jac.data(), work.data());
  v.Elements(2.0, x.data(), &states);
  v.Expand(2.0, x.data(), work.data());
  EXPECT_EQ(guard.allocations(), 0);
}

TEST(NoAllocation, RightHandSideAndJacobianOnTheInertialRail) {
  for (CreepModel m : {CreepModel::kLinearKalker, CreepModel::kFastsim}) {
    const Everything e(m, RailModel::kInertial);
    const VehicleDynamics v(e.model, e.conditions, Table(), e.track);
    ASSERT_EQ(v.StateSize(), e.model.StateSize() + 4 * v.RailStates());
    EXPECT_EQ(AllocationsOfRhsAndJacobian(v), 0) << "creep model " << static_cast<int>(m);
  }
}

TEST(NoAllocation, RightHandSideAndJacobianOnKikPiotrowskisPatches) {
  const Everything e(CreepModel::kFastsim, RailModel::kInertial, NormalModel::kKikPiotrowski);
  const VehicleDynamics v(e.model, e.conditions, testing::S1002On60E1MultipointRuntimeTable(), e.track);
  EXPECT_EQ(AllocationsOfRhsAndJacobian(v), 0);
}

TEST(NoAllocation, IntegratorStepsOfEveryNewtonLayoutAndMethod) {
  const Everything e(CreepModel::kFastsim);
  const VehicleDynamics v(e.model, e.conditions, Table(), e.track);
  for (auto method : {IntegratorOptions::kBdf, IntegratorOptions::kAdams, IntegratorOptions::kExplicit})
    for (auto layout : {IntegratorOptions::kDense, IntegratorOptions::kBanded, IntegratorOptions::kBlockDiagonal}) {
      if (method == IntegratorOptions::kExplicit && layout != IntegratorOptions::kDense) continue;
      IntegratorOptions base;
      base.method = method;
      base.layout = layout;
      base.rtol = 1e-4;
      base.atol = 1e-6;
      const IntegratorOptions o = v.SolverOptions(base, 1e-3);
      std::vector<double> x = v.InitialState();
      Integrator in(
          x.size(), [&](double t, const double* a, double* d) { return v.Rhs(t, a, d); }, o, 0.0, x.data());
      ASSERT_TRUE(in.Advance(0.01, x.data()));  // first steps, set-up of the solver's own workspace
      const NoHeap guard;
      for (int k = 2; k <= 10; ++k) ASSERT_TRUE(in.Advance(0.005 * k + 0.005, x.data()));
      EXPECT_EQ(guard.allocations(), 0) << "method " << method << ", layout " << layout;
      EXPECT_GT(in.Stats().steps, 3);
    }
}

TEST(NoAllocation, LeanWheelsetModel) {
  for (CreepModel m : {CreepModel::kLinearKalker, CreepModel::kFastsim, CreepModel::kPolach}) {
    WheelsetParameters p;
    p.contact.creep_model = m;
    const WheelsetDynamics w(Table(), p);
    std::array<double, WheelsetDynamics::kStates> x = w.InitialState(2e-3), xdot{};
    x[4] = 0.01;
    const NoHeap guard;
    for (int i = 0; i < 100; ++i) w.Rhs(0.0, x.data(), xdot.data());
    EXPECT_EQ(guard.allocations(), 0) << static_cast<int>(m);
  }
}

}  // namespace
}  // namespace flange::runtime
