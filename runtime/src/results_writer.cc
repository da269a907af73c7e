#include "results_writer.h"

#include <algorithm>
#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/results_schema.h"

namespace flange::runtime {

namespace {

// three consecutive states from body i's coordinate c (x, y, z or the rotations)
Eigen::Vector3d Vec3At(const double* x, std::size_t i, Coordinate c, bool rate = false) {
  return Eigen::Map<const Eigen::Vector3d>(x + StateLayout::Index(i, c, rate));
}

}  // namespace

static_assert(WheelRecorder::kChannelCount == h5::kWheelVariables, "one schema entry per wheel channel");
static_assert(WheelRecorder::kContactChannelCount == h5::kContactVariables, "one schema entry per contact channel");

void WheelRecorder::Record(const WheelsetContacts& c, double vref, double dt, double distance, RunSummary* sum) {
  const std::array<ContactResult, 2>& w = c[static_cast<std::size_t>(side_)];
  const WheelVariables v = EvaluateWheel(w, side_, vref, limits_);
  if (dt > 0.0) work_ += 0.5 * (v.wear_power + last_power_) * dt;
  last_power_ = v.wear_power;
  const double values[kChannelCount] = {v.q,
                                        v.y,
                                        v.fx,
                                        v.nadal,
                                        v.safety,
                                        v.safety_refined,
                                        v.mu_y,
                                        static_load_ > 0.0 ? (v.q - static_load_) / static_load_ : 0.0,
                                        w[0].rail_lateral,
                                        w[0].rail_vertical,
                                        v.wear_power,
                                        work_,
                                        distance > 0.0 ? work_ / distance : 0.0,
                                        v.lift,
                                        v.lift_factor,
                                        v.safety_combined};
  for (int k = 0; k < kChannelCount; ++k) channel_[static_cast<std::size_t>(k)].push_back(values[k]);
  for (std::size_t k = 0; k < 2; ++k) {
    const ContactResult& r = w[k];
    const ContactVariables cv = EvaluateContact(r, vref, settings_->shear_yield);
    const PatchSummary pz = EvaluatePatch(r, settings_->material);
    const double cvalues[kContactChannelCount] = {r.active ? 1.0 : 0.0,
                                                  r.normal,
                                                  r.angle,
                                                  r.xi,
                                                  r.eta,
                                                  r.spin,
                                                  cv.creepage,
                                                  r.fx,
                                                  r.fy,
                                                  r.a,
                                                  r.b,
                                                  cv.area,
                                                  cv.pressure,
                                                  cv.tgamma,
                                                  cv.wear_index,
                                                  r.penetration,
                                                  r.friction,
                                                  r.y_rail,
                                                  r.z_rail,
                                                  r.y_wheel,
                                                  r.z_wheel,
                                                  cv.fatigue_index,
                                                  pz.adhesion_area,
                                                  pz.traction_max,
                                                  r.arm_x};
    for (int f = 0; f < kContactChannelCount; ++f) contact_[k][static_cast<std::size_t>(f)].push_back(cvalues[f]);
  }
  sum->max_q = std::max(sum->max_q, v.q);
  sum->max_y = std::max(sum->max_y, std::abs(v.y));
  sum->max_l_over_v = std::max(sum->max_l_over_v, std::abs(v.nadal));
}

void WheelRecorder::Flush(h5::Writer& out, const std::string& base) {
  for (int k = 0; k < kChannelCount; ++k)
    out.Append(base + h5::kWheelVariable[static_cast<std::size_t>(k)].name, channel_[static_cast<std::size_t>(k)],
               h5::kWheelVariable[static_cast<std::size_t>(k)].units,
               h5::kWheelVariable[static_cast<std::size_t>(k)].description);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string group = base + (k == 0 ? "tread/" : "flange/");
    const std::string which = k == 0 ? "running-surface contact: " : "flange contact: ";
    for (int f = 0; f < kContactChannelCount; ++f)
      out.Append(group + h5::kContactVariable[static_cast<std::size_t>(f)].name,
                 contact_[k][static_cast<std::size_t>(f)], h5::kContactVariable[static_cast<std::size_t>(f)].units,
                 which + h5::kContactVariable[static_cast<std::size_t>(f)].description);
  }
  for (std::vector<double>& c : channel_) c.clear();
  for (auto& contact : contact_)
    for (std::vector<double>& c : contact) c.clear();
}

VehicleRecorder::VehicleRecorder(const VehicleDynamics& v, const std::vector<std::array<DerailmentLimits, 2>>& limits)
    : v_(v),
      ws_(v.model().Wheelsets()),
      xdot_(static_cast<std::size_t>(v.StateSize())),
      contacts_(ws_.size()),
      external_(v.model().external.size()),
      body_(v.model().bodies.size()),
      sensor_(v.model().sensors.size()),
      elements_(v) {
  for (std::size_t k = 0; k < ws_.size(); ++k) {
    const double q0 = v.StaticWheelLoad(ws_[k]);
    const std::array<DerailmentLimits, 2>& l = limits.at(k);
    wheelsets_.emplace_back(std::array<WheelRecorder, 2>{WheelRecorder(0, q0, l[0], v.model().contact),
                                                         WheelRecorder(1, q0, l[1], v.model().contact)},
                            l);
  }
}

void VehicleRecorder::Record(double t, const double* x, RunSummary* sum) {
  const VehicleModel& m = v_.model();
  const double dt = time_.empty() ? 0.0 : t - last_t_;
  last_t_ = t;
  time_.push_back(t);
  control_.push_back(v_.ControlForce(x));
  v_.Rhs(t, x, xdot_.data(), contacts_.data());
  elements_.Record(t, x);
  for (std::size_t i = 0; i < m.bodies.size(); ++i)
    for (std::size_t k = 0; k < StateLayout::kPerBody; ++k) {
      body_[i][k].push_back(x[StateLayout::kPerBody * i + k]);
      if (k >= StateLayout::kCoordinates)
        body_[i][k + StateLayout::kCoordinates].push_back(xdot_[StateLayout::kPerBody * i + k]);
    }
  const SpeedProfile::Point frame = v_.profile().At(t);
  for (std::size_t j = 0; j < m.sensors.size(); ++j) {
    const SensorDef& sd = m.sensors[j];
    const std::size_t i = static_cast<std::size_t>(sd.body);
    const BodyDef& b = m.bodies[i];
    BodyMotion bm;
    bm.d = Vec3At(x, i, Coordinate::kX);
    bm.theta = Vec3At(x, i, Coordinate::kRoll);
    bm.v = Vec3At(x, i, Coordinate::kX, true);
    bm.omega = Vec3At(x, i, Coordinate::kRoll, true);
    bm.a = Vec3At(xdot_.data(), i, Coordinate::kX, true);
    bm.alpha = Vec3At(xdot_.data(), i, Coordinate::kRoll, true);
    if (b.wheelset)
      bm.omega.y() = bm.alpha.y() = 0.0;  // a wheelset's sensor sits on the axle box, not on the spinning wheel
    // the track under the sensor itself
    const TrackPoint p = v_.track().geometry.At(v_.Station(t, sd.body) + x[StateLayout::Index(i, Coordinate::kX)] +
                                                sd.point.x() - b.position.x());
    const FrameMotion fm{frame.v, frame.a, m.gravity, p};
    const SensorReading r = ReadSensor(bm, sd.point - b.position, fm);
    for (int k = 0; k < 3; ++k) {
      sensor_[j][static_cast<std::size_t>(k)].push_back(r.displacement[k]);
      sensor_[j][static_cast<std::size_t>(k + 3)].push_back(r.acceleration[k]);
      sensor_[j][static_cast<std::size_t>(k + 6)].push_back(r.accelerometer[k]);
    }
  }
  distance_.push_back(frame.s);
  speed_.push_back(frame.v + x[StateLayout::Index(m.controlled_body, Coordinate::kX, true)]);
  if (records_++ == 0) sum->start_speed = speed_.back(), sum->first_distance = frame.s;
  sum->last_distance = frame.s;
  const double vref = std::max(std::abs(frame.v), m.contact.creep_speed_min);
  double resistance = 0.0;
  for (std::size_t k = 0; k < ws_.size(); ++k) {
    const std::size_t w = static_cast<std::size_t>(ws_[k]);
    const WheelsetContacts& c = contacts_[k];
    WheelsetOut& o = wheelsets_[k];
    const double st = v_.Station(t, ws_[k]) + x[StateLayout::Index(w, Coordinate::kX)];
    for (std::size_t side = 0; side < 2; ++side) {
      const double q = sum->max_q, y = sum->max_y, l_over_v = sum->max_l_over_v;
      o.wheel[side].Record(c, vref, dt, frame.s, sum);
      // the wheel of each peak the record raised
      if (sum->max_q > q || sum->max_y > y || sum->max_l_over_v > l_over_v) {
        const std::string wheel = "wheelset" + std::to_string(k + 1) + (side == 0 ? " left" : " right");
        if (sum->max_q > q) sum->max_q_at = wheel, sum->max_q_t = t;
        if (sum->max_y > y) sum->max_y_at = wheel, sum->max_y_t = t;
        if (sum->max_l_over_v > l_over_v) sum->max_l_over_v_at = wheel, sum->max_l_over_v_t = t;
      }
      for (const ContactResult& r : c[side]) resistance += EvaluateContact(r, vref).wear_power / vref;
    }
    if (std::abs(x[StateLayout::Index(w, Coordinate::kY)]) > sum->max_lateral) {
      sum->max_lateral = std::abs(x[StateLayout::Index(w, Coordinate::kY)]);
      sum->max_lateral_at = m.bodies[w].name, sum->max_lateral_t = t;
    }
    const TrackPoint p = v_.track().geometry.At(st);
    const RailOffsets r = v_.Rails(st);
    o.s.push_back(st);
    o.curvature.push_back(p.curvature);
    o.cant.push_back(p.roll);
    o.grade.push_back(p.grade);
    o.vertical_curvature.push_back(p.vertical_curvature);
    o.yaw.push_back(x[StateLayout::Index(w, Coordinate::kYaw)]);
    const double nl = o.wheel[0].nadal().back(), nr = o.wheel[1].nadal().back();
    // judged against the flanging wheel's flange (the one pushing its rail harder)
    o.weinstock.push_back(Weinstock(nl, nr, o.limits[nl >= nr ? 0 : 1]));
    const double ql = o.wheel[0].q().back(), qr = o.wheel[1].q().back();
    o.load_ratio.push_back(ql + qr > 0.0 ? (ql - qr) / (ql + qr) : 0.0);
    o.track_shift.push_back(o.wheel[0].y().back() - o.wheel[1].y().back());
    const double ul = o.wheel[0].rail_lateral().back(), ur = o.wheel[1].rail_lateral().back();
    o.gauge_widening.push_back(r.y[0] - r.y[1] + ul + ur);
    // frame force H (§1.4.3.1.5): what the wheelset's suspension passes to
    // its frame laterally, from the wheelset's own balance in its track
    // frame: m y'' = contact + gravity and centripetal + suspension
    {
      Eigen::Vector3d fc, mc;
      v_.contact(k).Wrench(c, &fc, &mc);
      const double mass = m.bodies[w].mass;
      const double pseudo = -mass * SpecificForce(p, frame.v, frame.a, m.gravity).y;
      o.frame_force.push_back(-(mass * xdot_[StateLayout::Index(w, Coordinate::kY, true)] - fc.y() - pseudo));
    }
    for (std::size_t side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0, u = side == 0 ? ul : ur;
      o.lateral[side].push_back(r.y[side]);
      o.vertical[side].push_back(r.z[side]);
      o.lateral_slope[side].push_back(r.y_slope[side]);
      o.vertical_slope[side].push_back(r.z_slope[side]);
      // the normal forces' lateral projection on the wheelset (Table 1.6): - N sin(beta) on the left wheel
      double ny = 0.0;
      for (const ContactResult& cr : c[side])
        if (cr.active) ny += -sign * cr.normal * std::sin(cr.angle);
      o.leading[side].push_back(ny);
      o.last_offset[side] = x[StateLayout::Index(w, Coordinate::kY)] - r.y[side] - sign * u;
      o.offset[side].push_back(o.last_offset[side]);
    }
  }
  resistance_.push_back(resistance);
  for (std::size_t i = 0; i < m.external.size(); ++i) {
    const Eigen::Vector3d f = m.external[i].At(t, frame.s);
    for (Eigen::Index k = 0; k < 3; ++k) external_[i][static_cast<std::size_t>(k)].push_back(f[k]);
  }
}

namespace {

// the flange angle, friction and Nadal limit each wheel's criteria use on
// `table`, as attributes of `group`
void WriteLimits(h5::Writer& out, const std::string& group, const ContactTable& table,
                 const std::array<DerailmentLimits, 2>& limits) {
  for (std::size_t k = 0; k < 2; ++k) {
    const WheelSide side = k == 0 ? WheelSide::kLeft : WheelSide::kRight;
    const DerailmentLimits& l = limits[k];
    const std::string name = k == 0 ? "left" : "right";
    out.SetAttribute(group, "flange_angle_" + name + "_rad", l.flange_angle);
    out.SetAttribute(group, "friction_" + name, l.friction);
    out.SetAttribute(group, "nadal_limit_" + name, l.q0());
    out.SetAttribute(group, "critical_height_" + name + "_m", l.critical_height);
    out.SetAttribute(group, "lift_max_" + name + "_m", l.lift_max);
    // the wheelset's lateral shift toward this rail at which its wheel
    // reaches the critical position (flange contact at the flange angle)
    out.SetAttribute(group, "critical_shift_" + name + "_m", table.data().side[k].scr_scw_m - l.critical_offset);
    // the wheelset's lateral shift toward this rail at which its flange
    // reaches two-point contact (scr_scw - dy*, dalpha = 0)
    double dy_star = 0.0;
    if (table.CriticalOffset(side, 0.0, &dy_star))
      out.SetAttribute(group, "flange_clearance_" + name + "_m", table.data().side[k].scr_scw_m - dy_star);
  }
}

constexpr int kFloat32Bits = 23;  // IEEE single precision's stored mantissa

h5::SeriesOptions SeriesFor(const Scenario& s) {
  h5::SeriesOptions o;
  o.deflate = s.output_deflate;
  o.mantissa_bits = s.output_digits < 0 ? h5::MantissaBitsFor(s.solver.rtol) : h5::MantissaBits(s.output_digits);
  o.float32 = s.output_precision == "float32" || (s.output_precision == "auto" && o.mantissa_bits <= kFloat32Bits);
  o.chunk = ResultsFile::kBlock;
  // what every reader needs, whatever the patterns say
  o.selection = h5::PathSelection(s.output_variables, s.output_exclude, {"time", "distance", "speed"});
  return o;
}

// an input's path as written in the results: absolute and normalised ("" stays "")
std::string AbsolutePath(const std::filesystem::path& p) {
  if (p.empty()) return {};
  std::error_code ec;
  const std::filesystem::path a = std::filesystem::absolute(p, ec);
  return ec ? p.string() : a.lexically_normal().string();
}

}  // namespace

ResultsFile::ResultsFile(const std::filesystem::path& results, const Scenario& s, const RunSetup& setup)
    : out_(results, h5::kResultsKind, h5::kResultsVersion), recorder_(*setup.dynamics, setup.limits) {
  out_.SetSeriesOptions(SeriesFor(s));
  // what a killed run leaves says so: running, incomplete, no counts yet
  out_.SetAttribute("/", "status", std::string("running"));
  out_.SetAttribute("/", "complete", 0LL);
  out_.SetAttribute("/", "solver_steps", 0LL);
  out_.SetAttribute("/", "solver_rhs_evaluations", 0LL);
  out_.SetAttribute("/", "scenario", s.text);
  out_.SetAttribute("/", "vehicle", std::string(VehicleKindName(s.vehicle)));
  // inputs by absolute path, so that figures and reports drawn from another
  // folder find them
  out_.SetAttribute("/", "scenario_file", AbsolutePath(s.file));
  out_.SetAttribute("/", "contact_table", AbsolutePath(s.table));
  const h5::SeriesOptions& series = out_.series_options();
  out_.SetAttribute("/", "precision", std::string(series.float32 ? "float32" : "float64"));
  out_.SetAttribute("/", "mantissa_bits", static_cast<long long>(series.mantissa_bits));
  const VehicleDynamics& v = *setup.dynamics;
  // the scenario's table's limits at the root; each wheelset's own with it
  const ContactTable& common = setup.tables->common();
  const ContactSettings& contact = v.model().contact;
  WriteLimits(out_, "/", common,
              {Limits(common, contact, WheelSide::kLeft), Limits(common, contact, WheelSide::kRight)});
  // each wheelset's, as the recorder judges it
  for (std::size_t k = 0; k < setup.limits.size(); ++k) {
    const std::string group = h5::WheelsetGroup(static_cast<int>(k) + 1);
    out_.SetAttribute(group, "contact_table", AbsolutePath(setup.tables->PathOf(k)));
    WriteLimits(out_, group, setup.tables->Of(k), setup.limits[k]);
  }
  out_.SetAttribute("/", "track", v.track().geometry.tangent() ? std::string("tangent") : v.track().geometry.name());
  // the vehicle frame's arc length along the track at distance 0: a body is
  // at track_start_m + distance + its position_x_m
  out_.SetAttribute("/", "track_start_m", v.track().start);
  out_.SetAttribute("/", "vehicle_name", v.model().name);
  // every series created (empty) and every group described before the run,
  // so that a pattern that selects nothing is refused before any work
  recorder_.Flush(out_);
  const std::vector<std::string> unmatched = out_.UnmatchedPatterns();
  if (!unmatched.empty())
    throw InputError(s.file.string(), "output",
                     "output.variables / output.exclude: '" + unmatched.front() +
                         "' matches no series of this run (paths without the leading '/', e.g. wheelset1/left/Q)");
}

void ResultsFile::Record(double t, const double* x, RunSummary* sum) {
  recorder_.Record(t, x, sum);
  if (recorder_.Pending() < kBlock) return;
  recorder_.Flush(out_);
  out_.Flush();
}

void ResultsFile::Finish(const RunSummary& sum) {
  if (recorder_.Pending() > 0) recorder_.Flush(out_);
  out_.SetAttribute("/", "status", sum.status);
  out_.SetAttribute("/", "complete", static_cast<long long>(sum.interrupted ? 0 : 1));
  out_.SetAttribute("/", "solver_steps", static_cast<long long>(sum.stats.steps));
  out_.SetAttribute("/", "solver_rhs_evaluations", static_cast<long long>(sum.stats.rhs_evaluations));
  out_.SetAttribute("/", "solver_jacobian_evaluations", static_cast<long long>(sum.stats.jacobian_evaluations));
  out_.SetAttribute("/", "solver_error_test_failures", static_cast<long long>(sum.stats.error_test_failures));
  out_.SetAttribute("/", "wall_time_s", sum.wall);
  out_.Commit();
}

void VehicleRecorder::Flush(h5::Writer& out) {
  const VehicleModel& m = v_.model();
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
                 m.bodies[static_cast<std::size_t>(m.controlled_body)].name + " (0 in neutral mode)");
  describe("/elements/speed_controller", "kind", std::string("speed_controller"));
  for (std::size_t i = 0; i < m.external.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string g = "/elements/" + h5::Slug(m.external[i].name);
      out.Append(g + "/force_" + "xyz"[k], external_[i][k], "N",
                 "in-train force along the body's axis (the same as /couplers)");
      if (k == 0) describe(g, "kind", std::string("coupler"));
    }
  for (std::size_t i = 0; i < m.external.size(); ++i) {
    const std::string base = "/couplers/" + h5::Slug(m.external[i].name) + "/force_";
    const char* axis[3] = {"x", "y", "z"};
    for (std::size_t k = 0; k < 3; ++k)
      out.Append(base + axis[k], external_[i][k], "N",
                 std::string("in-train force on the ") + m.bodies[static_cast<std::size_t>(m.external[i].body)].name +
                     " at the " + m.external[i].name + ", along the body's " + axis[k] + " axis");
  }
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    const std::string base = h5::BodyGroup(m.bodies[i].name) + "/";
    const std::string of = " of the " + m.bodies[i].name + ", relative to the track frame at its position";
    for (std::size_t k = 0; k < 6; ++k) {
      const h5::Variable& c = h5::kBodyCoordinate[k];
      const std::string u = c.units, name = c.name, desc = c.description;
      out.Append(base + name, body_[i][k], u, desc + of);
      out.Append(base + name + "_rate", body_[i][k + 6], u + "/s", "rate of " + desc + of);
      out.Append(base + name + "_acceleration", body_[i][k + 12], u + "/s^2", "second derivative of " + desc + of);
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
    for (std::size_t side = 0; side < 2; ++side) {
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
    }
  }
  described_ = true;
  for (std::vector<double>* v : {&time_, &distance_, &speed_, &control_, &resistance_}) v->clear();
  for (auto& e : external_)
    for (std::vector<double>& c : e) c.clear();
  for (auto& b : body_)
    for (std::vector<double>& c : b) c.clear();
  for (auto& sn : sensor_)
    for (std::vector<double>& c : sn) c.clear();
  for (WheelsetOut& o : wheelsets_) {
    for (std::vector<double>* v : {&o.s, &o.curvature, &o.cant, &o.grade, &o.vertical_curvature, &o.yaw, &o.weinstock,
                                   &o.load_ratio, &o.track_shift, &o.gauge_widening, &o.frame_force})
      v->clear();
    for (auto* a : {&o.lateral, &o.vertical, &o.offset, &o.lateral_slope, &o.vertical_slope, &o.leading})
      for (std::vector<double>& c : *a) c.clear();
  }
}

}  // namespace flange::runtime
