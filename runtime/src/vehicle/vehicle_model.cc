#include "flange/runtime/vehicle/vehicle_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "flange/formats/text_fields.h"

namespace flange::runtime {

using Vec3 = Eigen::Vector3d;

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

int VehicleModel::InternalStates() const {
  return SeriesDampers() + FrictionSliders() +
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

void ComputePreloads(VehicleModel* m) {
  // unknowns: vertical preload (force on b) of every element with vertical stiffness
  std::vector<int> idx;
  for (int e = 0; e < static_cast<int>(m->elements.size()); ++e)
    if (m->elements[static_cast<std::size_t>(e)].carries_vertically()) idx.push_back(e);
  std::vector<int> carried;
  for (int i = 0; i < static_cast<int>(m->bodies.size()); ++i)
    if (!m->bodies[static_cast<std::size_t>(i)].wheelset) carried.push_back(i);
  const int rows = 3 * static_cast<int>(carried.size()), cols = static_cast<int>(idx.size());
  if (rows == 0 || cols == 0) return;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, cols);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(rows);
  for (int r = 0; r < static_cast<int>(carried.size()); ++r) {
    const int body = carried[static_cast<std::size_t>(r)];
    const BodyDef& b = m->bodies[static_cast<std::size_t>(body)];
    rhs(3 * r) = b.mass * m->gravity;  // vertical: carry the weight
    for (const StaticLoad& l : m->loads) {
      // and the dead loads, with their roll and pitch moments about the CG
      if (l.body != body) continue;
      const Vec3 arm = l.point - b.position;
      rhs(3 * r) -= l.force.z();
      rhs(3 * r + 1) -= arm.y() * l.force.z();
      rhs(3 * r + 2) += arm.x() * l.force.z();
    }
    for (int c = 0; c < cols; ++c) {
      const LinearElement& e = m->elements[static_cast<std::size_t>(idx[static_cast<std::size_t>(c)])];
      double sign = 0.0;
      if (e.body_b == body) sign = 1.0;
      if (e.body_a == body) sign = -1.0;
      if (sign == 0.0) continue;
      const Vec3 arm = e.point - b.position;
      A(3 * r, c) = sign;                 // F_z
      A(3 * r + 1, c) = sign * arm.y();   // M_x = y F_z
      A(3 * r + 2, c) = -sign * arm.x();  // M_y = -x F_z
    }
  }
  const Eigen::VectorXd p = A.completeOrthogonalDecomposition().solve(rhs);
  for (int c = 0; c < cols; ++c)
    m->elements[static_cast<std::size_t>(idx[static_cast<std::size_t>(c)])].preload.z() = p(c);
}

}  // namespace flange::runtime
