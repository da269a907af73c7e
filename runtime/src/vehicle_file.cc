#include "flange/runtime/vehicle_file.h"

#include <toml++/toml.h>

#include <cstdio>
#include <set>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/runtime/expression.h"

namespace flange::runtime {
namespace {

struct Context {
  std::string file;
  std::map<std::string, std::string> raw;   // parameter expressions
  std::map<std::string, double> values;     // evaluated parameters
  std::set<std::string> evaluating;

  double Parameter(const std::string& name, std::size_t line) {
    if (const auto it = values.find(name); it != values.end()) return it->second;
    const auto it = raw.find(name);
    if (it == raw.end()) return NAN;
    if (!evaluating.insert(name).second) throw InputError(file, AtLine(line), "parameter '" + name + "' refers to itself");
    const double v = Evaluate(it->second, line);
    evaluating.erase(name);
    values[name] = v;
    return v;
  }
  double Evaluate(const std::string& text, std::size_t line) {
    try {
      return EvaluateExpression(text, [&](const std::string& n, double* v) {
        if (!raw.count(n)) return false;
        *v = Parameter(n, line);
        return true;
      });
    } catch (const std::invalid_argument& e) {
      throw InputError(file, AtLine(line), e.what());
    }
  }
  double Number(const toml::node& n, const std::string& what) {
    const std::size_t line = n.source().begin.line;
    if (auto v = n.value<double>()) return *v;
    if (auto s = n.value<std::string>()) return Evaluate(*s, line);
    throw InputError(file, AtLine(line), what + " must be a number or an expression");
  }
  double Required(const toml::table& t, const char* key, const std::string& where) {
    const toml::node* n = t.get(key);
    if (!n) throw InputError(file, AtLine(t.source().begin.line), where + ": missing '" + key + "'");
    return Number(*n, where + "." + key);
  }
  Eigen::Vector3d Vector(const toml::table& t, const char* key, const std::string& where, bool required) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) throw InputError(file, AtLine(t.source().begin.line), where + ": missing '" + key + "'");
      return Eigen::Vector3d::Zero();
    }
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3)
      throw InputError(file, AtLine(n->source().begin.line), where + "." + key + " must be an array of 3 values");
    return Eigen::Vector3d(Number((*a)[0], where + "." + key), Number((*a)[1], where + "." + key),
                           Number((*a)[2], where + "." + key));
  }
  std::vector<double> List(const toml::table& t, const char* key, const std::string& where) {
    std::vector<double> out;
    const toml::array* a = t.get(key) ? t.get(key)->as_array() : nullptr;
    if (!a) throw InputError(file, AtLine(t.source().begin.line), where + ": missing array '" + key + "'");
    for (const toml::node& n : *a) out.push_back(Number(n, where + "." + key));
    return out;
  }
  void OnlyKeys(const toml::table& t, const std::set<std::string>& allowed, const std::string& where) {
    for (const auto& [k, v] : t)
      if (!allowed.count(std::string(k.str())))
        throw InputError(file, AtLine(v.source().begin.line), "unknown key " + where + "." + std::string(k.str()));
  }
};

}  // namespace

VehicleModel ReadVehicleFile(const std::filesystem::path& path, const std::map<std::string, std::string>& overrides,
                             const ContactSettings& contact, double speed) {
  Context c{path.string(), {}, {}, {}};
  toml::table root;
  try {
    root = toml::parse(ReadTextFile(path), path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(c.file, AtLine(e.source().begin.line), std::string(e.description()));
  }
  c.OnlyKeys(root, {"name", "source", "profiles", "parameters", "body", "element", "bump_stop", "bipolar", "friction", "sensor",
                    "load"},
             "vehicle");
  if (const toml::table* p = root["parameters"].as_table())
    for (const auto& [k, v] : *p) {
      if (auto d = v.value<double>()) {
        c.raw[std::string(k.str())] = FormatNumber(*d, 17);
      }
      else if (auto s = v.value<std::string>()) c.raw[std::string(k.str())] = *s;
      else throw InputError(c.file, AtLine(v.source().begin.line), "parameter '" + std::string(k.str()) + "' must be a number or an expression");
    }
  for (const auto& [k, v] : overrides) {
    if (!c.raw.count(k)) throw InputError(c.file, "parameters", "no parameter '" + k + "' to override");
    c.raw[k] = v;
  }
  VehicleModel m;
  m.name = root["name"].value_or(path.stem().string());
  // the wheel and rail profiles the vehicle runs on, checked against the
  // run's contact table
  if (const toml::node* pn = root.get("profiles")) {
    const toml::table* p = pn->as_table();
    if (!p) throw InputError(c.file, AtLine(pn->source().begin.line), "[profiles] must be a table: wheel = \"...\", rail = \"...\"");
    c.OnlyKeys(*p, {"wheel", "rail"}, "profiles");
    for (const char* key : {"wheel", "rail"})
      if (const toml::node* v = p->get(key); v && !v->is_string())
        throw InputError(c.file, AtLine(v->source().begin.line), std::string("profiles.") + key + " must be a profile name");
    m.wheel_profile = (*p)["wheel"].value_or(std::string());
    m.rail_profile = (*p)["rail"].value_or(std::string());
  }
  m.speed = speed;
  m.contact = contact;
  std::map<std::string, int> index;
  const toml::array* bodies = root["body"].as_array();
  if (!bodies || bodies->empty()) throw InputError(c.file, "", "no [[body]] entries");
  for (const toml::node& n : *bodies) {
    const toml::table& t = *n.as_table();
    const std::string name = t["name"].value_or(std::string());
    const std::string where = "body '" + name + "'";
    if (name.empty()) throw InputError(c.file, AtLine(t.source().begin.line), "a body needs a name");
    c.OnlyKeys(t, {"name", "mass", "inertia", "position", "wheelset", "size", "independent_wheels", "axle_torsion",
                   "axle_torsion_damping"},
               "body");
    BodyDef b;
    b.name = name;
    b.mass = c.Required(t, "mass", where);
    const Eigen::Vector3d in = c.Vector(t, "inertia", where, true);
    b.ixx = in.x();
    b.iyy = in.y();
    b.izz = in.z();
    b.position = c.Vector(t, "position", where, true);
    b.wheelset = t["wheelset"].value_or(false);
    b.size = c.Vector(t, "size", where, false);
    // independently rotating wheels, or a torsionally flexible axle
    if (t["independent_wheels"].value_or(false)) b.axle_torsion = 0.0;
    if (t.contains("axle_torsion")) b.axle_torsion = c.Required(t, "axle_torsion", where);
    if (t.contains("axle_torsion_damping")) b.axle_torsion_damping = c.Required(t, "axle_torsion_damping", where);
    if ((t.contains("independent_wheels") || t.contains("axle_torsion")) && !b.wheelset)
      throw InputError(c.file, AtLine(t.source().begin.line), where + ": only a wheelset has an axle");
    if (t.contains("axle_torsion") && !(b.axle_torsion >= 0.0))
      throw InputError(c.file, AtLine(t.source().begin.line), where + ".axle_torsion must be >= 0 (0: independent wheels)");
    if (!(b.axle_torsion_damping >= 0.0))
      throw InputError(c.file, AtLine(t.source().begin.line), where + ".axle_torsion_damping must be >= 0");
    if (t.get("size") && !(b.size.minCoeff() > 0.0))
      throw InputError(c.file, AtLine(t.get("size")->source().begin.line), where + ".size: length, width and height must be > 0");
    if (!(b.mass > 0.0 && b.ixx > 0.0 && b.iyy > 0.0 && b.izz > 0.0))
      throw InputError(c.file, AtLine(t.source().begin.line), where + ": mass and inertias must be positive");
    if (!index.emplace(name, static_cast<int>(m.bodies.size())).second)
      throw InputError(c.file, AtLine(t.source().begin.line), where + " is defined twice");
    m.bodies.push_back(b);
  }
  auto body_of = [&](const toml::table& t, const char* key, const std::string& where, bool track_ok) {
    const std::string name = t[key].value_or(std::string());
    if (track_ok && name == "track") return -1;
    const auto it = index.find(name);
    if (it == index.end())
      throw InputError(c.file, AtLine(t.source().begin.line), where + "." + key + ": unknown body '" + name + "'");
    return it->second;
  };
  if (const toml::array* els = root["element"].as_array())
    for (const toml::node& n : *els) {
      const toml::table& t = *n.as_table();
      LinearElement e;
      e.name = t["name"].value_or(std::string("element"));
      const std::string where = "element '" + e.name + "'";
      c.OnlyKeys(t, {"name", "a", "b", "point", "stiffness", "damping", "rotational"}, "element");
      e.body_a = body_of(t, "a", where, true);
      e.body_b = body_of(t, "b", where, false);
      e.point = c.Vector(t, "point", where, true);
      e.stiffness = c.Vector(t, "stiffness", where, false);
      e.damping = c.Vector(t, "damping", where, false);
      e.rotational = c.Vector(t, "rotational", where, false);
      if ((e.stiffness.array() < 0.0).any() || (e.damping.array() < 0.0).any() || (e.rotational.array() < 0.0).any())
        throw InputError(c.file, AtLine(t.source().begin.line), where + ": stiffness and damping must be >= 0");
      m.elements.push_back(e);
    }
  if (const toml::array* stops = root["bump_stop"].as_array())
    for (const toml::node& n : *stops) {
      const toml::table& t = *n.as_table();
      BumpStop s;
      s.name = t["name"].value_or(std::string("bump stop"));
      const std::string where = "bump stop '" + s.name + "'";
      c.OnlyKeys(t, {"name", "a", "b", "point", "axis", "clearance", "displacement", "force"}, "bump_stop");
      s.body_a = body_of(t, "a", where, true);
      s.body_b = body_of(t, "b", where, false);
      s.point = c.Vector(t, "point", where, true);
      const std::string axis = t["axis"].value_or(std::string("y"));
      if (axis != "x" && axis != "y" && axis != "z")
        throw InputError(c.file, AtLine(t.source().begin.line), where + ".axis must be x, y or z");
      s.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
      s.clearance = c.Required(t, "clearance", where);
      s.displacement = c.List(t, "displacement", where);
      s.force = c.List(t, "force", where);
      if (s.displacement.size() != s.force.size() || s.displacement.empty())
        throw InputError(c.file, AtLine(t.source().begin.line), where + ": displacement and force need the same number of values");
      m.stops.push_back(s);
    }
  // a characteristic from a linear coefficient or from x and force lists
  auto curve = [&](const toml::table& t, const char* linear, const char* xs, const char* ys, const std::string& where) {
    Curve k;
    const bool has_lists = t.contains(xs) || t.contains(ys);
    if (t.contains(linear) && has_lists)
      throw InputError(c.file, AtLine(t.source().begin.line),
                       where + ": give " + linear + " or " + xs + " with " + ys + ", not both");
    if (t.contains(linear)) {
      k.x = {0.0, 1.0};
      k.y = {0.0, c.Required(t, linear, where)};
    } else if (has_lists) {
      k.x = c.List(t, xs, where);
      k.y = c.List(t, ys, where);
    }
    std::string bad;
    if (!k.IsValid(&bad)) throw InputError(c.file, AtLine(t.source().begin.line), where + "." + xs + ": " + bad);
    return k;
  };
  if (const toml::array* bis = root["bipolar"].as_array())
    for (const toml::node& n : *bis) {
      const toml::table& t = *n.as_table();
      BipolarElement e;
      e.name = t["name"].value_or(std::string("bipolar"));
      const std::string where = "bipolar '" + e.name + "'";
      c.OnlyKeys(t, {"name", "a", "b", "point_a", "point_b", "stiffness", "extension", "extension_force", "damping",
                     "rate", "rate_force", "preload", "series_stiffness"},
                 "bipolar");
      e.body_a = body_of(t, "a", where, true);
      e.body_b = body_of(t, "b", where, false);
      e.point_a = c.Vector(t, "point_a", where, true);
      e.point_b = c.Vector(t, "point_b", where, true);
      e.force_of_extension = curve(t, "stiffness", "extension", "extension_force", where);
      e.force_of_rate = curve(t, "damping", "rate", "rate_force", where);
      e.preload = t.contains("preload") ? c.Required(t, "preload", where) : 0.0;
      e.series_stiffness = t.contains("series_stiffness") ? c.Required(t, "series_stiffness", where) : 0.0;
      m.bipolars.push_back(e);
    }
  if (const toml::array* frs = root["friction"].as_array())
    for (const toml::node& n : *frs) {
      const toml::table& t = *n.as_table();
      FrictionElement f;
      f.name = t["name"].value_or(std::string("friction"));
      const std::string where = "friction '" + f.name + "'";
      c.OnlyKeys(t, {"name", "a", "b", "point", "axis", "force", "velocity"}, "friction");
      f.body_a = body_of(t, "a", where, true);
      f.body_b = body_of(t, "b", where, false);
      f.point = c.Vector(t, "point", where, true);
      const std::string axis = t["axis"].value_or(std::string("y"));
      if (axis != "x" && axis != "y" && axis != "z")
        throw InputError(c.file, AtLine(t.source().begin.line), where + ".axis must be x, y or z");
      f.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
      f.force = c.Required(t, "force", where);
      if (t.contains("velocity")) f.velocity = c.Required(t, "velocity", where);
      if (!(f.force >= 0.0) || !(f.velocity > 0.0))
        throw InputError(c.file, AtLine(t.source().begin.line), where + ": force must be >= 0 and velocity > 0");
      m.frictions.push_back(f);
    }
  if (const toml::array* loads = root["load"].as_array())
    for (const toml::node& n : *loads) {
      const toml::table& t = *n.as_table();
      StaticLoad l;
      l.name = t["name"].value_or(std::string("load"));
      const std::string where = "load '" + l.name + "'";
      c.OnlyKeys(t, {"name", "body", "point", "force"}, "load");
      l.body = body_of(t, "body", where, false);
      l.point = c.Vector(t, "point", where, true);
      l.force = c.Vector(t, "force", where, true);
      m.loads.push_back(l);
    }
  if (const toml::array* sensors = root["sensor"].as_array())
    for (const toml::node& n : *sensors) {
      const toml::table& t = *n.as_table();
      SensorDef d;
      d.name = t["name"].value_or(std::string());
      const std::string where = "sensor '" + d.name + "'";
      if (d.name.empty()) throw InputError(c.file, AtLine(t.source().begin.line), "a sensor needs a name");
      c.OnlyKeys(t, {"name", "body", "point"}, "sensor");
      d.body = body_of(t, "body", where, false);
      d.point = c.Vector(t, "point", where, true);
      for (const SensorDef& other : m.sensors)
        if (other.name == d.name) throw InputError(c.file, AtLine(t.source().begin.line), "two sensors named '" + d.name + "'");
      m.sensors.push_back(d);
    }
  std::string why;
  if (!m.IsValid(&why)) throw InputError(c.file, "", why);
  ComputePreloads(&m);
  return m;
}

}  // namespace flange::runtime
