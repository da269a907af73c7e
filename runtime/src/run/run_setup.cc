#include "flange/runtime/run/run_setup.h"

#include <algorithm>
#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/irregularity_file.h"
#include "flange/formats/text_fields.h"
#include "flange/formats/track_file.h"
#include "flange/runtime/contact/table_range.h"
#include "flange/runtime/run/state_file.h"
#include "flange/runtime/run/train_setup.h"
#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "flange/runtime/vehicle/vehicle_file.h"

namespace flange::runtime {
namespace {

// the vehicle's body named `name`, or an InputError for the scenario key
int BodyIndex(const VehicleModel& model, const std::string& name, const Scenario& s, const char* key) {
  const auto it =
      std::find_if(model.bodies.begin(), model.bodies.end(), [&](const BodyDef& b) { return b.name == name; });
  if (it == model.bodies.end()) throw InputError(s.file.string(), key, "no body '" + name + "' in the vehicle");
  return static_cast<int>(it - model.bodies.begin());
}

// vehicle.type = "wheelset": one body on the table's wheels
VehicleModel WheelsetModel(const Scenario& s, const ContactTable& table) {
  VehicleModel m;
  m.name = "wheelset";
  BodyDef b;
  b.name = "wheelset";
  b.mass = s.wheelset.mass;
  b.ixx = s.wheelset.ixx;
  b.iyy = s.wheelset.iyy;
  b.izz = s.wheelset.izz;
  b.position = Eigen::Vector3d(0.0, 0.0, table.data().r0_m);
  b.wheelset = true;
  m.bodies.push_back(b);
  if (s.wheelset.axle_load > 0.0)
    m.loads.push_back({"axle load", 0, b.position, Eigen::Vector3d(0.0, 0.0, -s.wheelset.axle_load)});
  return m;
}

WheelForm MakeForm(const WheelFormInput& f, double r0) {
  switch (f.type) {
    case WheelFormKind::kRound:
      return WheelForm();
    case WheelFormKind::kFlat:
      return WheelForm::NewFlat(r0, f.depth, f.phase);
    case WheelFormKind::kRoundedFlat:
      return WheelForm::RoundedFlat(r0, f.depth, f.length, f.phase);
    case WheelFormKind::kEllipse:
      return WheelForm::Ellipse(r0, f.da, f.db, f.phase);
    case WheelFormKind::kHarmonic:
      return WheelForm::Harmonic(r0, f.amplitude, f.humps, f.phase);
    case WheelFormKind::kPoints:
      return WheelForm::Points(r0, f.phi, f.dr, f.phase);
  }
  return WheelForm();
}

// r0: each wheelset's table's nominal rolling radius
void AddWheelForms(const Scenario& s, const std::vector<double>& r0, RunConditions* c) {
  if (s.wheel_forms.empty()) return;
  c->wheel_forms.assign(r0.size(), {WheelForm(), WheelForm()});
  for (const WheelFormInput& f : s.wheel_forms) {
    const std::string where = AtLine(static_cast<std::size_t>(f.line));
    if (f.wheelset > static_cast<int>(c->wheel_forms.size()))
      throw InputError(s.file.string(), where,
                       "wheel_form.wheelset " + std::to_string(f.wheelset) + ": the vehicle has " +
                           std::to_string(c->wheel_forms.size()) + " wheelsets");
    WheelForm w;
    try {
      w = MakeForm(f, r0[static_cast<std::size_t>(f.wheelset - 1)]);
    } catch (const std::invalid_argument& e) {
      throw InputError(s.file.string(), where, e.what());
    }
    w.WithRadiusDifference(f.radius_difference);
    std::array<WheelForm, 2>& pair = c->wheel_forms[static_cast<std::size_t>(f.wheelset - 1)];
    if (f.side != WheelSideChoice::kRight) pair[0] = w;
    if (f.side != WheelSideChoice::kLeft) pair[1] = w;
  }
}

// the wheelsets of [brakes] or [traction] by name (default all) and the
// body each one's brake or drive reacts on (default the first its force
// elements join it to)
std::vector<WheelsetFrame> WheelsetFrames(const Scenario& s, const VehicleModel& model,
                                          const std::vector<std::string>& names, const std::vector<std::string>& frames,
                                          const std::string& section) {
  std::vector<int> chosen;
  for (const std::string& name : names) {
    const int w = BodyIndex(model, name, s, (section + ".wheelsets").c_str());
    const BodyDef& b = model.bodies[static_cast<std::size_t>(w)];
    if (!b.wheelset && !(b.rotor && section == "traction"))
      throw InputError(s.file.string(), section + ".wheelsets",
                       "'" + name + "' is not a wheelset" + (section == "traction" ? " or a motor's rotor" : ""));
    chosen.push_back(w);
  }
  if (chosen.empty()) chosen = model.Wheelsets();
  std::vector<WheelsetFrame> out;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    WheelsetFrame wf{chosen[k], -1};
    // a rotor's torque reacts on what it hangs on (its casing)
    const int joint = model.JointOf(wf.wheelset);
    wf.frame = !frames.empty() ? BodyIndex(model, frames[k], s, (section + ".frames").c_str())
               : joint >= 0    ? model.joints[static_cast<std::size_t>(joint)].parent
                               : ReactionBodyOf(model, wf.wheelset);
    if (wf.frame < 0 || wf.frame == wf.wheelset)
      throw InputError(s.file.string(), section + ".frames",
                       "no body for '" + model.bodies[static_cast<std::size_t>(wf.wheelset)].name +
                           "' to react on (no force element joins it to another body): name one in " + section +
                           ".frames");
    out.push_back(wf);
  }
  return out;
}

void AddBrakes(const Scenario& s, const VehicleModel& model, RunConditions* conditions) {
  const BrakesInput& in = s.brakes;
  if (!in.present) return;
  Brakes& b = conditions->brakes;
  b.kind = ParseBrakeKind(in.type);
  b.block_friction = in.block_friction;
  b.rest_rate = in.rest_rate;
  b.force.hold = true;
  if (in.history[0].empty()) {
    b.force.x = {0.0};
    b.force.y = {in.force};
  } else {
    b.force.x = in.history[0];
    b.force.y = in.history[1];
  }
  b.wheelsets = WheelsetFrames(s, model, in.wheelsets, in.frames, "brakes");
}

void AddTraction(const Scenario& s, const VehicleModel& model, RunConditions* conditions) {
  const TractionInput& in = s.traction;
  if (!in.present) return;
  // a train's drives are its locomotives' (every wheelset would power the coaches too)
  if (!model.members.empty() && in.wheelsets.empty())
    throw InputError(s.file.string(), "traction.wheelsets",
                     "a train's traction needs its powered wheelsets by name (\"loco.wheelset 1\", ...)");
  Traction& tr = conditions->traction;
  for (std::size_t k = 1; k < in.columns.size(); ++k)
    tr.characteristics.push_back({in.columns[0], in.columns[k], true});
  tr.throttle_times = in.throttle_times;
  tr.throttle_positions = in.throttle_positions;
  tr.speed_scale = in.speed_scale;
  tr.force_scale = in.force_scale;
  tr.direction = in.direction;
  tr.of_wheel_speed = in.of_wheel_speed;
  tr.control = {in.pi_control, in.gain, in.integral_gain, in.start_torque};
  if (in.pi_control && s.speed_controlled())
    throw InputError(s.file.string(), "traction.control", "the PI speed control needs run.speed_mode = \"neutral\"");
  tr.wheelsets = WheelsetFrames(s, model, in.wheelsets, in.frames, "traction");
}

void AddCouplers(const Scenario& s, const VehicleModel& model, RunConditions* conditions) {
  for (const CouplerInput& c : s.couplers) {
    ExternalForce e;
    e.name = c.name;
    e.body = BodyIndex(model, c.body, s, "coupler.body");
    e.point = c.point;
    e.of_distance = c.of_distance;
    e.sign = c.sign;
    Curve* comp[3] = {&e.x, &e.y, &e.z};
    for (std::size_t k = 0; k < 3; ++k) {
      comp[k]->x = c.history[k][0];
      comp[k]->y = c.history[k][1];
      comp[k]->hold = true;
    }
    conditions->external.push_back(e);
  }
}

// The stretch of track a run of `model` covers (m): from its rearmost body's
// start to its foremost body's end (track.start, the distance run, the bodies'
// positions)
struct RunSpan {
  double from = 0, to = 0;
};
RunSpan SpanOf(const Scenario& s, const VehicleModel& m) {
  double lo = 0.0, hi = 0.0;
  for (const BodyDef& b : m.bodies) {
    lo = std::min(lo, b.position.x());
    hi = std::max(hi, b.position.x());
  }
  const double run = s.profile ? s.profile->At(s.duration).s : s.speed * s.duration;
  return {s.track_start + lo, s.track_start + run + hi};
}

// The table must reach what the track asks of it: on a gauge widened by w, a
// wheelset in flange contact with one rail sets its other wheel w further
// over its own rail than on a nominal gauge. Refused here, naming the
// widening and the dy range to rebuild the table with, instead of a stop
// "beyond the table" in the middle of the run (Vehicle 1 at 30 m/s into
// R 1000 m with 20 mm of widening stopped at 1.7 s on the default +-16 mm).
void CheckTableReach(const Scenario& s, const VehicleDynamics& v, const WheelsetTables& tables) {
  const VehicleModel& m = v.model();
  const RunSpan span = SpanOf(s, m);
  const TrackGeometry& g = v.track().geometry;
  double widest = 0.0, at = 0.0;
  for (double q = span.from; q <= span.to + 1e-9; q += 0.5)
    if (const double w = g.At(q).widening; w > widest) widest = w, at = q;
  if (!(widest > 0.0)) return;
  for (std::size_t k = 0; k < m.Wheelsets().size(); ++k) {
    const ContactTable& table = tables.Of(k);
    const ContactTableData& d = table.data();
    for (const WheelSide flanging : {WheelSide::kLeft, WheelSide::kRight}) {
      double dy_star = 0.0;
      if (!table.CriticalOffset(flanging, 0.0, &dy_star)) continue;
      // the flanging wheel at its two-point contact, the other w further over its rail
      const double c = d.side[static_cast<std::size_t>(flanging)].scr_scw_m - dy_star;
      const TableExitAt e =
          flanging == WheelSide::kLeft ? ExitOf(table, c, c + widest) : ExitOf(table, -c - widest, -c);
      if (e.exit == TableExit::kInside) continue;
      // the other wheel leaves the table's field side: the table's --dy-max
      // (the flange side cannot reach further than the wheel's climb)
      const double need = std::ceil(std::abs(e.table_dy) * 1e3 + 2.0);  // mm, with 2 mm to spare
      throw InputError(tables.PathOf(k).string(), "",
                       "the track widens the gauge by up to " + FormatNumber(widest * 1e3, 3) +
                           " mm (at s = " + FormatNumber(at, 6) + " m): with wheelset " + std::to_string(k + 1) +
                           " in flange contact on the " + (flanging == WheelSide::kLeft ? "left" : "right") +
                           " rail its other wheel sits at dy = " + FormatNumber(e.table_dy * 1e3, 3) +
                           " mm, beyond this table's " + FormatNumber(e.reach * 1e3, 3) +
                           " mm; build the table with --dy-max " + FormatNumber(need) + " (flange contact-table)");
    }
  }
}

}  // namespace

VehicleModel BuildVehicleModel(const Scenario& s, const WheelsetTables& tables) {
  const ContactTable& table = tables.common();
  VehicleModel model;
  switch (s.vehicle) {
    case VehicleKind::kTrain:
      return BuildTrainModel(s, tables);
    case VehicleKind::kFile:
      model = ReadVehicleFile(s.vehicle_file, s.vehicle_parameters);
      break;
    case VehicleKind::kManchesterVehicle1:
      model = ManchesterVehicle1();
      break;
    case VehicleKind::kWheelset:
      model = WheelsetModel(s, table);
      break;
  }
  if (!s.wheel_profile.empty()) model.wheel_profile = s.wheel_profile;
  if (!s.rail_profile.empty()) model.rail_profile = s.rail_profile;
  if (const std::string why = TableMismatch(model, table); !why.empty())
    throw InputError(s.table.string(), "",
                     why +
                         " (a table for the vehicle's profiles, or vehicle.wheel_profile / "
                         "vehicle.rail_profile in the scenario to run it on this one)");
  if (const std::string why = tables.Mismatch(model); !why.empty())
    throw InputError(s.file.string(), "contact.wheelset_tables", why);
  return model;
}

RunConditions BuildRunConditions(const Scenario& s, const VehicleModel& model, const WheelsetTables& tables) {
  RunConditions c;
  c.frame = s.profile ? *s.profile : SpeedProfile(s.speed);
  c.contact = s.contact;
  c.block_wheelsets = s.block_wheelsets;
  for (const InitialValue& f : s.fixed) c.fixed.push_back({BodyIndex(model, f.body, s, "initial.fixed"), f.coordinate});
  std::vector<double> r0;
  for (std::size_t k = 0; k < model.Wheelsets().size(); ++k) r0.push_back(tables.Of(k).data().r0_m);
  AddWheelForms(s, r0, &c);
  AddCouplers(s, model, &c);
  AddBrakes(s, model, &c);
  AddTraction(s, model, &c);
  if (s.speed_controlled()) {
    double mass = 0.0;
    for (const BodyDef& b : model.bodies) mass += b.mass;
    c.controller.gain = s.controller_gain >= 0.0 ? s.controller_gain : 2.0 * mass;
    if (!s.controller_body.empty()) c.controller.body = BodyIndex(model, s.controller_body, s, "run.controller_body");
    c.controller.point = s.controller_point;
  } else if (!s.controller_body.empty() || s.controller_point) {
    throw InputError(s.file.string(), "run.controller_body",
                     "a controller body or point needs run.speed_mode = \"controller\" or \"profile\"");
  }
  return c;
}

TrackInput LoadTrack(const Scenario& s, const VehicleModel& m) {
  TrackInput in;
  in.start = s.track_start;
  try {
    if (!s.track_file.empty()) {
      const TrackFileData t = ReadTrackFile(s.track_file);
      in.geometry = TrackGeometry::FromFile(t);
      if (s.track_friction) in.friction = FrictionOfTrack(t);
    }
    if (s.inline_curve) in.geometry = TrackGeometry::FromCurve(s.curve);
    if (s.inline_grade) in.geometry = TrackGeometry::FromGrade(s.grade);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.track_file.string(), "", e.what());
  }
  const RunSpan span = SpanOf(s, m);
  const double from = span.from, to = span.to;
  auto covers = [&](double a, double b, const std::string& what, const std::string& where) {
    if (from < a - 1e-9 || to > b + 1e-9)
      throw InputError(where, "",
                       what + " covers s = " + FormatNumber(a) + " .. " + FormatNumber(b) +
                           " m but the run needs s = " + FormatNumber(from) + " .. " + FormatNumber(to) +
                           " m (track.start, run.speed, run.duration)");
  };
  if (!s.track_file.empty()) covers(in.geometry.start(), in.geometry.end(), "the track", s.track_file.string());
  if (s.inline_curve || s.inline_grade)
    covers(in.geometry.start(), in.geometry.end(), "the inline track", s.file.string());
  if (!s.rail_stiffness_file.empty()) in.stiffness = ReadRailStiffnessFile(s.rail_stiffness_file);
  if (!s.rail_tables.empty()) {
    if (!s.wheelset_tables.empty())
      throw InputError(s.file.string(), "track.rail_tables",
                       "rail profiles along the track are for the run's one table: not with contact.wheelset_tables");
    in.rail_tables = RailTables::Read(s.rail_tables, s.jump_limit);
  }
  if (!s.friction_file.empty())
    in.friction =
        ReadRailFrictionFile(s.friction_file, s.friction_of_time ? RailFriction::kTime : RailFriction::kDistance);
  in.motion = s.rail_motion;
  in.programmed = s.track_stiffness;
  if (!s.irregularity_file.empty()) {
    try {
      in.irregularities = s.irregularity_ramp
                              ? RailIrregularities(ReadIrregularityFile(s.irregularity_file), s.irregularity_scale,
                                                   s.irregularity_ramp_zero, s.irregularity_ramp_length)
                              : RailIrregularities(ReadIrregularityFile(s.irregularity_file), s.irregularity_scale);
    } catch (const std::invalid_argument& e) {
      throw InputError(s.irregularity_file.string(), "", e.what());
    }
    covers(in.irregularities.start(), in.irregularities.end(), "the irregularity file", s.irregularity_file.string());
  }
  return in;
}

RunSetup SetUpRun(const Scenario& s) {
  RunSetup setup;
  setup.tables = std::make_unique<WheelsetTables>(s);
  const VehicleModel model = BuildVehicleModel(s, *setup.tables);
  RunConditions conditions = BuildRunConditions(s, model, *setup.tables);
  try {
    setup.dynamics =
        std::make_unique<VehicleDynamics>(model, std::move(conditions), setup.tables->For(model), LoadTrack(s, model));
  } catch (const std::invalid_argument& e) {
    throw InputError(s.file.string(), "", e.what());
  }
  const VehicleDynamics& v = *setup.dynamics;
  CheckTableReach(s, v, *setup.tables);
  const VehicleModel& m = v.model();
  const StateLayout layout = v.Layout();
  std::vector<double> x = v.InitialState();
  const std::vector<int> ws = m.Wheelsets();
  if (s.initial_state.empty()) {
    x[layout.Index(ws.front(), Coordinate::kY)] = s.initial_lateral;
    v.PlaceRailBodies(0.0, x.data());  // the inertial rail's bodies under the offset wheels
  } else {
    const SavedState saved = ReadStateFile(s.initial_state);
    if (saved.vehicle != m.name || saved.x.size() != x.size())
      throw InputError(
          s.initial_state.string(), "",
          "saved for vehicle '" + saved.vehicle + "' with " + std::to_string(saved.bodies) + " bodies and " +
              std::to_string(saved.x.size() - StateLayout::kPerBody * static_cast<std::size_t>(saved.bodies)) +
              " internal states, but this run's vehicle is '" + m.name + "' with " + std::to_string(m.bodies.size()) +
              " bodies and " + std::to_string(v.StateSize() - static_cast<int>(layout.BodyStates())) +
              " internal states" +
              (v.StateSize() > m.StateSize() ? " (its inertial rail's bodies among them: a state saved on the "
                                               "massless rail does not fit)"
                                             : ""));
    x = saved.x;
  }
  // the given initial values (over a saved state's too), then no rate in a
  // held coordinate
  for (const InitialValue& iv : s.initial_values)
    x[layout.Index(static_cast<std::size_t>(BodyIndex(model, iv.body, s, "initial")), iv.coordinate, iv.rate)] =
        iv.value;
  if (!s.initial_values.empty()) v.PlaceRailBodies(0.0, x.data());
  SetTrainSpeeds(s, v, &x);
  const std::vector<std::array<bool, 6>> held = v.conditions().Held(m);
  for (std::size_t i = 0; i < held.size(); ++i)
    for (Coordinate c : kAllCoordinates)
      if (held[i][static_cast<std::size_t>(c)]) x[layout.Index(i, c, true)] = 0.0;
  if (s.initial_state.empty()) v.SettleJoints(0.0, x.data());  // drives and gears start at their steady forces
  const RunConditions& c = v.conditions();
  setup.x0 = x;
  setup.solver = v.SolverOptions(s.solver, s.atol_rate, s.vehicle_blocks);
  for (std::size_t k = 0; k < ws.size(); ++k) {
    const ContactTable& table = setup.tables->Of(k);
    setup.limits.push_back({Limits(table, c.contact, WheelSide::kLeft), Limits(table, c.contact, WheelSide::kRight)});
  }
  const ContactTable& common = setup.tables->common();
  setup.common_limits = {Limits(common, c.contact, WheelSide::kLeft), Limits(common, c.contact, WheelSide::kRight)};
  return setup;
}

}  // namespace flange::runtime
