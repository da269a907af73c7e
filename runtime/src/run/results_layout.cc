// How the recorder's series are stored: their paths, units and
// descriptions in the results file (formats/results_schema.h), and the
// groups' attributes.
#include "flange/formats/results_schema.h"
#include "recorder.h"

namespace flange::runtime {

static_assert(WheelRecorder::kChannelCount == h5::kWheelVariables, "one schema entry per wheel channel");
static_assert(WheelRecorder::kContactChannelCount == h5::kContactVariables, "one schema entry per contact channel");

void ColumnOf(const std::vector<double>& rows, std::size_t row_size, std::size_t c, std::vector<double>* out) {
  const std::size_t records = row_size == 0 ? 0 : rows.size() / row_size;
  out->resize(records);
  for (std::size_t r = 0; r < records; ++r) (*out)[r] = rows[r * row_size + c];
}

const std::vector<double>& WheelRecorder::Column(std::size_t c) {
  ColumnOf(rows_, kRow, c, &column_);
  return column_;
}

void WheelRecorder::Flush(h5::Writer& out, const std::string& base) {
  for (std::size_t k = 0; k < static_cast<std::size_t>(kChannelCount); ++k)
    out.Append(base + h5::kWheelVariable[k].name, Column(k), h5::kWheelVariable[k].units,
               h5::kWheelVariable[k].description);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string group = base + (k == 0 ? "tread/" : "flange/");
    const std::string which = k == 0 ? "running-surface contact: " : "flange contact: ";
    for (std::size_t f = 0; f < static_cast<std::size_t>(kContactChannelCount); ++f)
      out.Append(group + h5::kContactVariable[f].name, Column(kChannelCount + k * kContactChannelCount + f),
                 h5::kContactVariable[f].units, which + h5::kContactVariable[f].description);
  }
  rows_.clear();
}

void WheelRecorder::SummariseOnlyIfKept(const h5::Writer& out, const std::string& base) {
  summaries_ = false;
  for (const char* group : {"tread/", "flange/"})
    for (int f : {kAdhesionArea, kTractionMax})
      summaries_ = summaries_ || out.Keeps(base + group + h5::kContactVariable[static_cast<std::size_t>(f)].name);
}

void VehicleRecorder::SummariseOnlyIfKept(const h5::Writer& out) {
  for (std::size_t k = 0; k < wheelsets_.size(); ++k)
    for (std::size_t side = 0; side < 2; ++side)
      wheelsets_[k].wheel[side].SummariseOnlyIfKept(out,
                                                    h5::WheelGroup(static_cast<int>(k) + 1, static_cast<int>(side)));
}

void VehicleRecorder::FlushWheel(h5::Writer& out, std::size_t k, std::size_t side, WheelsetOut& o) const {
  const std::string sb = h5::WheelGroup(static_cast<int>(k) + 1, static_cast<int>(side));
  o.wheel[side].Flush(out, sb);
  out.Append(sb + "irregularity_lateral", o.lateral[side], "m",
             "lateral displacement of the rail under the wheel: its irregularity and half the track's gauge "
             "widening, outward (+ left)");
  out.Append(sb + "irregularity_vertical", o.vertical[side], "m",
             "vertical irregularity of the rail under the wheel (+ up)");
  out.Append(sb + "irregularity_lateral_slope", o.lateral_slope[side], "1",
             "derivative of the lateral irregularity along the track under the wheel (DerivYTrack)");
  out.Append(sb + "irregularity_vertical_slope", o.vertical_slope[side], "1",
             "derivative of the vertical irregularity along the track under the wheel (DerivZTrack)");
  out.Append(sb + "leading_force", o.leading[side], "N",
             "Ny: the wheel's normal forces projected on the axle, -N sin(beta) on the left wheel, +N sin(beta) on "
             "the right (Table 1.6)");
  out.Append(sb + "offset_on_rail", o.offset[side], "m",
             "lateral displacement of the wheelset relative to this rail, its irregularity and deflection "
             "included (+ left)");
  if (!o.roller_spin[side].empty())
    out.Append(sb + "roller_spin", o.roller_spin[side], "rad/s",
               "roller rig: the wheel's roller's spin about +y (-v / R when its drive holds it at speed)");
  if (!o.roller_torque[side].empty())
    out.Append(sb + "roller_torque", o.roller_torque[side], "N m",
               "roller rig: the torque the drive puts on the wheel's roller about +y (the track's left) to hold "
               "its speed, R_c Fx at the roller's radius R_c at the contact");
  FlushRailBody(out, sb + "rail_body/", o.rail_body[side]);
}

void VehicleRecorder::FlushRailBody(h5::Writer& out, const std::string& base,
                                    std::array<std::array<std::vector<double>, 3>, kRailDofs>& body) const {
  // the inertial rail body under the wheel (§1.1.3.2 Table 1.1), its
  // switched-on degrees of freedom only
  struct Dof {
    const char *name, *units, *what, *support, *support_units;
  };
  static constexpr Dof kDof[kRailDofs] = {
      {"lateral", "m", "lateral displacement of the rail body, + toward the rail's outside", "lateral_support_force",
       "N"},
      {"vertical", "m", "vertical displacement of the rail body, + down", "vertical_support_force", "N"},
      {"roll", "rad", "roll of the rail body about its foot, + tilting the head outward", "roll_support_moment",
       "N m"}};
  for (int d = 0; d < kRailDofs; ++d) {
    std::array<std::vector<double>, 3>& c = body[static_cast<std::size_t>(d)];
    if (v_.RailState(0, 0, d) >= 0) {
      const Dof& f = kDof[d];
      out.Append(base + f.name, c[0], f.units, f.what);
      out.Append(base + f.name + "_rate", c[1], std::string(f.units) + "/s", std::string("rate of ") + f.what);
      out.Append(base + f.support, c[2], f.support_units,
                 std::string("force of the rail body's support on it (stiffness and damping) against its ") + f.name +
                     " displacement");
    }
    for (std::vector<double>& v : c) v.clear();
  }
}

void VehicleRecorder::Flush(h5::Writer& out) {
  const VehicleModel& m = v_.model();
  const RunConditions& run = v_.conditions();
  const std::size_t records = time_.size();
  // the groups' attributes, once
  auto describe = [&](const std::string& object, const std::string& name, const auto& value) {
    if (!described_) out.SetAttribute(object, name, value);
  };
  out.Append("/time", time_, "s", "simulated time", true);
  out.Append("/distance", distance_, "m", "distance run by the vehicle's moving frame along the track", true);
  out.Append("/speed", speed_, "m/s", "speed of the controlled body (the car body) along the track");
  out.Append("/control_force", control_, "N", "speed-controller force along the track, 0 in neutral mode");
  out.Append("/resistance", resistance_, "N",
             "running resistance from the creep forces: their summed wear power over the speed");
  if (!run.brakes.empty())
    out.Append("/brakes/braking_force", braking_, "N", "total braking force of the vehicle (braking_force)");
  if (!run.traction.empty()) {
    out.Append("/traction/tractive_effort", effort_, "N",
               "total tractive effort of the drives at their wheels' (or the car body's) speed (traction_force)");
    out.Append("/traction/throttle_position", throttle_, "1", "throttle position, 0 off (throttle_position)");
  }
  for (std::size_t j = 0; j < m.sensors.size(); ++j) {
    const SensorDef& sd = m.sensors[j];
    const std::string base = "/sensors/" + h5::Slug(sd.name) + "/";
    const std::string on = " of sensor '" + sd.name + "' on the " + m.bodies[static_cast<std::size_t>(sd.body)].name;
    const char* axis[3] = {"x", "y", "z"};
    const char* dir[3] = {" (+ ahead)", " (+ left)", " (+ up)"};
    for (std::size_t k = 0; k < 3; ++k) {
      out.Append(base + axis[k], sensor_[j][k], "m",
                 std::string("displacement") + dir[k] + on + ", relative to the track frame");
      out.Append(base + "acceleration_" + axis[k], sensor_[j][k + 3], "m/s^2",
                 std::string("acceleration") + dir[k] + on + ", relative to the track frame");
      out.Append(
          base + "accelerometer_" + axis[k], sensor_[j][k + 6], "m/s^2",
          std::string("accelerometer reading along the body's ") + axis[k] + " axis" + on +
              ": specific force with the frame's curving and gravity, less 1 g on z (a level body at rest reads 0)");
    }
    describe(base.substr(0, base.size() - 1), "name", sd.name);
    describe(base.substr(0, base.size() - 1), "body", m.bodies[static_cast<std::size_t>(sd.body)].name);
    describe(base.substr(0, base.size() - 1), "point_x_m", sd.point.x());
    describe(base.substr(0, base.size() - 1), "point_y_m", sd.point.y());
    describe(base.substr(0, base.size() - 1), "point_z_m", sd.point.z());
  }
  elements_.Flush(out, records);
  // the in-train forces and the speed controller as force elements too
  out.Append("/elements/speed_controller/force_x", control_, "N",
             "speed-controller force along the track on the " +
                 m.bodies[static_cast<std::size_t>(run.controller.body)].name + " (0 in neutral mode)");
  describe("/elements/speed_controller", "kind", std::string("speed_controller"));
  for (std::size_t i = 0; i < run.external.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string g = "/elements/" + h5::Slug(run.external[i].name);
      out.Append(g + "/force_" + "xyz"[k], external_[i][k], "N",
                 "in-train force along the body's axis (the same as /couplers)");
      if (k == 0) describe(g, "kind", std::string("coupler"));
    }
  for (std::size_t i = 0; i < run.external.size(); ++i) {
    const std::string base = "/couplers/" + h5::Slug(run.external[i].name) + "/force_";
    const char* axis[3] = {"x", "y", "z"};
    for (std::size_t k = 0; k < 3; ++k)
      out.Append(base + axis[k], external_[i][k], "N",
                 std::string("in-train force on the ") + m.bodies[static_cast<std::size_t>(run.external[i].body)].name +
                     " at the " + run.external[i].name + ", along the body's " + axis[k] + " axis");
  }
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    const std::string base = h5::BodyGroup(m.bodies[i].name) + "/";
    const std::string of = " of the " + m.bodies[i].name + ", relative to the track frame at its position";
    for (std::size_t k = 0; k < 6; ++k) {
      const h5::Variable& c = h5::kBodyCoordinate[k];
      const std::string u = c.units, name = c.name, desc = c.description;
      const std::size_t row = kBodyChannels * m.bodies.size(), at = kBodyChannels * i + k;
      ColumnOf(body_rows_, row, at, &column_);
      out.Append(base + name, column_, u, desc + of);
      ColumnOf(body_rows_, row, at + 6, &column_);
      out.Append(base + name + "_rate", column_, u + "/s", "rate of " + desc + of);
      ColumnOf(body_rows_, row, at + 12, &column_);
      out.Append(base + name + "_acceleration", column_, u + "/s^2", "second derivative of " + desc + of);
    }
    // where the body sits nominally (vehicle frame), for renders
    const std::string group = base.substr(0, base.size() - 1);
    const BodyDef& b = m.bodies[i];
    describe(group, "position_x_m", b.position.x());
    describe(group, "position_y_m", b.position.y());
    describe(group, "position_z_m", b.position.z());
    describe(group, "mass_kg", b.mass);
    if (b.size.minCoeff() > 0.0) {
      describe(group, "size_x_m", b.size.x());
      describe(group, "size_y_m", b.size.y());
      describe(group, "size_z_m", b.size.z());
    }
    describe(group, "wheelset", static_cast<long long>(b.wheelset ? 1 : 0));
    if (const TrainMember* t = MemberOf(m, static_cast<int>(i))) describe(group, "vehicle", t->name);
  }
  for (std::size_t k = 0; k < ws_.size(); ++k) {
    const std::string base = h5::WheelsetGroup(static_cast<int>(k) + 1);
    WheelsetOut& o = wheelsets_[k];
    out.Append(base + "/s", o.s, "m", "arc length of the wheelset along the track", true);
    out.Append(base + "/curvature", o.curvature, "1/m", "track curvature under the wheelset (+ left curves)");
    out.Append(base + "/cant_angle", o.cant, "rad",
               "cant angle of the track under the wheelset (+ lifts the left rail)");
    out.Append(base + "/grade", o.grade, "1", "grade of the track under the wheelset, dz/ds (+ rising ahead)");
    out.Append(base + "/vertical_curvature", o.vertical_curvature, "1/m",
               "vertical curvature of the track under the wheelset (+ in a hollow)");
    out.Append(base + "/angle_of_attack", o.yaw, "rad", "yaw of the wheelset relative to the track (+ to the left)");
    out.Append(base + "/weinstock", o.weinstock, "1", "Weinstock's axle sum |(L/V)_l - (L/V)_r| / (mu + q0), eq. 1.7");
    out.Append(base + "/load_ratio", o.load_ratio, "1",
               "wheel load difference ratio (Q_l - Q_r) / (Q_l + Q_r) (EN 14363)");
    out.Append(base + "/track_shift_force", o.track_shift, "N",
               "lateral force of the wheelset on the track, sum of both wheels (+ left)");
    out.Append(base + "/frame_force", o.frame_force, "N",
               "frame force H: lateral force of the wheelset on its frame through the suspension (+ left)");
    out.Append(base + "/gauge_widening", o.gauge_widening, "m",
               "gauge under the wheelset beyond nominal: lateral irregularities, the track's gauge widening and rail "
               "deflections");
    for (std::size_t side = 0; side < 2; ++side) FlushWheel(out, k, side, o);
  }
  described_ = true;
  for (std::vector<double>* v : {&time_, &distance_, &speed_, &control_, &resistance_, &braking_, &effort_, &throttle_})
    v->clear();
  for (auto& e : external_)
    for (std::vector<double>& c : e) c.clear();
  body_rows_.clear();
  for (auto& sn : sensor_)
    for (std::vector<double>& c : sn) c.clear();
  for (WheelsetOut& o : wheelsets_) {
    for (std::vector<double>* v : {&o.s, &o.curvature, &o.cant, &o.grade, &o.vertical_curvature, &o.yaw, &o.weinstock,
                                   &o.load_ratio, &o.track_shift, &o.gauge_widening, &o.frame_force})
      v->clear();
    for (auto* a : {&o.lateral, &o.vertical, &o.offset, &o.lateral_slope, &o.vertical_slope, &o.leading,
                    &o.roller_torque, &o.roller_spin})
      for (std::vector<double>& c : *a) c.clear();
  }
}

}  // namespace flange::runtime
