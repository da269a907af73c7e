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

// the vehicle's body named `name`, or an InputError for the scenario key
int ScenarioBody(const VehicleModel& model, const std::string& name, const Scenario& s, const char* key) {
  const auto it =
      std::find_if(model.bodies.begin(), model.bodies.end(), [&](const BodyDef& b) { return b.name == name; });
  if (it == model.bodies.end()) throw InputError(s.file.string(), key, "no body '" + name + "' in the vehicle");
  return static_cast<int>(it - model.bodies.begin());
}

namespace {

// the state of the coordinate of the joint named in [initial]
int JointState(const VehicleModel& m, const JointSystem& joints, const std::string& name, const Scenario& s) {
  const auto it = std::find_if(m.joints.begin(), m.joints.end(), [&](const Joint& j) { return j.name == name; });
  if (it == m.joints.end()) throw InputError(s.file.string(), "initial", "no joint '" + name + "' in the vehicle");
  const int q = joints.StateOf(static_cast<std::size_t>(it - m.joints.begin()));
  if (q < 0) throw InputError(s.file.string(), "initial", "joint '" + name + "' is fixed: it has no coordinate");
  return q;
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
  if (s.contact.normal_model == NormalModel::kKikPiotrowski) {
    if (s.contact.rail_model != RailModel::kInertial)
      throw InputError(s.file.string(), "contact.normal", "\"kik-piotrowski\" needs contact.rail = \"inertial\"");
    if (!s.rail_tables.empty() || !s.wheelset_tables.empty())
      throw InputError(
          s.file.string(), "contact.normal",
          "\"kik-piotrowski\" takes the run's one table (no track.rail_tables or contact.wheelset_tables)");
    if (table.data().side[0].multipoint.points == 0 || table.data().side[1].multipoint.points == 0)
      throw InputError(s.table.string(), "contact.normal",
                       "\"kik-piotrowski\" needs multi-point data in the table: build it with flange contact-table "
                       "--multipoint N");
  }
  return model;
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
  if (!s.rack.everywhere()) {
    if (std::none_of(m.gears.begin(), m.gears.end(), [](const Gear& g) { return g.rack; }))
      throw InputError(s.file.string(), "track.rack",
                       "the track's rack sections need a vehicle with a rack pinion ([[rack]] in its file)");
    in.rack = s.rack;
  }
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
  std::vector<int> given_joints;  // their coordinates' states, kept by the settling below
  for (const InitialValue& iv : s.initial_values) {
    if (iv.joint) {
      const int q = JointState(m, v.joints(), iv.body, s);
      given_joints.push_back(q);
      x[static_cast<std::size_t>(q + (iv.rate ? 1 : 0))] = iv.value;
      continue;
    }
    const int i = ScenarioBody(model, iv.body, s, "initial");
    if (v.joints().Jointed(i))
      throw InputError(s.file.string(), "initial",
                       "body '" + iv.body + "' hangs on a joint: set its joint's JOINT.coordinate instead");
    x[layout.Index(static_cast<std::size_t>(i), iv.coordinate, iv.rate)] = iv.value;
  }
  if (!s.initial_values.empty()) v.PlaceRailBodies(0.0, x.data());
  SetTrainSpeeds(s, v, &x);
  const std::vector<std::array<bool, 6>> held = v.conditions().Held(m);
  for (std::size_t i = 0; i < held.size(); ++i)
    for (Coordinate c : kAllCoordinates)
      if (held[i][static_cast<std::size_t>(c)]) x[layout.Index(i, c, true)] = 0.0;
  // drives and gears start at their steady forces, the joints given at their values
  if (s.initial_state.empty()) v.SettleJoints(0.0, x.data(), given_joints);
  const RunConditions& c = v.conditions();
  setup.x0 = x;
  setup.solver = v.SolverOptions(s.solver, s.atol_rate, s.vehicle_blocks, {s.atol_rail, s.atol_rail_rate});
  for (std::size_t k = 0; k < ws.size(); ++k) {
    const ContactTable& table = setup.tables->Of(k);
    setup.limits.push_back({Limits(table, c.contact, WheelSide::kLeft), Limits(table, c.contact, WheelSide::kRight)});
  }
  const ContactTable& common = setup.tables->common();
  setup.common_limits = {Limits(common, c.contact, WheelSide::kLeft), Limits(common, c.contact, WheelSide::kRight)};
  return setup;
}

}  // namespace flange::runtime
