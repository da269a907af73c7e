#include "flange/runtime/vehicle/vehicle_model.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "flange/formats/text_fields.h"

namespace flange::runtime {

using Vec3 = Eigen::Vector3d;

namespace {
// why the joints do not make a forest of trees hung on free bodies ("" when they do)
std::string JointProblem(const VehicleModel& m) {
  const int n = static_cast<int>(m.bodies.size());
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  for (const Joint& j : m.joints) {
    const std::string where = "joint '" + j.name + "'";
    if (j.parent < 0 || j.parent >= n || j.child < 0 || j.child >= n || j.parent == j.child)
      return where + " joins unknown bodies";
    if (m.bodies[static_cast<std::size_t>(j.child)].wheelset)
      return where + ": its child is a wheelset; hang the other body on the wheelset instead";
    if (parent[static_cast<std::size_t>(j.child)] >= 0)
      return where + ": body '" + m.bodies[static_cast<std::size_t>(j.child)].name + "' already hangs on a joint";
    if (!j.point.allFinite() || (j.type != JointType::kFixed && !(std::abs(j.axis.norm() - 1.0) < 1e-9)))
      return where + ": its point must be finite and its axis a unit vector";
    parent[static_cast<std::size_t>(j.child)] = j.parent;
    const BodyDef& b = m.bodies[static_cast<std::size_t>(j.child)];
    if (b.rotor && (j.type != JointType::kRevolute || !(std::abs(std::abs(j.axis.y()) - 1.0) < 1e-9) ||
                    !((b.position - j.point).cross(j.axis).norm() < 1e-6)))
      return where + ": rotor '" + b.name + "' must turn on a revolute joint about y through its centre of gravity";
  }
  for (int i = 0; i < n; ++i)
    if (m.bodies[static_cast<std::size_t>(i)].rotor && parent[static_cast<std::size_t>(i)] < 0)
      return "rotor '" + m.bodies[static_cast<std::size_t>(i)].name + "' must hang on a revolute joint";
  for (int i = 0; i < n; ++i) {
    int steps = 0;
    for (int b = i; parent[static_cast<std::size_t>(b)] >= 0; b = parent[static_cast<std::size_t>(b)])
      if (++steps > n)
        return "the joints close a loop through body '" + m.bodies[static_cast<std::size_t>(i)].name + "'";
  }
  return "";
}
}  // namespace

bool VehicleModel::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (bodies.empty()) return fail("vehicle has no bodies");
  const int n = static_cast<int>(bodies.size());
  for (const BodyDef& b : bodies)
    if (!(b.mass > 0.0 && b.ixx > 0.0 && b.iyy > 0.0 && b.izz > 0.0))
      return fail("body '" + b.name + "': mass and inertias must be positive");
  for (const LinearElement& e : elements) {
    if (e.body_a < -1 || e.body_a >= n || e.body_b < 0 || e.body_b >= n || e.body_a == e.body_b)
      return fail("element '" + e.name + "' joins unknown bodies");
    if (e.coupled && ((e.stiffness.array() != 0.0).any() || (e.damping.array() != 0.0).any() ||
                      (e.rotational.array() != 0.0).any() || (e.rotational_damping.array() != 0.0).any()))
      return fail("element '" + e.name + "': give its stiffness and damping matrices or the diagonal terms, not both");
    if (!e.stiffness_matrix.allFinite() || !e.damping_matrix.allFinite() || !e.rotational_damping.allFinite() ||
        (e.rotational_damping.array() < 0.0).any())
      return fail("element '" + e.name + "': its matrices must be finite and its rotational damping >= 0");
    for (std::size_t j = 0; j < e.characteristic.size(); ++j) {
      const Curve& c = e.characteristic[j];
      if (c.empty()) continue;
      std::string why;
      if (!c.IsValid(&why)) return fail("element '" + e.name + "': characteristic " + std::to_string(j) + ": " + why);
      double scale = 0.0;
      for (double y : c.y) scale = std::max(scale, std::abs(y));
      if (std::abs(c.At(0.0)) > 1e-9 * std::max(scale, 1.0))
        return fail("element '" + e.name + "': its characteristic " + std::to_string(j) +
                    " must pass through 0 at 0 (the preload carries the static force)");
    }
  }
  for (const BumpStop& s : stops)
    if (s.body_a < -1 || s.body_a >= n || s.body_b < 0 || s.body_b >= n || s.axis < 0 || s.axis > 2 ||
        s.displacement.size() != s.force.size())
      return fail("bump stop '" + s.name + "' is malformed");
  std::string why;
  for (const BipolarElement& e : bipolars) {
    if (e.body_a < -1 || e.body_a >= n || e.body_b < 0 || e.body_b >= n || e.body_a == e.body_b)
      return fail("bipolar element '" + e.name + "' joins unknown bodies");
    if (!((e.point_b - e.point_a).norm() > 1e-6)) return fail("bipolar element '" + e.name + "': its points coincide");
    if (!e.force_of_extension.IsValid(&why) || !e.force_of_rate.IsValid(&why))
      return fail("bipolar element '" + e.name + "': " + why);
    if (e.series_stiffness < 0.0 || (e.series() && !e.force_of_rate.Increasing()))
      return fail("bipolar element '" + e.name +
                  "': a series stiffness needs a damper whose force rises with the rate");
  }
  for (const StaticLoad& l : loads)
    if (l.body < 0 || l.body >= n || !l.force.allFinite()) return fail("load '" + l.name + "' is malformed");
  for (const FrictionElement& f : frictions) {
    if (f.body_a < -1 || f.body_a >= n || f.body_b < 0 || f.body_b >= n || f.body_a == f.body_b || f.axis < 0 ||
        f.axis > 2 || f.axis2 < -1 || f.axis2 > 2 || f.axis2 == f.axis || !(f.force >= 0.0) || !(f.velocity > 0.0) ||
        !(f.coefficient >= 0.0) || !(f.stiffness >= 0.0) || !std::isfinite(f.stiffness))
      return fail("friction element '" + f.name +
                  "' is malformed (force, coefficient, stiffness >= 0, velocity > 0, known bodies, distinct axes)");
    const ForceSource& s = f.normal;
    const std::size_t count = s.kind == ForceSource::kLinear ? elements.size()
                              : s.kind == ForceSource::kStop ? stops.size()
                                                             : bipolars.size();
    if (s.kind != ForceSource::kNone &&
        (s.index < 0 || static_cast<std::size_t>(s.index) >= count || s.axis < 0 || s.axis > 2 ||
         (s.kind == ForceSource::kBipolar && bipolars[static_cast<std::size_t>(s.index)].series())))
      return fail("friction element '" + f.name +
                  "': its normal force is no linear element, bump stop or bipolar element without a series damper");
  }
  for (const Coupling& c : couplings) {
    if (c.body_a >= n || c.body_b >= n) return fail("coupling '" + c.name + "' joins unknown bodies");
    if (const std::string p = c.Problem(); !p.empty()) return fail("coupling '" + c.name + "': " + p);
  }
  if (const std::string j = JointProblem(*this); !j.empty()) return fail(j);
  for (const Gear& g : gears) {
    if (g.body_a < 0 || g.body_a >= n || g.body_b < (g.rack ? -1 : 0) || g.body_b >= n)
      return fail("gear '" + g.name + "' joins unknown bodies");
    for (int i : {g.body_a, g.body_b})
      if (i >= 0 && !bodies[static_cast<std::size_t>(i)].spins())
        return fail("gear '" + g.name + "': its pinion and its wheel must each be a rotor or a wheelset");
    if (const std::string p = g.Problem(); !p.empty()) return fail("gear '" + g.name + "': " + p);
  }
  if (Wheelsets().empty()) return fail("vehicle has no wheelset");
  return true;
}

std::string MassPropertiesOutsideRange(double mass, double ixx, double iyy, double izz, int* which) {
  if (mass < kMinBodyMass || mass > kMaxBodyMass) {
    *which = 0;
    return "mass = " + FormatNumber(mass) + " kg is outside the physical range [" + FormatNumber(kMinBodyMass) + ", " +
           FormatNumber(kMaxBodyMass) + "] kg";
  }
  const double inertia[3] = {ixx, iyy, izz};
  for (int k = 0; k < 3; ++k)
    if (const double i = inertia[k]; i < kMinBodyInertia || i > kMaxBodyInertia) {
      *which = k + 1;
      return "inertia " + FormatNumber(i) + " kg m^2 is outside the physical range [" + FormatNumber(kMinBodyInertia) +
             ", " + FormatNumber(kMaxBodyInertia) + "] kg m^2";
    }
  return "";
}

std::string TableMismatch(const VehicleModel& model, const ContactTable& table) {
  const ContactTableData& d = table.data();
  const char* side_name[2] = {"left", "right"};
  for (std::size_t side = 0; side < 2; ++side) {
    const std::string wheel = d.side[side].wheel.name, rail = d.side[side].rail.name;
    if (!model.wheel_profile.empty() && ToLower(model.wheel_profile) != ToLower(wheel))
      return std::string("the table's ") + side_name[side] + " wheel profile is '" + wheel + "' but vehicle '" +
             model.name + "' runs on '" + model.wheel_profile + "'";
    if (!model.rail_profile.empty() && ToLower(model.rail_profile) != ToLower(rail))
      return std::string("the table's ") + side_name[side] + " rail profile is '" + rail + "' but vehicle '" +
             model.name + "' runs on '" + model.rail_profile + "'";
  }
  for (const BodyDef& b : model.bodies)
    if (b.wheelset && std::abs(b.position.z() - d.r0_m) > 1e-3) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "wheelset '%s' has its centre at z = %.4f m but the table's wheels have r0 = %.4f m",
                    b.name.c_str(), b.position.z(), d.r0_m);
      return buf;
    }
  return "";
}

int VehicleModel::SeriesDampers() const {
  return static_cast<int>(
      std::count_if(bipolars.begin(), bipolars.end(), [](const BipolarElement& e) { return e.series(); }));
}

int VehicleModel::FrictionSliders() const {
  int n = 0;
  for (const FrictionElement& f : frictions)
    if (f.elastic()) n += f.Axes();
  return n;
}

int VehicleModel::JointCoordinates() const {
  int n = 0;
  for (const Joint& j : joints) n += j.Coordinates();
  return n;
}

int VehicleModel::JointOf(int i) const {
  for (std::size_t k = 0; k < joints.size(); ++k)
    if (joints[k].child == i) return static_cast<int>(k);
  return -1;
}

const char* JointTypeName(JointType t) {
  return t == JointType::kRevolute ? "revolute" : t == JointType::kPrismatic ? "prismatic" : "fixed";
}

int VehicleModel::InternalStates() const {
  return SeriesDampers() + FrictionSliders() + 2 * JointCoordinates() +
         2 * static_cast<int>(
                 std::count_if(bodies.begin(), bodies.end(), [](const BodyDef& b) { return b.twisting(); }));
}

std::vector<int> VehicleModel::Wheelsets() const {
  std::vector<int> w;
  for (int i = 0; i < static_cast<int>(bodies.size()); ++i)
    if (bodies[static_cast<std::size_t>(i)].wheelset) w.push_back(i);
  return w;
}

const TrainMember* MemberOf(const VehicleModel& m, int i) {
  for (const TrainMember& t : m.members)
    if (i >= t.first_body && i < t.first_body + t.bodies) return &t;
  return nullptr;
}

int RootOf(const VehicleModel& m, int i) {
  for (int j = m.JointOf(i); j >= 0; j = m.JointOf(i)) i = m.joints[static_cast<std::size_t>(j)].parent;
  return i;
}

void ComputePreloads(VehicleModel* m) {
  // unknowns: vertical preload (force on b) of every element with vertical stiffness
  std::vector<int> idx;
  for (int e = 0; e < static_cast<int>(m->elements.size()); ++e)
    if (m->elements[static_cast<std::size_t>(e)].carries_vertically()) idx.push_back(e);
  // equations: each free body that is no wheelset carries the weights and
  // loads of its tree (itself and what hangs on it by joints) and their
  // roll and pitch moments; each joint coordinate's static force vanishes
  // (the moment about a revolute joint's axis, the force along a prismatic
  // joint's) for the part of the tree that hangs on it
  struct Row {
    int root = -1;   // a free body's three rows
    int joint = -1;  // or a joint's one
  };
  std::vector<Row> groups;
  for (int i = 0; i < static_cast<int>(m->bodies.size()); ++i)
    if (!m->bodies[static_cast<std::size_t>(i)].wheelset && m->JointOf(i) < 0) groups.push_back({i, -1});
  for (int j = 0; j < static_cast<int>(m->joints.size()); ++j)
    if (m->joints[static_cast<std::size_t>(j)].Coordinates() > 0) groups.push_back({-1, j});
  int rows = 0;
  for (const Row& g : groups) rows += g.root >= 0 ? 3 : 1;
  const int cols = static_cast<int>(idx.size());
  if (rows == 0 || cols == 0) return;
  // whether body b belongs to the part a row group carries
  const auto carried_by = [&](const Row& g, int b) {
    if (g.root >= 0) return RootOf(*m, b) == g.root;
    const int child = m->joints[static_cast<std::size_t>(g.joint)].child;
    for (int k = b;; k = m->joints[static_cast<std::size_t>(m->JointOf(k))].parent) {
      if (k == child) return true;
      if (m->JointOf(k) < 0) return false;
    }
  };
  // a vertical force fz at point p into the group's rows out[0..] (a
  // column of A or rhs from the group's first row)
  const auto add = [&](const Row& g, const Vec3& p, double fz, double* out) {
    if (g.root >= 0) {
      const Vec3 arm = p - m->bodies[static_cast<std::size_t>(g.root)].position;
      out[0] += fz;            // F_z
      out[1] += arm.y() * fz;  // M_x = y F_z
      out[2] -= arm.x() * fz;  // M_y = -x F_z
    } else {
      const Joint& j = m->joints[static_cast<std::size_t>(g.joint)];
      const Vec3 f(0.0, 0.0, fz);
      out[0] += j.type == JointType::kPrismatic ? j.axis.dot(f) : j.axis.dot((p - j.point).cross(f));
    }
  };
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, cols);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(rows);
  int row = 0;
  for (const Row& g : groups) {
    for (int body = 0; body < static_cast<int>(m->bodies.size()); ++body) {
      if (!carried_by(g, body)) continue;
      const BodyDef& b = m->bodies[static_cast<std::size_t>(body)];
      add(g, b.position, b.mass * m->gravity, &rhs(row));  // carry the weight
      for (const StaticLoad& l : m->loads)                 // and the dead loads
        if (l.body == body) add(g, l.point, -l.force.z(), &rhs(row));
    }
    for (int c = 0; c < cols; ++c) {
      const LinearElement& e = m->elements[static_cast<std::size_t>(idx[static_cast<std::size_t>(c)])];
      const bool on_b = e.body_b >= 0 && carried_by(g, e.body_b), on_a = e.body_a >= 0 && carried_by(g, e.body_a);
      if (on_a == on_b) continue;  // inside the part (or outside it): no net force on it
      add(g, e.point, on_b ? 1.0 : -1.0, &A(row, c));
    }
    row += g.root >= 0 ? 3 : 1;
  }
  const Eigen::VectorXd p = A.completeOrthogonalDecomposition().solve(rhs);
  for (int c = 0; c < cols; ++c)
    m->elements[static_cast<std::size_t>(idx[static_cast<std::size_t>(c)])].preload.z() = p(c);
}

std::vector<double> NominalSpins(const VehicleModel& m, std::vector<double> spin) {
  // a's spin s_a and b's s_b leave the mesh still when l_a s_a = l_b s_b,
  // l the lever (y x arm) . line of each body's spin at the pitch point
  std::vector<bool> known(m.bodies.size(), false);
  for (std::size_t i = 0; i < m.bodies.size(); ++i) known[i] = m.bodies[i].wheelset;
  for (bool grew = true; grew;) {
    grew = false;
    for (const Gear& g : m.gears) {
      const std::size_t a = static_cast<std::size_t>(g.body_a);
      const double la = g.Lever(m.bodies[a].position);
      if (g.rack) {
        // the rack passes the frame at -v along x: a's spin per metre s_a
        // with l_a s_a = -x . line leaves the mesh still
        const double track = -Eigen::Vector3d::UnitX().dot(g.Line());
        if (known[a] && !(std::abs(la * spin[a] - track) <= 1e-9 * std::abs(track)))
          throw std::invalid_argument("rack '" + g.name +
                                      "': its pinion's nominal speed (from the wheelsets' rolling radii "
                                      "through its gears) does not roll on the rack");
        if (!known[a]) spin[a] = track / la, known[a] = grew = true;
        continue;
      }
      const std::size_t b = static_cast<std::size_t>(g.body_b);
      const double lb = g.Lever(m.bodies[b].position);
      if (known[a] && known[b]) {
        if (!(std::abs(la * spin[a] - lb * spin[b]) <= 1e-9 * (std::abs(la * spin[a]) + std::abs(lb * spin[b]))))
          throw std::invalid_argument("gear '" + g.name +
                                      "': its pinion's and its wheel's nominal speeds (from the "
                                      "wheelsets' rolling radii) do not mesh");
      } else if (known[a] || known[b]) {
        const std::size_t to = known[a] ? b : a;
        spin[to] = known[a] ? la * spin[a] / lb : lb * spin[b] / la;
        known[to] = grew = true;
      }
    }
  }
  return spin;
}

}  // namespace flange::runtime
