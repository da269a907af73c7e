// VehicleDynamics: the loads on the bodies that are neither contacts nor
// force elements, each in a body's own axes: applied forces, the brakes
// (§1.1.7.3, brakes.h) and the traction drives (§1.1.7.1, traction.h), on
// a wheelset or on a motor's rotor geared to one.
#include <Eigen/Geometry>

#include "flange/runtime/vehicle/vehicle.h"

namespace flange::runtime {

using C = Coordinate;

void VehicleDynamics::AddBodyForce(const double* x, int i, const Eigen::Vector3d& p, const Eigen::Vector3d& fb) const {
  const BodyView<const double> q = StateLayout::Body(x, static_cast<std::size_t>(i));
  const BodyDef& b = model_.bodies[static_cast<std::size_t>(i)];
  // a wheelset's pitch is its spin
  const double pitch = b.spins() ? 0.0 : q.at(C::kPitch);
  const Eigen::Vector3d f = fb + Eigen::Vector3d(q.at(C::kRoll), pitch, q.at(C::kYaw)).cross(fb);
  work_.force[static_cast<std::size_t>(i)] += f;
  work_.moment[static_cast<std::size_t>(i)] += (p - b.position).cross(f);
}

double VehicleDynamics::Spin(double v, const double* x, int w) const {
  // v / r0 along the frame (a rotor's nominal rate) plus the spin state
  const double nominal = model_.bodies[static_cast<std::size_t>(w)].wheelset
                             ? v / ContactOf(w).r0()
                             : v * rotor_spin_[static_cast<std::size_t>(w)];
  return nominal + x[StateLayout::Index(static_cast<std::size_t>(w), C::kPitch, true)];
}

double VehicleDynamics::DriveRadius(int w) const {
  // a rotor's torque per newton at the wheels: power F v = T omega
  return model_.bodies[static_cast<std::size_t>(w)].wheelset ? ContactOf(w).r0()
                                                             : 1.0 / rotor_spin_[static_cast<std::size_t>(w)];
}

void VehicleDynamics::AddBrakeLoads(double t, double v, const double* x) const {
  const Brakes& br = conditions_.brakes;
  if (br.empty()) return;
  const double share = br.force.At(t) / static_cast<double>(br.wheelsets.size());
  for (const WheelsetFrame& wb : br.wheelsets) {
    const BodyDef& w = model_.bodies[static_cast<std::size_t>(wb.wheelset)];
    const BrakeLoad l = BrakeOf(br, share, Spin(v, x, wb.wheelset), ContactOf(wb.wheelset).r0());
    AddBodyForce(x, wb.wheelset, w.position + l.at, l.force);
    AddBodyForce(x, wb.frame, w.position + l.at, -l.force);
    work_.moment[static_cast<std::size_t>(wb.wheelset)].y() += l.torque;
    work_.moment[static_cast<std::size_t>(wb.frame)].y() -= l.torque;
  }
}

double VehicleDynamics::ControlTorque(const double* x) const {
  // v* - v and its integral from the start: minus the controlled body's x rate and x
  const SpeedControl& c = conditions_.traction.control;
  const std::size_t body = static_cast<std::size_t>(conditions_.controller.body);
  return c.start_torque - c.gain * x[StateLayout::Index(body, C::kX, true)] -
         c.integral_gain * x[StateLayout::Index(body, C::kX)];
}

double VehicleDynamics::RackDepth(double t, const double* x, int body) const {
  // a pinion's drive works as deep as its pinion meshes (rack_sections.h):
  // off the rack it would only spin the pinion
  const int k = rack_of_[static_cast<std::size_t>(body)];
  if (k < 0 || track_.rack.everywhere()) return 1.0;
  return track_.rack.Engagement(track_.start + conditions_.frame.At(t).s +
                                model_.gears[static_cast<std::size_t>(k)].Point().x() +
                                (x ? x[StateLayout::Index(static_cast<std::size_t>(body), C::kX)] : 0.0));
}

double VehicleDynamics::GradeBalanceTorque() const {
  // the grade's pull on every body where it starts, shared as equal torques
  double pull = 0.0, per_torque = 0.0;
  for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
    const double g = track_.geometry.At(Station(0.0, static_cast<int>(i))).grade;
    pull += model_.bodies[i].mass * model_.gravity * g / std::sqrt(1.0 + g * g);
  }
  for (const WheelsetFrame& wf : conditions_.traction.wheelsets)
    per_torque += RackDepth(0.0, nullptr, wf.wheelset) / DriveRadius(wf.wheelset);
  return per_torque > 0.0 ? pull / per_torque : 0.0;
}

double VehicleDynamics::TractionShare(double t, double v, const double* x, const WheelsetFrame& wf) const {
  const Traction& tr = conditions_.traction;
  if (tr.control.active) return ControlTorque(x) * RackDepth(t, x, wf.wheelset) / DriveRadius(wf.wheelset);
  // the wheel's circumferential speed, or the controlled body's (the car body by default)
  const double speed =
      tr.of_wheel_speed ? Spin(v, x, wf.wheelset) * DriveRadius(wf.wheelset)
                        : v + x[StateLayout::Index(static_cast<std::size_t>(conditions_.controller.body), C::kX, true)];
  return TractiveEffort(tr, t, speed) / static_cast<double>(tr.wheelsets.size());
}

void VehicleDynamics::AddTractionLoads(double t, double v, const double* x) const {
  const Traction& tr = conditions_.traction;
  if (tr.empty()) return;
  for (const WheelsetFrame& wf : tr.wheelsets) {
    // about the axle: + drives forward (rolling forward is + about y); on a
    // motor's rotor the torque its gears turn into that effort at the wheels
    const double torque = tr.control.active ? ControlTorque(x) * RackDepth(t, x, wf.wheelset)
                                            : tr.direction * TractionShare(t, v, x, wf) * DriveRadius(wf.wheelset);
    work_.moment[static_cast<std::size_t>(wf.wheelset)].y() += torque;
    // a rotor hung on an axle reacts on its axle frame, which does not
    // pitch (the spin is the wheels'): its bearings carry the torque
    if (!model_.bodies[static_cast<std::size_t>(wf.frame)].spins())
      work_.moment[static_cast<std::size_t>(wf.frame)].y() -= torque;
  }
}

double VehicleDynamics::TractiveEffortAt(double t, const double* x) const {
  const Traction& tr = conditions_.traction;
  if (tr.empty()) return 0.0;
  const double v = conditions_.frame.At(t).v;
  double f = 0.0;
  for (const WheelsetFrame& wf : tr.wheelsets) f += TractionShare(t, v, x, wf);
  return f;
}

}  // namespace flange::runtime
