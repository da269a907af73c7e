#include "flange/runtime/wheel_rail_contact.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flange/runtime/hertz.h"

namespace flange::runtime {

using Vec3 = Eigen::Vector3d;

WheelRailContact::WheelRailContact(const ContactTable& table, const ContactSettings& s) : table_(table), s_(s) {
  if (!(s.rail_vertical_stiffness > 0.0)) throw std::invalid_argument("rail vertical stiffness must be positive");
  std::string why;
  if (!s.friction.IsValid(&why)) throw std::invalid_argument(why);
  half_running_ = 0.5 * table.data().running_circles_m;
  r0_ = table.data().r0_m;
}

void WheelRailContact::Contacts(const WheelsetMotion& m, WheelsetContacts* out) const {
  const double vref = std::max(std::abs(m.vx), s_.creep_speed_min);
  // spin about the axle a = (-sin(yaw) cos(roll), cos(yaw) cos(roll), sin(roll)) plus roll and yaw rates
  const Vec3 axle(-std::sin(m.yaw) * std::cos(m.roll), std::cos(m.yaw) * std::cos(m.roll), std::sin(m.roll));
  const Vec3 w = m.omega * axle + Vec3(m.roll_rate, 0.0, m.yaw_rate);  // relative to the track frame
  // the frame turns about its origin on the centre line at rail level
  const Vec3 frame(m.frame_roll_rate, 0.0, m.frame_yaw_rate);
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;  // left wheel at +Y
    const ContactTableSide& ts = table_.data().side[static_cast<std::size_t>(side)];
    // the wheel over its rail (nearest.h): the left wheel nears its rail with +y
    // relative to the rail, which an irregularity shifts without tilting it
    const std::size_t si = static_cast<std::size_t>(side);
    const double dy = ts.scr_scw_m - sign * (m.y - m.rail_y[si]);
    const double dalpha = -sign * m.roll;
    const double height = m.z + sign * half_running_ * std::sin(m.roll) - m.rail_z[si];
    const double height_rate = m.vz + sign * half_running_ * std::cos(m.roll) * m.roll_rate - m.rail_vz[si];
    const ContactLookup look = table_.Lookup(static_cast<WheelSide>(side), dy, dalpha);
    for (int k = 0; k < 2; ++k) {
      const ContactCandidate& c = k == 0 ? look.tread : look.flange;
      ContactResult& r = (*out)[static_cast<std::size_t>(side)][static_cast<std::size_t>(k)];
      r = ContactResult{};
      if (!c.valid) continue;
      const double pen = c[kWheelHeight] - height;
      const double beta = c[kAngle];
      const double cb = std::cos(beta), sb = std::sin(beta);
      // vertical rail force from its compression, carried along the contact normal
      const double rz = s_.rail_vertical_stiffness * pen - s_.rail_vertical_damping * height_rate;
      if (pen <= 0.0 || rz <= 0.0) continue;
      r.active = true;
      r.penetration = pen;
      r.angle = beta;
      r.normal = rz / cb;
      const Vec3 n(0.0, -sign * sb, cb), t1(1.0, 0.0, 0.0), t2(0.0, cb, sign * sb);
      const double radius = c[kRollingRadius];
      // contact point under the wheel's station e on the axle, turned by yaw and roll
      const double e = sign * (half_running_ - c[kYWheel]);
      const Vec3 arm(-e * std::sin(m.yaw), e * std::cos(m.yaw) * std::cos(m.roll), e * std::sin(m.roll) - radius);
      r.arm_x = arm.x();
      r.arm_y = arm.y();
      r.arm_z = arm.z();
      // slip velocity: the wheel's material point against the rail's. The
      // frame's turning carries the point at rho from the frame origin; its
      // vertical part (the outer rail rising along a cant ramp) is along the
      // rail and leaves the slip unchanged
      const Vec3 rho(arm.x(), m.y + arm.y(), r0_ + m.z + arm.z());
      Vec3 carried = frame.cross(rho);
      carried.z() = 0.0;
      const Vec3 vc = Vec3(m.vx, m.vy - m.rail_vy[si], m.vz - m.rail_vz[si]) + w.cross(arm) + carried;
      r.xi = vc.dot(t1) / vref;
      r.eta = vc.dot(t2) / vref;
      r.spin = (w + frame).dot(n) / vref;
      // Hertz patch from the tabulated curvatures (flat or concave sums clamped)
      const double a_curv = 0.5 * std::max(c[kCurvatureRolling], 1e-6);
      const double b_curv = 0.5 * std::max(c[kCurvatureWheel] + c[kCurvatureRail], 0.02 * a_curv);
      const HertzPatch patch = Hertz(a_curv, b_curv, r.normal, s_.material);
      r.a = patch.a;
      r.b = patch.b;
      PatchInput in;
      in.a = patch.a;
      in.b = patch.b;
      in.normal_force = r.normal;
      in.friction = s_.friction.At(beta, std::hypot(r.xi, r.eta) * vref);
      in.material = s_.material;
      const Creepage cr{r.xi, r.eta, r.spin};
      CreepForce f;
      switch (s_.creep_model) {
        case CreepModel::kLinearKalker: f = LinearKalker(in, cr); break;
        case CreepModel::kFastsim: f = Fastsim(in, cr, s_.fastsim); break;
        case CreepModel::kPolach: f = Polach(in, cr); break;
      }
      r.fx = f.fx;
      r.fy = f.fy;
    }
  }
}

void WheelRailContact::Wrench(const WheelsetContacts& c, Vec3* force, Vec3* moment) const {
  force->setZero();
  moment->setZero();
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    for (const ContactResult& r : c[static_cast<std::size_t>(side)]) {
      if (!r.active) continue;
      const double cb = std::cos(r.angle), sb = std::sin(r.angle);
      const Vec3 n(0.0, -sign * sb, cb), t1(1.0, 0.0, 0.0), t2(0.0, cb, sign * sb);
      const Vec3 f = r.normal * n + r.fx * t1 + r.fy * t2;
      *force += f;
      *moment += Vec3(r.arm_x, r.arm_y, r.arm_z).cross(f);
    }
  }
}

void WheelRailContact::WheelForces(const WheelsetContacts& c, std::array<double, 2>* q, std::array<double, 2>* y) {
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    double Q = 0.0, Y = 0.0;
    for (const ContactResult& r : c[static_cast<std::size_t>(side)]) {
      if (!r.active) continue;
      const double cb = std::cos(r.angle), sb = std::sin(r.angle);
      // force of the wheel on the rail: minus the rail's force on the wheel
      Q += r.normal * cb + r.fy * sign * sb;
      Y += sign * (r.normal * sb - r.fy * cb);
    }
    (*q)[static_cast<std::size_t>(side)] = Q;
    (*y)[static_cast<std::size_t>(side)] = Y;
  }
}

void WheelRailContact::RestPosition(double load_per_wheel, double y, double* z, double* roll) const {
  const ContactTableData& d = table_.data();
  const double hl = table_.Lookup(WheelSide::kLeft, d.side[0].scr_scw_m - y, 0.0).tread[kWheelHeight];
  const double hr = table_.Lookup(WheelSide::kRight, d.side[1].scr_scw_m + y, 0.0).tread[kWheelHeight];
  *z = 0.5 * (hl + hr) - load_per_wheel / s_.rail_vertical_stiffness;
  *roll = std::asin(std::clamp((hl - hr) / (2.0 * half_running_), -0.1, 0.1));
}

}  // namespace flange::runtime
