#include "flange/runtime/run/scenario_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <set>

#include "flange/formats/atomic_file.h"
#include "flange/formats/column_file.h"
#include "flange/formats/error.h"
#include "flange/formats/path_selection.h"
#include "flange/formats/text_fields.h"
#include "flange/formats/toml_input.h"
#include "flange/runtime/contact/friction.h"
#include "flange/runtime/vehicle/vehicle_model.h"
#include "scenario_sections.h"

namespace flange::runtime {
namespace {

using namespace scenario_file;  // the sections' shared bounds and paths

void ReadVehicle(Table v, const ScenarioPaths& paths, Scenario* s) {
  s->vehicle = v.Enum("type", VehicleKind::kWheelset,
                      {{"wheelset", VehicleKind::kWheelset},
                       {"manchester-vehicle1", VehicleKind::kManchesterVehicle1},
                       {"file", VehicleKind::kFile}});
  s->wheel_profile = v.String("wheel_profile", "");
  s->rail_profile = v.String("rail_profile", "");
  if (s->vehicle == VehicleKind::kFile) {
    if (!v.Has("file")) v.Fail("type", "vehicle.type \"file\" needs file = \"vehicle.toml\"");
    s->vehicle_file = paths.Input(v, "file");
    // every other key overrides a parameter of the vehicle file: a number
    // (kept to 17 digits) or an expression
    for (const std::string& key : v.Keys()) {
      if (key == "type" || key == "file" || key == "wheel_profile" || key == "rail_profile") continue;
      const toml::node* n = v.Node(key);
      if (n->is_number()) s->vehicle_parameters[key] = FormatNumber(v.Number(key), 17);
      else if (n->is_string()) s->vehicle_parameters[key] = v.String(key);
      else v.Fail(key, "vehicle." + key + " must be a number or an expression (a parameter of the vehicle file)");
    }
  }
  WheelsetInput& w = s->wheelset;
  if (s->vehicle == VehicleKind::kWheelset) {
    w.mass = v.Positive("mass", w.mass);
    w.ixx = v.Positive("ixx", w.ixx);
    w.iyy = v.Positive("iyy", w.iyy);
    w.izz = v.Positive("izz", w.izz);
    // the physical ranges of vehicle_model.h (a milligram wheelset ran for ever)
    int which = 0;
    if (const std::string e = MassPropertiesOutsideRange(w.mass, w.ixx, w.iyy, w.izz, &which); !e.empty())
      v.Fail(std::array{"mass", "ixx", "iyy", "izz"}[static_cast<std::size_t>(which)], "vehicle." + e);
    w.axle_load = v.NonNegative("axle_load", w.axle_load);
  }
  v.Done();
}

void ReadTrack(Table t, const ScenarioPaths& paths, Scenario* s) {
  s->track_file = paths.Input(t, "file");
  s->rail_tables = paths.Input(t, "rail_tables");
  s->track_start = t.NumberIn("start", 0.0, -kMaxLength, kMaxLength);
  s->track_friction = t.Bool("friction", false);
  if (s->track_friction && s->track_file.empty())
    t.Fail("friction", "track.friction needs track.file (a file from flange track, which carries the friction)");
  if (s->track_friction && !s->friction_file.empty())
    t.Fail("friction", "give either track.friction or contact.friction_file, not both");
  if (t.Has("radius")) {
    if (!s->track_file.empty()) t.Fail("radius", "give either track.file or an inline curve (radius ...), not both");
    SimpleCurve& c = s->curve;
    s->inline_curve = true;
    c.radius = t.NumberIn("radius", c.radius, 1.0, 1e7);
    c.cant = t.NumberIn("cant", c.cant, -0.3, 0.3);
    c.transition = t.NumberIn("transition", c.transition, 0.0, kMaxLength);
    c.length = t.NumberIn("curve_length", c.length, 0.0, kMaxLength);
    c.lead_in = t.NumberIn("lead_in", c.lead_in, 0.0, kMaxLength);
    c.lead_out = t.NumberIn("lead_out", c.lead_out, 0.0, kMaxLength);
    c.rail_distance = t.NumberIn("rail_distance", c.rail_distance, 0.5, 3.0);
    c.right = t.Enum("direction", false, {{"left", false}, {"right", true}});
    try {
      (void)TrackGeometry::FromCurve(c);
    } catch (const std::invalid_argument& e) {
      t.Fail("radius", std::string("track: ") + e.what());
    }
  }
  if (t.Has("grade_ppt")) {
    if (!s->track_file.empty() || s->inline_curve)
      t.Fail("grade_ppt", "give track.file, an inline curve or an inline grade (a curve on a grade: flange track)");
    SimpleGrade& g = s->grade;
    s->inline_grade = true;
    g.grade = t.NumberIn("grade_ppt", 0.0, -500.0, 500.0) * 1e-3;
    g.lead_in = t.NumberIn("grade_lead_in", g.lead_in, 0.0, kMaxLength);
    g.transition = t.NumberIn("grade_transition", g.transition, 0.0, kMaxLength);
    g.length = t.NumberIn("grade_length", g.length, 1.0, kMaxLength);
  }
  s->roller_rig = t.Enum("rig", false, {{"none", false}, {"rollers", true}});
  if (s->roller_rig && (!s->track_file.empty() || s->inline_curve || s->inline_grade || !s->rail_tables.empty()))
    t.Fail("rig", "a roller rig has no track: leave track.file, the inline curve or grade and rail_tables out");
  if (t.Has("roller_inertia") && !s->roller_rig)
    t.Fail("roller_inertia", "track.roller_inertia is a roller rig's (track.rig = \"rollers\")");
  s->roller_inertia = t.NumberIn("roller_inertia", 0.0, 0.0, 1e7);
  if (t.Has("rack")) {
    if (s->roller_rig) t.Fail("rack", "a roller rig has no rack");
    std::vector<RackSections::Section> sections;
    for (const std::vector<double>& r : t.Rows("rack", 2)) sections.push_back({r[0], r[1]});
    try {
      // a sprung entry piece of a few metres (representative; docs/commands/run.md)
      const double entry = t.NumberIn("rack_entry", 3.0, 1e-3, 1e3);
      s->rack = RackSections(std::move(sections), entry, t.NumberIn("rack_entry_stiffness", 1e6, 1e3, 1e12));
    } catch (const std::invalid_argument& e) {
      t.Fail("rack", std::string("track.rack: ") + e.what());
    }
  } else if (t.Has("rack_entry") || t.Has("rack_entry_stiffness")) {
    t.Fail(t.Has("rack_entry") ? "rack_entry" : "rack_entry_stiffness",
           "the rack's entry is a rack section's: give track.rack = [[from, to], ...] (m)");
  }
  t.Done();
}

void ReadIrregularities(Table t, const ScenarioPaths& paths, Scenario* s) {
  if (t.present() && !t.Has("file")) t.Fail("", "irregularities.file is required (a file from flange irregularities)");
  s->irregularity_file = paths.Input(t, "file");
  if (s->roller_rig && !s->irregularity_file.empty())
    t.Fail("file", "a roller rig's rollers are round: move them by [rail_motion] instead");
  s->irregularity_scale = t.NumberIn("scale", 1.0, 0.0, 100.0);
  s->irregularity_ramp = t.Bool("start_ramp", false);
  if (s->irregularity_ramp) {
    s->irregularity_ramp_zero = t.NumberIn("ramp_zero", s->irregularity_ramp_zero, 0.0, 1e5);
    s->irregularity_ramp_length = t.NumberIn("ramp_length", s->irregularity_ramp_length, 0.0, 1e5);
  } else if (t.Has("ramp_zero") || t.Has("ramp_length")) {
    t.Fail(t.Has("ramp_zero") ? "ramp_zero" : "ramp_length",
           "the ramp's lengths need irregularities.start_ramp = true");
  }
  t.Done();
}

void ReadCoupler(Table c, const ScenarioPaths& paths, Scenario* s) {
  CouplerInput in;
  in.name = c.String("name", "front coupler");
  in.body = c.String("body", "car body");
  in.of_distance = c.Enum("axis", false, {{"time", false}, {"distance", true}});
  in.sign = c.Bool("change_sign", false) ? -1.0 : 1.0;
  const auto point = c.Triple("point");
  if (!point) c.Fail("", "coupler.point must be [x, y, z] (m, vehicle frame)");
  in.point = Eigen::Vector3d((*point)[0], (*point)[1], (*point)[2]);
  if (!(in.point.cwiseAbs().maxCoeff() <= kMaxVehiclePoint))
    c.Fail("point", "coupler.point must lie within " + FormatNumber(kMaxVehiclePoint) + " m of the vehicle's origin");
  const char* keys[3] = {"fx", "fy", "fz"};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::filesystem::path fp = paths.Input(c, keys[k]);
    if (fp.empty()) continue;
    const std::vector<std::vector<double>> cols = ReadColumnFile(fp, 2, 1);
    in.history[k] = {cols[0], cols[1]};
  }
  for (const CouplerInput& other : s->couplers)
    if (other.name == in.name)
      c.Fail("name", "two couplers named '" + in.name + "' (each names its series in the results)");
  c.Done();
  s->couplers.push_back(in);
}

void ReadWheelForm(Table w, const ScenarioPaths& paths, Scenario* s) {
  WheelFormInput f;
  f.line = static_cast<int>(w.line());
  f.wheelset = static_cast<int>(w.Integer("wheelset", 1, 1, 1000));
  f.side =
      w.Enum("side", WheelSideChoice::kBoth,
             {{"left", WheelSideChoice::kLeft}, {"right", WheelSideChoice::kRight}, {"both", WheelSideChoice::kBoth}});
  f.type = w.Enum("type", WheelFormKind::kRound,
                  {{"round", WheelFormKind::kRound},
                   {"flat", WheelFormKind::kFlat},
                   {"rounded_flat", WheelFormKind::kRoundedFlat},
                   {"ellipse", WheelFormKind::kEllipse},
                   {"harmonic", WheelFormKind::kHarmonic},
                   {"points", WheelFormKind::kPoints}});
  f.depth = w.NumberIn("depth_mm", 0.0, 0.0, 50.0) * 1e-3;
  f.length = w.NumberIn("length_mm", 0.0, 0.0, 1000.0) * 1e-3;
  f.da = w.NumberIn("da_mm", 0.0, -50.0, 50.0) * 1e-3;
  f.db = w.NumberIn("db_mm", 0.0, -50.0, 50.0) * 1e-3;
  f.amplitude = w.NumberIn("amplitude_mm", 0.0, -50.0, 50.0) * 1e-3;
  f.humps = static_cast<int>(w.Integer("humps", 1, 1, 1000));
  f.phase = w.Number("phase_deg", 0.0) * kDeg;
  f.radius_difference = w.NumberIn("radius_difference_mm", 0.0, -50.0, 50.0) * 1e-3;
  const std::filesystem::path points = paths.Input(w, "file");
  w.Done();
  if (f.type == WheelFormKind::kPoints) {
    if (points.empty()) w.Fail("type", "wheel_form.file: a points form needs a file (degrees, mm)");
    const std::vector<std::vector<double>> cols = ReadColumnFile(points, 2, 4);
    for (std::size_t k = 0; k < cols[0].size(); ++k) {
      f.phi.push_back(cols[0][k] * kDeg);
      f.dr.push_back(cols[1][k] * 1e-3);
    }
  }
  s->wheel_forms.push_back(f);
}

void ReadRun(Table r, const ScenarioPaths& paths, Scenario* s) {
  s->speed_mode = r.Enum("speed_mode", SpeedMode::kNeutral,
                         {{"neutral", SpeedMode::kNeutral},
                          {"controller", SpeedMode::kController},
                          {"profile", SpeedMode::kProfile},
                          {"rest", SpeedMode::kRest}});
  const bool has_speed = r.Has("speed") || r.Has("speed_kmh");
  if (r.Has("speed") && r.Has("speed_kmh")) r.Fail("speed_kmh", "give run.speed or run.speed_kmh, not both");
  s->speed = r.Has("speed_kmh") ? r.NumberIn("speed_kmh", 0.0, 0.0, kMaxSpeed * 3.6) / 3.6
                                : r.NumberIn("speed", s->speed, 0.0, kMaxSpeed);
  // a speed of 1e-300 m/s is no study: it makes the distance run vanish
  // and quantities per metre (specific wear) infinite
  if (s->speed > 0.0 && s->speed < kMinSpeed) {
    const char* key = r.Has("speed_kmh") ? "speed_kmh" : "speed";
    r.Fail(key, "run." + std::string(key) + " must be 0 (at rest) or at least " +
                    (r.Has("speed_kmh") ? FormatNumber(kMinSpeed * 3.6) + " km/h" : FormatNumber(kMinSpeed) + " m/s"));
  }
  // above 100 m/s (360 km/h, beyond any service speed) a speed in m/s is
  // most likely one meant in km/h
  if (r.Has("speed") && s->speed > kLikelyKmhSpeed) {
    s->warnings.push_back(r.Place("speed") + ": run.speed = " + FormatNumber(s->speed) + " m/s is " +
                          FormatNumber(std::round(s->speed * 3.6)) + " km/h; did you mean " + FormatNumber(s->speed) +
                          " km/h = " + FormatNumber(std::round(s->speed / 3.6 * 10.0) / 10.0) +
                          " m/s (run.speed_kmh = " + FormatNumber(s->speed) + ")?");
  }
  s->duration = r.NumberIn("duration", s->duration, kMinStep, kMaxDuration);
  s->output_step = r.NumberIn("output_step", s->output_step, kMinStep, s->duration);
  if (s->duration / s->output_step > kMaxOutputs)
    r.Fail("output_step", "run.duration / run.output_step is over " + FormatNumber(kMaxOutputs) + " outputs");
  s->initial_lateral = r.NumberIn("initial_lateral", s->initial_lateral, -0.05, 0.05);
  const std::filesystem::path profile = paths.Input(r, "speed_profile");
  const bool of_distance = r.Enum("speed_profile_axis", false, {{"time", false}, {"distance", true}});
  const double per = r.Enum("speed_profile_units", 1.0, {{"m/s", 1.0}, {"km/h", 3.6}});
  if ((s->speed_mode == SpeedMode::kProfile) != !profile.empty())
    r.Fail("speed_profile", "run.speed_mode = \"profile\" and a run.speed_profile file go together");
  if (!profile.empty()) {
    if (has_speed) r.Fail("speed", "the speed profile sets the speed; leave run.speed out");
    std::vector<std::vector<double>> c = ReadColumnFile(profile, 2);
    for (double& v : c[1]) {
      v /= per;
      if (!(v >= 0.0 && v <= kMaxSpeed))
        throw InputError(profile.string(), "",
                         "speeds must be in [0, " + FormatNumber(kMaxSpeed) + "] m/s, got " + FormatNumber(v));
    }
    try {
      s->profile = of_distance ? SpeedProfile::OverDistance(c[0], c[1]) : SpeedProfile::OverTime(c[0], c[1]);
    } catch (const std::invalid_argument& e) {
      throw InputError(profile.string(), "", e.what());
    }
    s->speed = c[1].front();
  }
  if (s->rest()) {
    if (has_speed) r.Fail("speed", "run.speed_mode = \"rest\" runs at v = 0; leave the speed out");
    s->speed = 0.0;
  }
  s->block_wheelsets = r.Bool("block_wheelsets", s->rest());
  // a run at rest ends when it settles, unless rails moving in time drive it
  s->settle_energy = r.NonNegative("settle_energy", s->rest() && !s->rail_motion.over_time() ? 1e-3 : 0.0);
  s->settle_time = r.NumberIn("settle_time", s->settle_time, kMinStep, kMaxDuration);
  s->save_state = paths.Output(r, "save_state");
  s->initial_state = paths.Input(r, "initial_state");
  s->controller_gain = r.NonNegative("controller_gain", s->controller_gain);
  s->controller_stiffness = r.NonNegative("controller_stiffness", s->controller_stiffness);
  if (s->roller_rig && s->speed_mode != SpeedMode::kController)
    r.Fail("speed_mode",
           "a vehicle on rollers needs run.speed_mode = \"controller\": its spring "
           "(run.controller_stiffness) ties the vehicle to the rig, which it would roll off");
  s->controller_body = r.String("controller_body", "");
  if (const auto p = r.Triple("controller_point")) s->controller_point = Eigen::Vector3d((*p)[0], (*p)[1], (*p)[2]);
  r.Done();
}

void ReadSolver(Table t, Scenario* s) {
  IntegratorOptions& o = s->solver;
  o.method = t.Enum("method", IntegratorOptions::kBdf,
                    {{"bdf", IntegratorOptions::kBdf},
                     {"adams", IntegratorOptions::kAdams},
                     {"explicit", IntegratorOptions::kExplicit}});
  o.layout = t.Enum("jacobian", IntegratorOptions::kDense,
                    {{"dense", IntegratorOptions::kDense},
                     {"banded", IntegratorOptions::kBanded},
                     {"block-diagonal", IntegratorOptions::kBlockDiagonal},
                     {"per-vehicle", IntegratorOptions::kBlockDiagonal}});
  // a train's Newton matrix per vehicle unless another is asked for
  s->vehicle_blocks = t.Has("jacobian") ? t.String("jacobian") == "per-vehicle" : s->vehicle == VehicleKind::kTrain;
  if (s->vehicle_blocks && s->vehicle != VehicleKind::kTrain)
    t.Fail("jacobian", "solver.jacobian = \"per-vehicle\" is for a train ([[train]])");
  if (s->vehicle_blocks) o.layout = IntegratorOptions::kBlockDiagonal;
  // a train's vehicles on their own integrators unless asked otherwise
  s->partition_vehicles = t.Enum("partition", s->vehicle == VehicleKind::kTrain, {{"none", false}, {"vehicles", true}});
  if (s->partition_vehicles && s->vehicle != VehicleKind::kTrain)
    t.Fail("partition", "solver.partition = \"vehicles\" is for a train ([[train]])");
  o.jacobian_every = static_cast<long>(t.Integer("jacobian_every", o.jacobian_every, 1, 1000000));
  o.max_order = static_cast<int>(t.Integer("max_order", 0, 0, o.method == IntegratorOptions::kAdams ? 12 : 5));
  o.stability_limit_detection = t.Bool("stability_limit_detection", o.stability_limit_detection);
  o.rtol = t.NumberIn("rtol", o.rtol, 1e-14, 1.0);
  o.atol = t.NumberIn("atol", o.atol, 1e-16, 1.0);
  s->atol_rate = t.NumberIn("atol_rate", o.atol, 1e-16, 1.0);
  // the inertial rail's bodies move by the wheels' Hertz approach (tens of
  // um): 1e-8 m moves a contact's normal force by about 15 N (c_c 1.5e9 N/m)
  s->atol_rail = t.NumberIn("atol_rail", std::min(o.atol, Scenario::kRailAtol), 1e-16, 1.0);
  s->atol_rail_rate = t.NumberIn("atol_rail_rate", std::min(s->atol_rate, Scenario::kRailAtolRate), 1e-16, 1.0);
  for (const char* key : {"atol_rail", "atol_rail_rate"})
    if (t.Has(key) && s->contact.rail_model != RailModel::kInertial)
      s->warnings.push_back(t.Place(key) + ": solver." + key +
                            " is for the inertial rail's bodies (contact.rail = \"inertial\"); this run's rail is "
                            "massless and has none");
  o.max_step = t.NumberIn("max_step", o.max_step, 0.0, kMaxDuration);
  if (o.max_step > 0.0 && o.max_step < kMinStep)
    t.Fail("max_step", "solver.max_step must be 0 (no limit) or at least " + FormatNumber(kMinStep) + " s");
  t.Done();
}

void ReadOutput(Table t, const ScenarioPaths& paths, Scenario* s) {
  s->output_variables = t.Strings("variables");
  s->output_exclude = t.Strings("exclude");
  for (const char* key : {"variables", "exclude"}) {
    const std::string problem = h5::PathSelection::Problem(key[0] == 'v' ? s->output_variables : s->output_exclude);
    if (!problem.empty()) t.Fail(key, "output." + std::string(key) + ": " + problem);
  }
  if (t.Has("variables") && s->output_variables.empty())
    t.Fail("variables", "output.variables is empty: list the series to keep, or leave the key out to keep all");
  s->output_precision = t.Choice("precision", s->output_precision, {"auto", "float64", "float32"});
  s->output_deflate = static_cast<int>(t.Integer("compression", s->output_deflate, 0, 9));
  s->output_digits = static_cast<int>(t.Integer("digits", s->output_digits, 0, 16));
  s->in_train_forces = paths.Output(t, "in_train_forces");
  if (!s->in_train_forces.empty() && s->vehicle != VehicleKind::kTrain)
    t.Fail("in_train_forces", "output.in_train_forces writes a train's coupling forces ([[train]])");
  t.Done();
}

}  // namespace

const char* VehicleKindName(VehicleKind k) {
  switch (k) {
    case VehicleKind::kWheelset:
      return "wheelset";
    case VehicleKind::kManchesterVehicle1:
      return "manchester-vehicle1";
    case VehicleKind::kFile:
      return "file";
    case VehicleKind::kTrain:
      return "train";
  }
  return "?";
}

std::vector<std::filesystem::path> Scenario::Inputs() const {
  std::vector<std::filesystem::path> in = {file,          table,      vehicle_file,      rail_stiffness_file,
                                           friction_file, track_file, irregularity_file, initial_state,
                                           rail_tables};
  in.insert(in.end(), wheelset_tables.begin(), wheelset_tables.end());
  for (const TrainVehicleInput& v : train) in.insert(in.end(), {v.file, v.table});
  std::erase_if(in, [](const std::filesystem::path& p) { return p.empty(); });
  return in;
}

Scenario ReadScenario(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  Scenario s;
  s.file = path;
  s.text = ReadTextFile(path);
  toml_input::Document doc(path, s.text);
  // a key given on the command line replaces the file's alternative to it
  // (--set run.speed_kmh=120 over a file's run.speed)
  for (const std::string& o : overrides)
    for (const auto& [given, other] : {std::pair{"run.speed_kmh=", "speed"}, std::pair{"run.speed=", "speed_kmh"}})
      if (o.rfind(given, 0) == 0)
        if (toml::table* run = doc.root()["run"].as_table()) run->erase(other);
  ScenarioPaths paths{path.parent_path(), toml_input::ApplyOverrides(&doc, overrides)};
  Table root = doc.Root();
  ReadTrainSections(root.Sections("train"), root.Sections("coupling"), paths, &s);
  if (s.vehicle == VehicleKind::kTrain) {
    if (Table v = root.Section("vehicle"); v.present())
      v.Fail("", "a train's vehicles are its [[train]] tables: leave [vehicle] out");
  } else {
    ReadVehicle(root.Section("vehicle"), paths, &s);
  }
  ReadContactSection(root.Section("contact"), paths, &s);
  ReadTrack(root.Section("track"), paths, &s);
  ReadIrregularities(root.Section("irregularities"), paths, &s);
  ReadRailMotionSection(root.Section("rail_motion"), paths, &s);
  ReadTrackStiffnessSection(root.Section("track_stiffness"), &s);
  for (Table& c : root.Sections("coupler")) ReadCoupler(c, paths, &s);
  ReadBrakesSection(root.Section("brakes"), paths, &s);
  ReadTractionSection(root.Section("traction"), paths, &s);
  for (Table& w : root.Sections("wheel_form")) ReadWheelForm(w, paths, &s);
  ReadRun(root.Section("run"), paths, &s);
  ReadInitialSection(root.Section("initial"), &s);
  ReadSolver(root.Section("solver"), &s);
  ReadOutput(root.Section("output"), paths, &s);
  root.Done();
  return s;
}

}  // namespace flange::runtime
