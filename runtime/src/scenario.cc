#include "flange/runtime/scenario.h"

#include "run_results.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <chrono>
#include <functional>
#include <cmath>
#include <memory>
#include <numbers>
#include <set>

#include <unistd.h>

#include "flange/formats/atomic_file.h"
#include "flange/formats/column_file.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/irregularity_file.h"
#include "flange/formats/track_file.h"
#include "flange/formats/text_fields.h"
#include "flange/runtime/vehicle.h"
#include "flange/runtime/state_file.h"
#include "flange/runtime/vehicle_file.h"

namespace flange::runtime {
namespace {

struct Reader {
  std::string file;
  const toml::table* t = nullptr;
  std::string section;
  std::set<std::string> used;
  double Num(const char* key, double fallback) {
    used.insert(key);
    const toml::node* n = t ? t->get(key) : nullptr;
    if (!n) return fallback;
    if (auto v = n->value<double>()) return *v;
    throw InputError(file, AtLine(n->source().begin.line), section + "." + key + " must be a number");
  }
  std::string Str(const char* key, const std::string& fallback) {
    used.insert(key);
    const toml::node* n = t ? t->get(key) : nullptr;
    if (!n) return fallback;
    if (auto v = n->value<std::string>()) return *v;
    throw InputError(file, AtLine(n->source().begin.line), section + "." + key + " must be a string");
  }
  bool Bool(const char* key, bool fallback) {
    used.insert(key);
    const toml::node* n = t ? t->get(key) : nullptr;
    if (!n) return fallback;
    if (auto v = n->value<bool>()) return *v;
    throw InputError(file, AtLine(n->source().begin.line), section + "." + key + " must be true or false");
  }
  // [x, y, z] (m, vehicle frame); none: fallback
  std::optional<Eigen::Vector3d> Point(const char* key, std::optional<Eigen::Vector3d> fallback = {}) {
    used.insert(key);
    const toml::node* n = t ? t->get(key) : nullptr;
    if (!n) return fallback;
    const toml::array* a = n->as_array();
    Eigen::Vector3d p;
    for (std::size_t k = 0; a && a->size() == 3 && k < 3; ++k) {
      const auto v = (*a)[k].value<double>();
      if (!v) break;
      p[static_cast<Eigen::Index>(k)] = *v;
      if (k == 2) return p;
    }
    throw InputError(file, AtLine(n->source().begin.line), section + "." + key + " must be [x, y, z] (m, vehicle frame)");
  }
  void Done() {
    if (!t) return;
    for (const auto& [k, v] : *t)
      if (!used.count(std::string(k.str())))
        throw InputError(file, AtLine(v.source().begin.line), "unknown key " + section + "." + std::string(k.str()));
  }
};

void Positive(const std::string& file, const std::string& what, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(file, "", what + " must be positive, got " + std::to_string(v));
}

}  // namespace

Scenario ReadScenario(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  Scenario s;
  s.file = path;
  const std::string file = path.string();
  s.text = ReadTextFile(path);
  toml::table root;
  try {
    root = toml::parse(s.text, file);
  } catch (const toml::parse_error& e) {
    throw InputError(file, AtLine(e.source().begin.line), std::string(e.description()));
  }
  // --set section.key=value overrides (numbers or strings); paths given on
  // the command line are relative to the working directory, paths in the
  // file relative to the file
  std::set<std::string> from_command_line;
  for (const std::string& o : overrides) {
    const std::size_t eq = o.find('='), dot = o.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq)
      throw InputError("<command line>", "--set", "expected section.key=value, got '" + o + "'");
    const std::string sec = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1), val = o.substr(eq + 1);
    if (root.contains(sec) && !root[sec].is_table())
      throw InputError("<command line>", "--set", "'" + sec + "' is a list of tables ([[" + sec +
                                                      "]]); --set cannot reach its entries, edit the scenario");
    toml::table* t = root[sec].as_table();
    if (!t) {
      root.insert(sec, toml::table{});
      t = root[sec].as_table();
    }
    from_command_line.insert(sec + "." + key);
    if (const auto num = ParseNumber(val)) {
      t->insert_or_assign(key, *num);
    } else if (val == "true" || val == "false") {
      t->insert_or_assign(key, val == "true");
    } else if (!val.empty() && val.front() == '[') {
      // an array, e.g. run.controller_point=[0,0,2], in TOML's syntax
      toml::table parsed;
      try {
        parsed = toml::parse("v = " + val);
      } catch (const toml::parse_error&) {
        throw InputError("<command line>", "--set", "'" + val + "' is not a TOML array, in '" + o + "'");
      }
      t->insert_or_assign(key, *parsed["v"].as_array());
    } else {
      t->insert_or_assign(key, val);
    }
  }
  auto resolve = [&](const std::string& key, const std::string& p) {
    const std::filesystem::path fp(p);
    return fp.is_relative() && !from_command_line.count(key) ? path.parent_path() / fp : fp;
  };
  for (const auto& [k, v] : root) {
    const std::string name(k.str());
    if (name != "vehicle" && name != "contact" && name != "run" && name != "solver" && name != "track" &&
        name != "irregularities" && name != "coupler" && name != "wheel_form")
      throw InputError(file, AtLine(v.source().begin.line),
                       "unknown section [" + name +
                           "] (expected vehicle, contact, track, irregularities, run, solver, [[coupler]], [[wheel_form]])");
  }
  Reader veh{file, root["vehicle"].as_table(), "vehicle", {}};
  s.vehicle = veh.Str("type", "wheelset");
  if (s.vehicle != "wheelset" && s.vehicle != "manchester-vehicle1" && s.vehicle != "file")
    throw InputError(file, "vehicle.type",
                     "expected \"wheelset\", \"manchester-vehicle1\" or \"file\", got '" + s.vehicle + "'");
  // the profiles this run's vehicle runs on, instead of those its file names
  s.wheel_profile = veh.Str("wheel_profile", "");
  s.rail_profile = veh.Str("rail_profile", "");
  if (s.vehicle == "wheelset" && (!s.wheel_profile.empty() || !s.rail_profile.empty()))
    throw InputError(file, "vehicle.wheel_profile", "profile names are checked for vehicles (type \"file\" or \"manchester-vehicle1\")");
  if (s.vehicle == "file") {
    const std::string vf = veh.Str("file", "");
    if (vf.empty()) throw InputError(file, "vehicle.file", "type \"file\" needs file = \"vehicle.toml\"");
    s.vehicle_file = resolve("vehicle.file", vf);
    if (!std::filesystem::exists(s.vehicle_file))
      throw InputError(file, "vehicle.file", "no such file: " + s.vehicle_file.string());
    // every other key overrides a parameter of the vehicle file
    if (const toml::table* vt = root["vehicle"].as_table())
      for (const auto& [k, v] : *vt) {
        const std::string key(k.str());
        if (key == "type" || key == "file" || key == "wheel_profile" || key == "rail_profile") continue;
        if (auto d = v.value<double>()) {
          s.vehicle_parameters[key] = FormatNumber(*d, 17);
        } else if (auto t = v.value<std::string>()) {
          s.vehicle_parameters[key] = *t;
        } else {
          throw InputError(file, AtLine(v.source().begin.line), "vehicle." + key + " must be a number or an expression");
        }
        veh.used.insert(key);
      }
  }
  WheelsetParameters& w = s.wheelset;
  if (s.vehicle == "wheelset") {
    w.mass = veh.Num("mass", w.mass);
    w.ixx = veh.Num("ixx", w.ixx);
    w.iyy = veh.Num("iyy", w.iyy);
    w.izz = veh.Num("izz", w.izz);
    w.axle_load = veh.Num("axle_load", w.axle_load);
  }
  veh.Done();
  for (auto [what, v] : {std::pair{"vehicle.mass", w.mass}, {"vehicle.ixx", w.ixx}, {"vehicle.iyy", w.iyy}, {"vehicle.izz", w.izz}})
    Positive(file, what, v);
  if (!(w.axle_load >= 0.0)) throw InputError(file, "", "vehicle.axle_load must be >= 0");

  Reader con{file, root["contact"].as_table(), "contact", {}};
  const std::string table = con.Str("table", "");
  if (table.empty()) throw InputError(file, "", "contact.table is required (a file from flange contact-table)");
  s.table = resolve("contact.table", table);
  if (!std::filesystem::exists(s.table)) throw InputError(file, "contact.table", "no such file: " + s.table.string());
  const std::string model = con.Str("creep_model", "kalker");
  if (model == "kalker") w.contact.creep_model = CreepModel::kLinearKalker;
  else if (model == "fastsim") w.contact.creep_model = CreepModel::kFastsim;
  else if (model == "polach") w.contact.creep_model = CreepModel::kPolach;
  else if (model == "mueller") w.contact.creep_model = CreepModel::kMueller;
  else if (model == "minov") w.contact.creep_model = CreepModel::kMinov;
  else throw InputError(file, "contact.creep_model", "expected kalker, fastsim, polach, mueller or minov, got '" + model + "'");
  w.contact.mueller_exponent = con.Num("mueller_m", w.contact.mueller_exponent);
  w.contact.polach.spin = con.Bool("polach_spin", w.contact.polach.spin);
  w.contact.shear_yield = con.Num("shear_yield", w.contact.shear_yield);
  Positive(file, "contact.shear_yield", w.contact.shear_yield);
  w.contact.polach.k_a = con.Num("polach_ka", w.contact.polach.k_a);
  w.contact.polach.k_s = con.Num("polach_ks", w.contact.polach.k_s);
  Positive(file, "contact.polach_ka", w.contact.polach.k_a);
  Positive(file, "contact.polach_ks", w.contact.polach.k_s);
  Positive(file, "contact.mueller_m", w.contact.mueller_exponent);
  {
    FrictionLaw& f = w.contact.friction;
    const std::string preset = con.Str("friction_preset", "");
    if (!preset.empty()) {
      try {
        const FrictionPreset& fp = FindFrictionPreset(preset);
        f.a = fp.a;
        f.b = fp.b;
      } catch (const std::invalid_argument& e) {
        throw InputError(file, "contact.friction_preset", e.what());
      }
    }
    f.running = con.Num("friction", f.running);
    f.side = con.Num("friction_side", f.running);
    f.angle_from = con.Num("friction_angle_from_deg", f.angle_from * 180.0 / 3.141592653589793) * 3.141592653589793 / 180.0;
    f.angle_to = con.Num("friction_angle_to_deg", f.angle_to * 180.0 / 3.141592653589793) * 3.141592653589793 / 180.0;
    std::string why;
    if (!f.IsValid(&why)) throw InputError(file, "contact", why);
  }
  w.contact.rail_vertical_stiffness = con.Num("rail_vertical_stiffness", w.contact.rail_vertical_stiffness);
  w.contact.rail_vertical_damping = con.Num("rail_vertical_damping", w.contact.rail_vertical_damping);
  w.contact.rail_lateral_stiffness = con.Num("rail_lateral_stiffness", w.contact.rail_lateral_stiffness);
  w.contact.rail_lateral_damping = con.Num("rail_lateral_damping", w.contact.rail_lateral_damping);
  // an input file that only vehicle runs read (empty: none given)
  auto vehicle_file = [&](const char* key, const char* what) {
    const std::string name = con.Str(key, "");
    if (name.empty()) return std::filesystem::path();
    const std::string where = std::string("contact.") + key;
    const std::filesystem::path p = resolve(where, name);
    if (!std::filesystem::exists(p)) throw InputError(file, where, "no such file: " + p.string());
    if (s.vehicle == "wheelset") throw InputError(file, where, std::string(what) + " needs a vehicle run (vehicle.type)");
    return p;
  };
  s.rail_stiffness_file = vehicle_file("rail_stiffness_file", "stiffness along the track");
  s.friction_file = vehicle_file("friction_file", "friction along the track or in time");
  const std::string friction_axis = con.Str("friction_axis", "distance");
  if (friction_axis != "distance" && friction_axis != "time")
    throw InputError(file, "contact.friction_axis", "expected distance or time, got '" + friction_axis + "'");
  s.friction_of_time = friction_axis == "time";
  if (!(w.contact.rail_lateral_damping >= 0.0)) throw InputError(file, "contact.rail_lateral_damping", "must be >= 0");
  w.contact.rail_outer_passes = static_cast<int>(con.Num("rail_outer_passes", w.contact.rail_outer_passes));
  w.contact.jacobian_outer_passes = static_cast<int>(con.Num("jacobian_outer_passes", w.contact.jacobian_outer_passes));
  w.contact.fastsim.strips = static_cast<int>(con.Num("fastsim_strips", w.contact.fastsim.strips));
  w.contact.fastsim.elements = static_cast<int>(con.Num("fastsim_elements", w.contact.fastsim.elements));
  w.contact.creep_speed_min = con.Num("creep_speed_min", w.contact.creep_speed_min);
  s.jump_limit = con.Num("jump_limit", s.jump_limit);
  Positive(file, "contact.jump_limit", s.jump_limit);
  con.Done();
  Positive(file, "contact.rail_vertical_stiffness", w.contact.rail_vertical_stiffness);
  Positive(file, "contact.rail_lateral_stiffness", w.contact.rail_lateral_stiffness);
  Positive(file, "contact.rail_outer_passes", w.contact.rail_outer_passes);
  Positive(file, "contact.jacobian_outer_passes", w.contact.jacobian_outer_passes);

  Reader trk{file, root["track"].as_table(), "track", {}};
  const std::string track_file = trk.Str("file", "");
  s.track_start = trk.Num("start", 0.0);
  if (!track_file.empty()) {
    s.track_file = resolve("track.file", track_file);
    if (!std::filesystem::exists(s.track_file)) throw InputError(file, "track.file", "no such file: " + s.track_file.string());
  }
  // the friction the track file carries along the track (flange track)
  s.track_friction = trk.Bool("friction", false);
  if (s.track_friction && track_file.empty())
    throw InputError(file, "track.friction", "needs track.file (a file from flange track, which carries the friction)");
  if (s.track_friction && !s.friction_file.empty())
    throw InputError(file, "track.friction", "give either track.friction or contact.friction_file, not both");
  if (trk.t && trk.t->contains("radius")) {
    if (!track_file.empty()) throw InputError(file, "track", "give either track.file or an inline curve (radius ...), not both");
    SimpleCurve& c = s.curve;
    s.inline_curve = true;
    c.radius = trk.Num("radius", c.radius);
    c.cant = trk.Num("cant", c.cant);
    c.transition = trk.Num("transition", c.transition);
    c.length = trk.Num("curve_length", c.length);
    c.lead_in = trk.Num("lead_in", c.lead_in);
    c.lead_out = trk.Num("lead_out", c.lead_out);
    c.rail_distance = trk.Num("rail_distance", c.rail_distance);
    const std::string dir = trk.Str("direction", "left");
    if (dir != "left" && dir != "right") throw InputError(file, "track.direction", "expected left or right, got '" + dir + "'");
    c.right = dir == "right";
    try {
      (void)TrackGeometry::FromCurve(c);
    } catch (const std::invalid_argument& e) {
      throw InputError(file, "track", e.what());
    }
  }
  trk.Done();

  Reader irr{file, root["irregularities"].as_table(), "irregularities", {}};
  const std::string irr_file = irr.Str("file", "");
  s.irregularity_scale = irr.Num("scale", 1.0);
  irr.Done();
  if (irr.t && irr_file.empty()) throw InputError(file, "irregularities", "irregularities.file is required (a file from flange irregularities)");
  if (!irr_file.empty()) {
    s.irregularity_file = resolve("irregularities.file", irr_file);
    if (!std::filesystem::exists(s.irregularity_file))
      throw InputError(file, "irregularities.file", "no such file: " + s.irregularity_file.string());
  }
  if (!(s.irregularity_scale >= 0.0)) throw InputError(file, "irregularities.scale", "must be >= 0");
  if (s.vehicle == "wheelset" && (trk.t || irr.t))
    throw InputError(file, "vehicle.type",
                     "a single wheelset runs on tangent track only; use type = \"file\" with a vehicle file "
                     "(e.g. free_wheelset.toml) for tracks and irregularities");

  if (const toml::node* cn = root.get("coupler")) {
    const toml::array* list = cn->as_array();
    if (!list) throw InputError(file, AtLine(cn->source().begin.line), "coupler must be an array of tables: [[coupler]]");
    for (const toml::node& n : *list) {
      const toml::table* ct = n.as_table();
      if (!ct) throw InputError(file, AtLine(n.source().begin.line), "each [[coupler]] must be a table");
      Reader cr{file, ct, "coupler", {}};
      CouplerInput c;
      c.name = cr.Str("name", "front coupler");
      c.body = cr.Str("body", "car body");
      const std::string axis = cr.Str("axis", "time");
      if (axis != "time" && axis != "distance")
        throw InputError(file, AtLine(ct->source().begin.line), "coupler.axis: expected time or distance, got '" + axis + "'");
      c.of_distance = axis == "distance";
      c.sign = cr.Bool("change_sign", false) ? -1.0 : 1.0;
      const std::optional<Eigen::Vector3d> point = cr.Point("point");
      if (!point) throw InputError(file, AtLine(ct->source().begin.line), "coupler.point must be [x, y, z] (m, vehicle frame)");
      c.point = *point;
      const char* keys[3] = {"fx", "fy", "fz"};
      for (std::size_t k = 0; k < 3; ++k) {
        const std::string f = cr.Str(keys[k], "");
        if (f.empty()) continue;
        const std::filesystem::path fp = resolve(std::string("coupler.") + keys[k], f);
        if (!std::filesystem::exists(fp))
          throw InputError(file, std::string("coupler.") + keys[k], "no such file: " + fp.string());
        const std::vector<std::vector<double>> cols = ReadColumnFile(fp, 2, 1);
        c.history[k] = {cols[0], cols[1]};
      }
      cr.Done();
      s.couplers.push_back(c);
    }
  }
  if (const toml::node* wn = root.get("wheel_form")) {
    const toml::array* list = wn->as_array();
    if (!list) throw InputError(file, AtLine(wn->source().begin.line), "wheel_form must be an array of tables: [[wheel_form]]");
    for (const toml::node& n : *list) {
      const toml::table* wt = n.as_table();
      if (!wt) throw InputError(file, AtLine(n.source().begin.line), "each [[wheel_form]] must be a table");
      Reader wr{file, wt, "wheel_form", {}};
      WheelFormInput f;
      f.line = static_cast<int>(wt->source().begin.line);
      f.wheelset = static_cast<int>(wr.Num("wheelset", 1));
      f.side = wr.Str("side", "both");
      f.type = wr.Str("type", "round");
      f.depth = wr.Num("depth_mm", 0.0) * 1e-3;
      f.length = wr.Num("length_mm", 0.0) * 1e-3;
      f.da = wr.Num("da_mm", 0.0) * 1e-3;
      f.db = wr.Num("db_mm", 0.0) * 1e-3;
      f.amplitude = wr.Num("amplitude_mm", 0.0) * 1e-3;
      f.humps = static_cast<int>(wr.Num("humps", 1));
      f.phase = wr.Num("phase_deg", 0.0) * std::numbers::pi / 180.0;
      f.radius_difference = wr.Num("radius_difference_mm", 0.0) * 1e-3;
      const std::string pts = wr.Str("file", "");
      wr.Done();
      const std::string where = "wheel_form";
      if (f.side != "left" && f.side != "right" && f.side != "both")
        throw InputError(file, AtLine(f.line), "wheel_form.side: expected left, right or both, got '" + f.side + "'");
      if (f.type != "round" && f.type != "flat" && f.type != "rounded_flat" && f.type != "ellipse" &&
          f.type != "harmonic" && f.type != "points")
        throw InputError(file, AtLine(f.line), "wheel_form.type: expected round, flat, rounded_flat, ellipse, harmonic or points, got '" + f.type + "'");
      if (f.wheelset < 1) throw InputError(file, AtLine(f.line), "wheel_form.wheelset counts from 1");
      if (f.type == "points") {
        if (pts.empty()) throw InputError(file, AtLine(f.line), "wheel_form.file: a points form needs a file (degrees, mm)");
        const std::filesystem::path fp = resolve("wheel_form.file", pts);
        if (!std::filesystem::exists(fp)) throw InputError(file, "wheel_form.file", "no such file: " + fp.string());
        const std::vector<std::vector<double>> cols = ReadColumnFile(fp, 2, 4);
        for (std::size_t k = 0; k < cols[0].size(); ++k) {
          f.phi.push_back(cols[0][k] * std::numbers::pi / 180.0);
          f.dr.push_back(cols[1][k] * 1e-3);
        }
      }
      s.wheel_forms.push_back(f);
    }
  }
  Reader run{file, root["run"].as_table(), "run", {}};
  const double kmh = run.Num("speed_kmh", -1.0);
  w.speed = kmh >= 0.0 ? kmh / 3.6 : run.Num("speed", w.speed);
  if (kmh >= 0.0) run.used.insert("speed");
  s.duration = run.Num("duration", s.duration);
  s.output_step = run.Num("output_step", s.output_step);
  s.initial_lateral = run.Num("initial_lateral", s.initial_lateral);
  const std::string mode = run.Str("speed_mode", "neutral");
  if (mode != "neutral" && mode != "controller" && mode != "rest" && mode != "profile")
    throw InputError(file, "run.speed_mode", "expected neutral, controller, profile or rest, got '" + mode + "'");
  s.speed_controller = mode == "controller" || mode == "profile";
  s.rest = mode == "rest";
  const std::string profile = run.Str("speed_profile", "");
  const std::string axis = run.Str("speed_profile_axis", "time"), units = run.Str("speed_profile_units", "m/s");
  if ((mode == "profile") != !profile.empty())
    throw InputError(file, "run.speed_profile", "speed_mode = \"profile\" and a speed_profile file go together");
  if (!profile.empty()) {
    if (axis != "time" && axis != "distance")
      throw InputError(file, "run.speed_profile_axis", "expected time or distance, got '" + axis + "'");
    if (units != "m/s" && units != "km/h")
      throw InputError(file, "run.speed_profile_units", "expected m/s or km/h, got '" + units + "'");
    if (run.t && (run.t->contains("speed") || run.t->contains("speed_kmh")))
      throw InputError(file, "run.speed", "the speed profile sets the speed; leave run.speed out");
    const std::filesystem::path pf = resolve("run.speed_profile", profile);
    if (!std::filesystem::exists(pf)) throw InputError(file, "run.speed_profile", "no such file: " + pf.string());
    std::vector<std::vector<double>> c = ReadColumnFile(pf, 2);
    for (double& v : c[1]) v /= units == "km/h" ? 3.6 : 1.0;
    try {
      s.profile = axis == "time" ? SpeedProfile::OverTime(c[0], c[1]) : SpeedProfile::OverDistance(c[0], c[1]);
    } catch (const std::invalid_argument& e) {
      throw InputError(pf.string(), "", e.what());
    }
    w.speed = c[1].front();
  }
  if (s.rest) {
    if (run.t && (run.t->contains("speed") || run.t->contains("speed_kmh")))
      throw InputError(file, "run.speed", "speed_mode = \"rest\" runs at v = 0; leave the speed out");
    w.speed = 0.0;
  }
  s.block_wheelsets = run.Bool("block_wheelsets", s.rest);
  s.settle_energy = run.Num("settle_energy", s.rest ? 1e-3 : 0.0);
  s.settle_time = run.Num("settle_time", s.settle_time);
  if (!(s.settle_energy >= 0.0)) throw InputError(file, "run.settle_energy", "must be >= 0");
  Positive(file, "run.settle_time", s.settle_time);
  const std::string save = run.Str("save_state", ""), start_from = run.Str("initial_state", "");
  if (!save.empty()) s.save_state = resolve("run.save_state", save);
  if (!start_from.empty()) {
    s.initial_state = resolve("run.initial_state", start_from);
    if (!std::filesystem::exists(s.initial_state))
      throw InputError(file, "run.initial_state", "no such file: " + s.initial_state.string());
  }
  s.controller_gain = run.Num("controller_gain", s.controller_gain);
  s.controller_body = run.Str("controller_body", "");
  s.controller_point = run.Point("controller_point");
  if (run.t && run.t->contains("controller_gain") && !(s.controller_gain >= 0.0))
    throw InputError(file, "run.controller_gain", "must be >= 0");
  run.Done();
  if (s.vehicle == "wheelset" && (s.rest || s.block_wheelsets || s.settle_energy > 0.0 || !s.save_state.empty() ||
                                  !s.initial_state.empty() || s.profile || !s.couplers.empty() ||
                                  !s.wheel_forms.empty() || !s.controller_body.empty() || s.controller_point))
    throw InputError(file, "vehicle.type",
                     "rest runs, speed profiles, couplers, wheel forms, controller points, settling and state files need a vehicle; use type = \"file\" with a vehicle file "
                     "(e.g. free_wheelset.toml)");
  Positive(file, "run.duration", s.duration);
  Positive(file, "run.output_step", s.output_step);
  if (!(w.speed >= 0.0)) throw InputError(file, "", "run.speed must be >= 0");

  Reader sol{file, root["solver"].as_table(), "solver", {}};
  const std::string method = sol.Str("method", "bdf");
  if (method == "bdf") s.solver.method = IntegratorOptions::kBdf;
  else if (method == "adams") s.solver.method = IntegratorOptions::kAdams;
  else if (method == "explicit") s.solver.method = IntegratorOptions::kExplicit;
  else throw InputError(file, "solver.method", "expected bdf, adams or explicit, got '" + method + "'");
  const std::string layout = sol.Str("jacobian", "dense");
  if (layout == "dense") s.solver.layout = IntegratorOptions::kDense;
  else if (layout == "banded") s.solver.layout = IntegratorOptions::kBanded;
  else if (layout == "block-diagonal") s.solver.layout = IntegratorOptions::kBlockDiagonal;
  else throw InputError(file, "solver.jacobian", "expected dense, banded or block-diagonal, got '" + layout + "'");
  s.solver.jacobian_every = static_cast<long>(sol.Num("jacobian_every", static_cast<double>(s.solver.jacobian_every)));
  if (s.solver.jacobian_every < 1) throw InputError(file, "solver.jacobian_every", "expected at least 1 step");
  s.solver.max_order = static_cast<int>(sol.Num("max_order", 0.0));
  if (s.solver.max_order < 0 || s.solver.max_order > (s.solver.method == IntegratorOptions::kAdams ? 12 : 5))
    throw InputError(file, "solver.max_order", "expected 1 .. 5 for bdf (1 .. 12 for adams), or 0 for the default");
  s.solver.rtol = sol.Num("rtol", s.solver.rtol);
  s.solver.atol = sol.Num("atol", s.solver.atol);
  s.atol_rate = sol.Num("atol_rate", s.solver.atol);
  s.solver.max_step = sol.Num("max_step", s.solver.max_step);
  sol.Done();
  Positive(file, "solver.rtol", s.solver.rtol);
  Positive(file, "solver.atol", s.solver.atol);
  Positive(file, "solver.atol_rate", s.atol_rate);
  return s;
}

namespace {

// the vehicle's body named `name`, or an InputError for the scenario key
int BodyIndex(const VehicleModel& model, const std::string& name, const Scenario& s, const char* key) {
  const auto it = std::find_if(model.bodies.begin(), model.bodies.end(), [&](const BodyDef& b) { return b.name == name; });
  if (it == model.bodies.end()) throw InputError(s.file.string(), key, "no body '" + name + "' in the vehicle");
  return static_cast<int>(it - model.bodies.begin());
}

// the flange angle, friction and Nadal limit each wheel's criteria use
void WriteLimits(h5::Writer& out, const ContactTable& table, const ContactSettings& contact) {
  for (WheelSide side : {WheelSide::kLeft, WheelSide::kRight}) {
    const DerailmentLimits l = Limits(table, contact, side);
    const std::string name = side == WheelSide::kLeft ? "left" : "right";
    out.SetAttribute("/", "flange_angle_" + name + "_rad", l.flange_angle);
    out.SetAttribute("/", "friction_" + name, l.friction);
    out.SetAttribute("/", "nadal_limit_" + name, l.q0());
    out.SetAttribute("/", "critical_height_" + name + "_m", l.critical_height);
    out.SetAttribute("/", "lift_max_" + name + "_m", l.lift_max);
    // the wheelset's lateral shift toward this rail at which its flange
    // reaches two-point contact (scr_scw - dy*, dalpha = 0)
    double dy_star = 0.0;
    if (table.CriticalOffset(side, 0.0, &dy_star))
      out.SetAttribute("/", "flange_clearance_" + name + "_m",
                       table.data().side[side == WheelSide::kLeft ? 0 : 1].scr_scw_m - dy_star);
  }
}

void WriteCommon(h5::Writer& out, const Scenario& s, const RunSummary& sum) {
  out.SetAttribute("/", "status", sum.status);
  out.SetAttribute("/", "scenario", s.text);
  out.SetAttribute("/", "vehicle", s.vehicle);
  out.SetAttribute("/", "contact_table", s.table.string());
  out.SetAttribute("/", "solver_steps", static_cast<long long>(sum.stats.steps));
  out.SetAttribute("/", "solver_rhs_evaluations", static_cast<long long>(sum.stats.rhs_evaluations));
  out.SetAttribute("/", "solver_jacobian_evaluations", static_cast<long long>(sum.stats.jacobian_evaluations));
  out.SetAttribute("/", "solver_error_test_failures", static_cast<long long>(sum.stats.error_test_failures));
  out.SetAttribute("/", "wall_time_s", sum.wall);
}

// a wheel's offset over its rail (the wheelset's lateral position less the
// rail's irregularity and deflection, + left) left the table's range:
// derailment. (Against the ideal centre line instead, a wheelset riding
// displaced rails would stop where nothing happens.)
bool BeyondTable(const ContactTable& table, double offset_left, double offset_right) {
  const ContactTableData& d = table.data();
  const double dyl = d.side[0].scr_scw_m - offset_left, dyr = d.side[1].scr_scw_m + offset_right;
  return dyl < d.side[0].dy_m.front() || dyl > d.side[0].dy_m.back() || dyr < d.side[1].dy_m.front() ||
         dyr > d.side[1].dy_m.back();
}

// advances output step by output step, recording each; stops on solver
// failure or when check returns a status (derailment: not ok; settled: ok)
// and fills the summary's status and timings
struct Stop {
  std::string status;
  bool ok = false;
};
void RunLoop(const Scenario& s, Integrator& in, double* x, const std::function<void(double)>& record,
             const std::function<Stop(double)>& check, const SpeedProfile& frame, const ProgressFunction& progress,
             RunSummary* sum) {
  const auto start = std::chrono::steady_clock::now();
  auto report = [&](double t, bool last) {
    if (!progress) return;
    const SpeedProfile::Point p = frame.At(t);
    progress({t, s.duration, p.s, p.v, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              last});
  };
  record(0.0);
  sum->status = "completed";
  sum->ok = true;
  sum->simulated = 0.0;
  const std::size_t steps = static_cast<std::size_t>(std::llround(s.duration / s.output_step));
  for (std::size_t k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) * s.output_step;
    if (!in.Advance(t, x)) {
      sum->status = in.error();
      sum->ok = false;
      break;
    }
    record(t);
    sum->simulated = t;
    report(t, false);
    if (const Stop stop = check(t); !stop.status.empty()) {
      sum->status = stop.status;
      sum->ok = stop.ok;
      break;
    }
  }
  report(sum->simulated, true);
  sum->wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sum->stats = in.Stats();
}

Stop Derailed(double t) {
  return {"stopped at t = " + std::to_string(t) + " s: lateral shift beyond the contact table (derailment)", false};
}

void WriteTime(h5::Writer& out, const std::vector<double>& time, double speed) {
  std::vector<double> distance(time.size());
  for (std::size_t i = 0; i < time.size(); ++i) distance[i] = speed * time[i];
  out.WriteDataset("/time", time, "s", "simulated time");
  out.WriteDataset("/distance", distance, "m", "distance run along the track");
  out.WriteDataset("/speed", std::vector<double>(time.size(), speed), "m/s", "reference speed");
}

// The track and irregularities of the scenario, checked to cover the run.
TrackInput LoadTrack(const Scenario& s, const VehicleModel& m) {
  TrackInput in;
  in.start = s.track_start;
  const std::string file = s.file.string();
  try {
    if (!s.track_file.empty()) {
      const TrackFileData t = ReadTrackFile(s.track_file);
      in.geometry = TrackGeometry::FromFile(t);
      if (s.track_friction) in.friction = FrictionOfTrack(t);
    }
    if (s.inline_curve) in.geometry = TrackGeometry::FromCurve(s.curve);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.track_file.string(), "", e.what());
  }
  double lo = 0.0, hi = 0.0;
  for (const BodyDef& b : m.bodies) {
    lo = std::min(lo, b.position.x());
    hi = std::max(hi, b.position.x());
  }
  const double run = s.profile ? s.profile->At(s.duration).s : m.speed * s.duration;
  const double from = s.track_start + lo, to = s.track_start + run + hi;
  auto covers = [&](double a, double b, const std::string& what, const std::string& where) {
    if (from < a - 1e-9 || to > b + 1e-9)
      throw InputError(where, "",
                       what + " covers s = " + FormatNumber(a) + " .. " + FormatNumber(b) + " m but the run needs s = " +
                           FormatNumber(from) + " .. " + FormatNumber(to) + " m (track.start, run.speed, run.duration)");
  };
  if (!s.track_file.empty()) covers(in.geometry.start(), in.geometry.end(), "the track", s.track_file.string());
  if (s.inline_curve) covers(in.geometry.start(), in.geometry.end(), "the inline curve", file);
  if (!s.rail_stiffness_file.empty()) in.stiffness = ReadRailStiffnessFile(s.rail_stiffness_file);
  if (!s.friction_file.empty())
    in.friction = ReadRailFrictionFile(s.friction_file, s.friction_of_time ? RailFriction::kTime : RailFriction::kDistance);
  if (!s.irregularity_file.empty()) {
    try {
      in.irregularities = RailIrregularities(ReadIrregularityFile(s.irregularity_file), s.irregularity_scale);
    } catch (const std::invalid_argument& e) {
      throw InputError(s.irregularity_file.string(), "", e.what());
    }
    covers(in.irregularities.start(), in.irregularities.end(), "the irregularity file", s.irregularity_file.string());
  }
  return in;
}

RunSummary RunVehicle(const Scenario& s, const ContactTable& table, const std::filesystem::path& results,
                      const ProgressFunction& progress) {
  VehicleModel model = s.vehicle == "file"
                           ? ReadVehicleFile(s.vehicle_file, s.vehicle_parameters, s.wheelset.contact, s.wheelset.speed)
                           : ManchesterVehicle1(s.wheelset.contact, s.wheelset.speed);
  if (!s.wheel_profile.empty()) model.wheel_profile = s.wheel_profile;
  if (!s.rail_profile.empty()) model.rail_profile = s.rail_profile;
  if (const std::string why = TableMismatch(model, table); !why.empty())
    throw InputError(s.table.string(), "", why + " (a table for the vehicle's profiles, or vehicle.wheel_profile / "
                                              "vehicle.rail_profile in the scenario to run it on this one)");
  model.block_wheelsets = s.block_wheelsets;
  if (!s.wheel_forms.empty()) {
    const double r0 = table.data().r0_m;
    model.wheel_forms.assign(model.Wheelsets().size(), {WheelForm(), WheelForm()});
    for (const WheelFormInput& f : s.wheel_forms) {
      if (f.wheelset > static_cast<int>(model.wheel_forms.size()))
        throw InputError(s.file.string(), AtLine(static_cast<std::size_t>(f.line)),
                         "wheel_form.wheelset " + std::to_string(f.wheelset) + ": the vehicle has " +
                             std::to_string(model.wheel_forms.size()) + " wheelsets");
      WheelForm w;
      try {
        if (f.type == "flat") w = WheelForm::NewFlat(r0, f.depth, f.phase);
        else if (f.type == "rounded_flat") w = WheelForm::RoundedFlat(r0, f.depth, f.length, f.phase);
        else if (f.type == "ellipse") w = WheelForm::Ellipse(r0, f.da, f.db, f.phase);
        else if (f.type == "harmonic") w = WheelForm::Harmonic(r0, f.amplitude, f.humps, f.phase);
        else if (f.type == "points") w = WheelForm::Points(r0, f.phi, f.dr, f.phase);
      } catch (const std::invalid_argument& e) {
        throw InputError(s.file.string(), AtLine(static_cast<std::size_t>(f.line)), e.what());
      }
      w.WithRadiusDifference(f.radius_difference);
      std::array<WheelForm, 2>& pair = model.wheel_forms[static_cast<std::size_t>(f.wheelset - 1)];
      if (f.side != "right") pair[0] = w;
      if (f.side != "left") pair[1] = w;
    }
  }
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
    model.external.push_back(e);
  }
  if (s.speed_controller) {
    double mass = 0.0;
    for (const BodyDef& b : model.bodies) mass += b.mass;
    model.speed_control_gain = s.controller_gain >= 0.0 ? s.controller_gain : 2.0 * mass;
    if (!s.controller_body.empty()) model.controlled_body = BodyIndex(model, s.controller_body, s, "run.controller_body");
    model.control_point = s.controller_point;
  }
  const VehicleDynamics v(model, table, LoadTrack(s, model), s.profile);
  const VehicleModel& m = v.model();
  std::vector<double> x = v.InitialState();
  const std::vector<int> ws = m.Wheelsets();
  if (s.initial_state.empty()) {
    x[static_cast<std::size_t>(12 * ws.front() + 1)] = s.initial_lateral;
  } else {
    const SavedState saved = ReadStateFile(s.initial_state);
    if (saved.vehicle != m.name || saved.x.size() != x.size())
      throw InputError(s.initial_state.string(), "",
                       "saved for vehicle '" + saved.vehicle + "' with " + std::to_string(saved.bodies) + " bodies and " +
                           std::to_string(saved.x.size() - 12 * static_cast<std::size_t>(saved.bodies)) +
                           " internal states, but this run's vehicle is '" + m.name + "' with " +
                           std::to_string(m.bodies.size()) + " bodies and " + std::to_string(m.InternalStates()));
    x = saved.x;
  }
  if (m.block_wheelsets)
    for (int w : ws) x[static_cast<std::size_t>(12 * w + 6)] = x[static_cast<std::size_t>(12 * w + 10)] = 0.0;
  const IntegratorOptions solver = v.SolverOptions(s.solver, s.atol_rate);
  Integrator in(x.size(), [&](double t, const double* a, double* d) { return v.Rhs(t, a, d); }, solver, 0.0, x.data());
  const std::array<DerailmentLimits, 2> limits{Limits(table, m.contact, WheelSide::kLeft),
                                               Limits(table, m.contact, WheelSide::kRight)};
  VehicleRecorder rec(v, limits);
  std::vector<double> time;
  RunSummary sum;
  auto record = [&](double t) {
    time.push_back(t);
    rec.Record(t, x.data(), &sum);
  };
  double calm_since = -1.0;  // start of the current stretch below settle_energy
  auto check = [&](double t) -> Stop {
    for (std::size_t k = 0; k < ws.size(); ++k)
      if (BeyondTable(table, rec.OffsetOnRail(k, 0), rec.OffsetOnRail(k, 1))) return Derailed(t);
    if (s.settle_energy > 0.0) {
      if (v.KineticEnergy(x.data()) >= s.settle_energy) {
        calm_since = -1.0;
      } else {
        if (calm_since < 0.0) calm_since = t;
        if (t - calm_since >= s.settle_time - 1e-9)
          return {"settled at t = " + FormatNumber(t) + " s (kinetic energy below " + FormatNumber(s.settle_energy) +
                      " J for " + FormatNumber(s.settle_time) + " s)",
                  true};
      }
    }
    return {};
  };
  RunLoop(s, in, x.data(), record, check, v.profile(), progress, &sum);
  if (!s.save_state.empty() && sum.ok) WriteStateFile(s.save_state, {m.name, sum.simulated, x, static_cast<int>(m.bodies.size())}, s.text);
  h5::Writer out(results, "results", 1);
  rec.Write(out);
  WriteCommon(out, s, sum);
  WriteLimits(out, table, m.contact);
  out.SetAttribute("/", "track", v.track().geometry.tangent() ? std::string("tangent") : v.track().geometry.name());
  out.SetAttribute("/", "vehicle_name", m.name);
  out.Commit();
  return sum;
}

RunSummary RunWheelset(const Scenario& s, const ContactTable& table, const std::filesystem::path& results,
                       const ProgressFunction& progress) {
  const WheelsetDynamics w(table, s.wheelset);
  std::array<double, WheelsetDynamics::kStates> x = w.InitialState(s.initial_lateral);
  IntegratorOptions solver = s.solver;
  UseMechanicalLayout(&solver, WheelsetDynamics::VelocityOf(), s.atol_rate);
  // one body: its band is the whole matrix, its block all of it
  solver.half_bandwidth = WheelsetDynamics::kStates - 1;
  solver.block_of.assign(WheelsetDynamics::kStates, 0);
  Integrator in(x.size(), [&](double t, const double* a, double* d) { return w.Rhs(t, a, d); }, solver, 0.0, x.data());
  const char* kState[] = {"y", "z", "roll", "yaw", "y_rate", "z_rate", "roll_rate", "yaw_rate", "spin"};
  const char* kStateUnits[] = {"m", "m", "rad", "rad", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
  const char* kStateDesc[] = {"lateral displacement of the wheelset centre (track frame, + left)",
                              "vertical displacement of the centre (0 with the running circles at rail level)",
                              "roll (+ lifts the left wheel)", "yaw (+ to the left)", "lateral velocity",
                              "vertical velocity", "roll rate", "yaw rate", "spin about the axle"};
  std::vector<double> time;
  std::vector<std::vector<double>> state(WheelsetDynamics::kStates);
  const WheelsetParameters& p = s.wheelset;
  const double q0 = 0.5 * (p.mass * p.gravity + p.axle_load);
  std::array<WheelRecorder, 2> wheel{WheelRecorder(0, q0, Limits(table, p.contact, WheelSide::kLeft), p.contact),
                                     WheelRecorder(1, q0, Limits(table, p.contact, WheelSide::kRight), p.contact)};
  const double vref = std::max(std::abs(p.speed), p.contact.creep_speed_min);
  RunSummary sum;
  auto record = [&](double t) {
    const double dt = time.empty() ? 0.0 : t - time.back();
    time.push_back(t);
    for (int i = 0; i < WheelsetDynamics::kStates; ++i) state[static_cast<std::size_t>(i)].push_back(x[static_cast<std::size_t>(i)]);
    WheelsetContacts c;
    w.Contacts(x.data(), &c);
    for (std::size_t side = 0; side < 2; ++side) wheel[side].Record(c, vref, dt, p.speed * t, &sum);
    sum.max_lateral = std::max(sum.max_lateral, std::abs(x[0]));
  };
  RunLoop(s, in, x.data(), record, [&](double t) { return BeyondTable(table, x[0], x[0]) ? Derailed(t) : Stop{}; },
          SpeedProfile(s.wheelset.speed), progress, &sum);
  h5::Writer out(results, "results", 1);
  WriteTime(out, time, s.wheelset.speed);
  for (int i = 0; i < WheelsetDynamics::kStates; ++i)
    out.WriteDataset(std::string("/wheelset1/") + kState[i], state[static_cast<std::size_t>(i)], kStateUnits[i], kStateDesc[i]);
  for (std::size_t side = 0; side < 2; ++side) wheel[side].Write(out, side == 0 ? "/wheelset1/left/" : "/wheelset1/right/");
  WriteCommon(out, s, sum);
  WriteLimits(out, table, p.contact);
  out.Commit();
  return sum;
}

}  // namespace

std::string FormatRunSummary(const std::string& scenario, const RunSummary& r, const std::string& results) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %s after %.3f s simulated in %.3f s wall (%.1fx real time), %ld steps, %ld rhs\n"
                "  max |y| %.2f mm, max Q %.1f kN, max |Y| %.1f kN, max |Y/Q| %.3f\n  -> %s\n",
                scenario.c_str(), r.status.c_str(), r.simulated, r.wall, r.wall > 0 ? r.simulated / r.wall : 0.0,
                r.stats.steps, r.stats.rhs_evaluations, r.max_lateral * 1e3, r.max_q * 1e-3, r.max_y * 1e-3,
                r.max_l_over_v, results.c_str());
  return buf;
}

RunSummary RunScenario(const Scenario& s, const std::filesystem::path& results, const ProgressFunction& progress) {
  const ContactTable table = ContactTable::Load(s.table, s.jump_limit);
  return s.vehicle == "wheelset" ? RunWheelset(s, table, results, progress) : RunVehicle(s, table, results, progress);
}

ProgressFunction TerminalProgress() {
  if (!isatty(2)) return {};
  auto last = std::make_shared<double>(-1.0);
  return [last](const RunProgress& p) {
    if (!p.last && p.wall - *last < 0.5) return;
    *last = p.wall;
    std::fprintf(stderr, "\rrun: %s   ", FormatRunProgress(p).c_str());
    if (p.last) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

std::string FormatRunProgress(const RunProgress& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "t %.2f / %.2f s, s %.1f m, v %.2f m/s, %.1fx real time", p.t, p.duration, p.distance,
                p.speed, p.wall > 0.0 ? p.t / p.wall : 0.0);
  return buf;
}

}  // namespace flange::runtime
