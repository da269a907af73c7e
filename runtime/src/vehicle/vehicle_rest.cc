// VehicleDynamics at rest: each wheel's static load and the state a run
// starts from, every wheelset on its rails (§1.4.2.2.4).
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "flange/runtime/vehicle/vehicle.h"

namespace flange::runtime {

using C = Coordinate;

double VehicleDynamics::StaticWheelLoad(int w) const {
  double load = model_.bodies[static_cast<std::size_t>(w)].mass * model_.gravity;
  for (const LinearElement& e : model_.elements)
    if (e.body_a == w) load += e.preload.z();
  for (const StaticLoad& l : model_.loads)
    if (l.body == w) load -= l.force.z();
  // and the bodies hung on it by joints, with what presses on them from outside
  for (int c = 0; c < static_cast<int>(model_.bodies.size()); ++c) {
    if (c == w || joints_.Root(c) != w) continue;
    load += model_.bodies[static_cast<std::size_t>(c)].mass * model_.gravity;
    for (const LinearElement& e : model_.elements) {
      const bool a_in = e.body_a >= 0 && joints_.Root(e.body_a) == w, b_in = joints_.Root(e.body_b) == w;
      if (e.body_a == c && !b_in) load += e.preload.z();
      if (e.body_b == c && !a_in) load -= e.preload.z();
    }
    for (const StaticLoad& l : model_.loads)
      if (l.body == c) load -= l.force.z();
  }
  return 0.5 * load;
}

std::vector<double> VehicleDynamics::InitialState() const {
  std::vector<double> x(static_cast<std::size_t>(StateSize()), 0.0);
  for (std::size_t k = 0; k < wheelsets_.size(); ++k) {
    const int w = wheelsets_[k];
    const WheelRailContact& contact = contacts_[k];
    const double load = 2.0 * StaticWheelLoad(w);
    // on the rails as the irregularities place them under the wheelset
    const RailOffsets r = Rails(0.0, Station(0.0, w), static_cast<int>(k));
    const BodyView<double> q = StateLayout::Body(x.data(), static_cast<std::size_t>(w));
    double &y = q.at(C::kY), &z = q.at(C::kZ), &roll = q.at(C::kRoll);
    y = 0.5 * (r.y[0] + r.y[1]);
    // each wheel over its own rail (a gauge widening shifts both outward),
    // its centre at its table's r0 over them
    contact.RestPosition(0.5 * load, {y - r.y[0], y - r.y[1]}, &z, &roll);
    z -= centre_above_[k];
    // on its rails' irregularities and on its wheels' lift (out-of-roundness)
    std::array<double, 2> lift{};
    if (const int f = form_of_[static_cast<std::size_t>(w)]; f >= 0)
      for (std::size_t side = 0; side < 2; ++side)
        lift[side] =
            conditions_.wheel_forms[static_cast<std::size_t>(f)][side].Lift(conditions_.frame.At(0.0).s / contact.r0());
    z += 0.5 * (r.z[0] + r.z[1] + lift[0] + lift[1]);
    roll += (r.z[0] + lift[0] - r.z[1] - lift[1]) / (2.0 * contact.half_running());
  }
  // the suspended bodies sink with the wheelsets' mean compression of the
  // rails, so their springs start at the preloads that carry them (exact
  // for a symmetric vehicle on level rails)
  double sink = 0.0;
  for (std::size_t k = 0; k < wheelsets_.size(); ++k) {
    double rest_z = 0.0, rest_roll = 0.0;
    contacts_[k].RestPosition(StaticWheelLoad(wheelsets_[k]), 0.0, &rest_z, &rest_roll);
    sink += (rest_z - centre_above_[k]) / static_cast<double>(wheelsets_.size());
  }
  for (std::size_t i = 0; i < model_.bodies.size(); ++i)
    if (!model_.bodies[i].wheelset) x[StateLayout::Index(i, Coordinate::kZ)] = sink;
  // the inertial rail bodies pressed down by their static wheel loads (Q / c_z)
  PlaceRailBodies(0.0, x.data());
  return x;
}

void VehicleDynamics::SettleJoints(double t, double* x, const std::vector<int>& given) const {
  // the unknowns: each joint coordinate; its condition: no acceleration, a
  // driven rotor's instead no acceleration of its first mesh's approach
  // (the rotor turning with the wheel it drives)
  enum class Kind { kJoint, kSpin, kAlong };
  struct Unknown {
    int state = 0, body = 0;  // the joint's child, the wheelset or the body moved along x
    Kind kind = Kind::kJoint;
    const Gear* gear = nullptr;
  };
  std::vector<Unknown> u;
  for (std::size_t k = 0; k < model_.joints.size(); ++k) {
    const int q = joints_.StateOf(k);
    if (q < 0 || std::find(given.begin(), given.end(), q) != given.end()) continue;
    const int child = model_.joints[k].child;
    Unknown one{q, child, Kind::kJoint, nullptr};
    if (model_.bodies[static_cast<std::size_t>(child)].rotor)
      for (const Gear& g : model_.gears)
        if (one.gear == nullptr && (g.body_a == child || g.body_b == child)) one.gear = &g;
    u.push_back(one);
  }
  if (u.empty()) return;
  // and each wheelset a mesh or a drive turns: its spin rate, rolling with
  // its creepage already at the start's traction (no spin acceleration
  // beyond its own along the track)
  std::vector<int> spun;
  for (const Gear& g : model_.gears)
    for (int i : {g.body_a, g.body_b})
      if (i >= 0 && model_.bodies[static_cast<std::size_t>(i)].wheelset) spun.push_back(i);
  for (const WheelsetFrame& wf : conditions_.traction.wheelsets)
    if (model_.bodies[static_cast<std::size_t>(wf.wheelset)].wheelset) spun.push_back(wf.wheelset);
  std::sort(spun.begin(), spun.end());
  spun.erase(std::unique(spun.begin(), spun.end()), spun.end());
  for (int w : spun)
    u.push_back({static_cast<int>(StateLayout::Index(static_cast<std::size_t>(w), Coordinate::kPitch, true)), w,
                 Kind::kSpin, nullptr});
  // and, for one vehicle, each free body's x but the controlled body's:
  // the suspension along the track preloaded so that every body starts
  // accelerating as that one (a grade's pull on each body, the drives'
  // efforts passed on from the wheels and pinions), not ringing along x
  // (and then every wheelset's spin rate as above, rolling at the
  // creepage its load along x needs: the table's r0 is not quite its
  // rolling radius where it stands)
  const int ref = conditions_.controller.body;
  const std::size_t own = u.size();
  if (model_.couplings.empty() && !held_[static_cast<std::size_t>(ref)][0]) {
    for (int i = 0; i < static_cast<int>(model_.bodies.size()); ++i)
      if (i != ref && !joints_.Jointed(i) && !held_[static_cast<std::size_t>(i)][0])
        u.push_back(
            {static_cast<int>(StateLayout::Index(static_cast<std::size_t>(i), Coordinate::kX)), i, Kind::kAlong});
    for (int w : wheelsets_)
      if (!std::binary_search(spun.begin(), spun.end(), w) && !held_[static_cast<std::size_t>(w)][4])
        u.push_back({static_cast<int>(StateLayout::Index(static_cast<std::size_t>(w), Coordinate::kPitch, true)), w,
                     Kind::kSpin});
  }
  const auto lever = [&](const Gear& g, int side) {
    const int i = side == 0 ? g.body_a : g.body_b;
    if (i < 0) return 0.0;  // a rack, still in the track
    return g.Lever(model_.bodies[static_cast<std::size_t>(i)].position) * (side == 0 ? 1.0 : -1.0);
  };
  std::vector<double> xdot(static_cast<std::size_t>(StateSize()));
  const auto rate = [&](int i, Coordinate c) { return xdot[StateLayout::Index(static_cast<std::size_t>(i), c, true)]; };
  const auto residual = [&](const std::vector<Unknown>& us, double* state) {
    // a driven rotor's rate meshing with the body it drives (no approach rate)
    for (const Unknown& one : us) {
      if (one.gear == nullptr) continue;
      const int self = one.gear->body_a == one.body ? 0 : 1;
      const int other = self == 0 ? one.gear->body_b : one.gear->body_a;
      state[one.state + 1] =
          other < 0 ? 0.0
                    : -lever(*one.gear, 1 - self) *
                          state[StateLayout::Index(static_cast<std::size_t>(other), Coordinate::kPitch, true)] /
                          lever(*one.gear, self);
    }
    Rhs(t, state, xdot.data());
    Eigen::VectorXd r(static_cast<Eigen::Index>(us.size()));
    for (Eigen::Index k = 0; k < r.size(); ++k) {
      const Unknown& one = us[static_cast<std::size_t>(k)];
      if (one.kind == Kind::kSpin) {
        // a wheelset's spin rate: its spin accelerating as its speed along the track
        r(k) = xdot[static_cast<std::size_t>(one.state)] - rate(one.body, Coordinate::kX) / ContactOf(one.body).r0();
      } else if (one.kind == Kind::kAlong) {
        r(k) = rate(one.body, Coordinate::kX) - rate(ref, Coordinate::kX);
      } else if (one.gear == nullptr) {
        r(k) = xdot[static_cast<std::size_t>(one.state + 1)];
      } else {
        r(k) = 0.0;
        for (int side = 0; side < 2; ++side)
          if (const int i = side == 0 ? one.gear->body_a : one.gear->body_b; i >= 0)
            r(k) += lever(*one.gear, side) * rate(i, Coordinate::kPitch);
      }
    }
    return r;
  };
  // Newton on the unknowns (difference-quotient Jacobian); false when it
  // does not converge
  const auto solve = [&](const std::vector<Unknown>& us) {
    // a driven rotor's teeth first put against the flank its torque presses them to
    const Eigen::VectorXd r0 = residual(us, x);
    for (std::size_t k = 0; k < us.size(); ++k)
      if (const Gear* g = us[k].gear; g != nullptr && r0(static_cast<Eigen::Index>(k)) != 0.0) {
        const double l = lever(*g, g->body_a == us[k].body ? 0 : 1);
        x[us[k].state] += (r0(static_cast<Eigen::Index>(k)) > 0.0 ? 1.0 : -1.0) * 0.5 * g->backlash * (1.0 + 1e-6) / l;
      }
    const Eigen::Index n = static_cast<Eigen::Index>(us.size());
    for (int iteration = 0; iteration < 30; ++iteration) {
      const Eigen::VectorXd r = residual(us, x);
      Eigen::MatrixXd jac(n, n);
      for (Eigen::Index j = 0; j < n; ++j) {
        double& q = x[us[static_cast<std::size_t>(j)].state];
        const double keep = q, h = 1e-8;
        q = keep + h;
        jac.col(j) = (residual(us, x) - r) / h;
        q = keep;
      }
      const Eigen::VectorXd step = jac.colPivHouseholderQr().solve(-r);
      if (!step.allFinite()) return false;
      for (Eigen::Index k = 0; k < n; ++k) x[us[static_cast<std::size_t>(k)].state] += step(k);
      if (step.cwiseAbs().maxCoeff() < 1e-12) return true;
    }
    return false;
  };
  const std::vector<double> before(x, x + StateSize());
  bool kept = solve(u);
  // the suspension's preload along x within a few centimetres, else the
  // start without it (a body nothing holds along x)
  for (std::size_t k = own; k < u.size() && kept; ++k)
    kept = u[k].kind != Kind::kAlong || std::abs(x[u[k].state] - before[static_cast<std::size_t>(u[k].state)]) <= 0.05;
  if (!kept && u.size() > own) {
    std::copy(before.begin(), before.end(), x);
    u.resize(own);
    solve(u);
  }
}

}  // namespace flange::runtime
