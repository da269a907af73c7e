#include "flange/runtime/vehicle/vehicle_file.h"

#include <cmath>
#include <cstdio>

#include "vehicle_file_drives.h"
#include "vehicle_file_values.h"

namespace flange::runtime {
namespace {

using toml_input::Table;
using vehicle_file::Values;

// A vehicle file's sections read into a model, one kind at a time; the
// bodies first, which every other section names.
class Reader {
 public:
  explicit Reader(std::string file) { c.file = std::move(file); }
  Values c;
  VehicleModel m;

  void Parameters(Table params, const std::map<std::string, std::string>& overrides) {
    for (const std::string& k : params.Keys()) {
      const toml::node* v = params.Node(k);
      if (v->is_number()) {
        c.raw[k] = FormatNumber(params.Number(k), 17);
      } else if (v->is_string()) {
        c.raw[k] = params.String(k, "");
      } else {
        params.Fail(k, "parameter '" + k + "' must be a number or an expression");
      }
    }
    for (const auto& [k, v] : overrides) {
      if (!c.raw.count(k)) throw InputError(c.file, "parameters", "no parameter '" + k + "' to override");
      c.raw[k] = v;
    }
  }

  void Bodies(std::vector<Table> bodies) {
    if (bodies.empty()) throw InputError(c.file, "", "no [[body]] entries");
    for (Table& t : bodies) {
      const std::string name = t.String("name", "");
      const std::string where = "body '" + name + "'";
      if (name.empty()) t.Fail("name", "a body needs a name");
      BodyDef b;
      b.name = name;
      b.mass = c.Required(t, "mass", where);
      const Eigen::Vector3d in = c.Vector(t, "inertia", where, true);
      b.ixx = in.x();
      b.iyy = in.y();
      b.izz = in.z();
      b.position = c.Point(t, "position", where, true);
      b.wheelset = t.Bool("wheelset", false);
      b.rotor = t.Bool("rotor", false);
      if (b.rotor && b.wheelset) t.Fail("rotor", where + ": a wheelset spins already; it is no rotor");
      b.size = c.Vector(t, "size", where, false);
      // independently rotating wheels, or a torsionally flexible axle
      const bool independent = t.Bool("independent_wheels", false);
      if (independent) b.axle_torsion = 0.0;
      if (t.Has("axle_torsion")) b.axle_torsion = c.Required(t, "axle_torsion", where);
      b.axle_torsion_damping = c.Optional(t, "axle_torsion_damping", where, b.axle_torsion_damping);
      if ((t.Has("independent_wheels") || t.Has("axle_torsion")) && !b.wheelset)
        t.Fail("wheelset", where + ": only a wheelset has an axle");
      if (t.Has("axle_torsion") && !(b.axle_torsion >= 0.0))
        t.Fail("axle_torsion", where + ".axle_torsion must be >= 0 (0: independent wheels)");
      if (!(b.axle_torsion_damping >= 0.0))
        t.Fail("axle_torsion_damping", where + ".axle_torsion_damping must be >= 0");
      if (t.Has("size") && !(b.size.minCoeff() > 0.0))
        t.Fail("size", where + ".size: length, width and height must be > 0");
      if (!(b.mass > 0.0 && b.ixx > 0.0 && b.iyy > 0.0 && b.izz > 0.0))
        t.Fail("mass", where + ": mass and inertias must be positive");
      int which = 0;
      if (const std::string e = MassPropertiesOutsideRange(b.mass, b.ixx, b.iyy, b.izz, &which); !e.empty())
        t.Fail(which == 0 ? "mass" : "inertia", where + "." + e);
      if (!c.bodies.emplace(name, static_cast<int>(m.bodies.size())).second)
        t.Fail("name", where + " is defined twice");
      t.Done();
      m.bodies.push_back(b);
    }
  }

  void LinearElements(std::vector<Table> sections) {
    for (Table& t : sections) {
      LinearElement e;
      const std::string where = Connect(t, e, "element");
      e.point = c.Point(t, "point", where, true);
      e.stiffness = c.Vector(t, "stiffness", where, false);
      e.damping = c.Vector(t, "damping", where, false);
      e.rotational = c.Vector(t, "rotational", where, false);
      e.rotational_damping = c.Vector(t, "rotational_damping", where, false);
      if ((e.stiffness.array() < 0.0).any() || (e.damping.array() < 0.0).any() || (e.rotational.array() < 0.0).any() ||
          (e.rotational_damping.array() < 0.0).any())
        t.Fail("stiffness", where + ": stiffness and damping must be >= 0");
      // a general bushing: full matrices on (dx, dy, dz, rx, ry, rz)
      for (const auto& [key, matrix] :
           {std::pair{"stiffness_matrix", &e.stiffness_matrix}, std::pair{"damping_matrix", &e.damping_matrix}}) {
        const std::vector<std::vector<double>> rows = c.Rows(t, key, where, 6);
        if (rows.empty()) continue;
        if (rows.size() != 6) t.Fail(key, where + "." + key + " must have 6 rows of 6 values");
        for (std::size_t i = 0; i < 6; ++i)
          for (std::size_t j = 0; j < 6; ++j)
            (*matrix)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
        e.coupled = true;
      }
      if (e.coupled && (t.Has("stiffness") || t.Has("damping") || t.Has("rotational") || t.Has("rotational_damping")))
        t.Fail("stiffness_matrix", where +
                                       ": give stiffness_matrix / damping_matrix or stiffness, damping, rotational and "
                                       "rotational_damping, not both");
      // nonlinear characteristics per direction, rows of [deflection, force]
      const char* const directions[6] = {"x", "y", "z", "rx", "ry", "rz"};
      for (std::size_t j = 0; j < 6; ++j) {
        const std::string key = std::string("characteristic_") + directions[j];
        const std::vector<std::vector<double>> rows = c.Rows(t, key.c_str(), where, 2);
        if (rows.empty() && !t.Has(key)) continue;
        Curve& k = e.characteristic[j];
        for (const std::vector<double>& r : rows) {
          k.x.push_back(r[0]);
          k.y.push_back(r[1]);
        }
        std::string bad;
        if (!k.IsValid(&bad) || k.x.size() < 2)
          t.Fail(key, where + "." + key + ": " + (bad.empty() ? "needs two rows or more" : bad));
        if (std::abs(k.At(0.0)) > 1e-9 * std::max(std::abs(k.y.front()), std::abs(k.y.back())))
          t.Fail(key, where + "." + key + " must pass through 0 at 0 (the preload carries the static force)");
      }
      t.Done();
      m.elements.push_back(e);
    }
  }

  void BumpStops(std::vector<Table> sections) {
    for (Table& t : sections) {
      BumpStop s;
      const std::string where = Connect(t, s, "bump stop");
      s.point = c.Point(t, "point", where, true);
      s.axis = c.Axis(t);
      s.clearance = c.Required(t, "clearance", where);
      s.displacement = c.List(t, "displacement", where);
      s.force = c.List(t, "force", where);
      if (s.displacement.size() != s.force.size() || s.displacement.empty())
        t.Fail("force", where + ": displacement and force need the same number of values");
      if (!(s.clearance >= 0.0)) t.Fail("clearance", where + ".clearance must be >= 0 (m)");
      for (std::size_t k = 0; k < s.displacement.size(); ++k) {
        if (!(k == 0 ? s.displacement[0] >= s.clearance : s.displacement[k] > s.displacement[k - 1]))
          t.Fail("displacement",
                 where + ".displacement must increase from the clearance (" + FormatNumber(s.clearance) + " m) on");
        if (!(s.force[k] >= (k == 0 ? 0.0 : s.force[k - 1])))
          t.Fail("force", where + ".force must be >= 0 and not decrease along the displacements");
      }
      t.Done();
      m.stops.push_back(s);
    }
  }

  void Bipolars(std::vector<Table> sections) {
    for (Table& t : sections) {
      BipolarElement e;
      const std::string where = Connect(t, e, "bipolar");
      e.point_a = c.Point(t, "point_a", where, true);
      e.point_b = c.Point(t, "point_b", where, true);
      e.force_of_extension = CurveOf(t, "stiffness", "extension", "extension_force", where);
      e.force_of_rate = CurveOf(t, "damping", "rate", "rate_force", where);
      e.preload = c.Optional(t, "preload", where, 0.0);
      e.series_stiffness = c.Optional(t, "series_stiffness", where, 0.0);
      // a spring or damper that pushes along its motion feeds energy in
      if (t.Has("stiffness") && !(e.force_of_extension.y.back() >= 0.0))
        t.Fail("stiffness", where + ".stiffness must be >= 0 (N/m)");
      if (t.Has("damping") && !(e.force_of_rate.y.back() >= 0.0))
        t.Fail("damping", where + ".damping must be >= 0 (N s/m)");
      if (!(e.series_stiffness >= 0.0)) t.Fail("series_stiffness", where + ".series_stiffness must be >= 0 (N/m)");
      t.Done();
      m.bipolars.push_back(e);
    }
  }

  void Frictions(std::vector<Table> sections) {
    for (Table& t : sections) {
      FrictionElement f;
      const std::string where = Connect(t, f, "friction");
      f.point = c.Point(t, "point", where, true);
      f.axis = c.Axis(t);
      if (t.Has("second_axis")) {
        f.axis2 = c.Axis(t, "second_axis");
        if (f.axis2 == f.axis) t.Fail("second_axis", where + ".second_axis must differ from its axis");
      }
      // the limit F0 + mu |N|: a constant, a normal force's share, or both
      const bool follows = t.Has("normal");
      f.force = follows ? c.Optional(t, "force", where, 0.0) : c.Required(t, "force", where);
      f.velocity = c.Optional(t, "velocity", where, f.velocity);
      f.stiffness = c.Optional(t, "stiffness", where, 0.0);
      if (!(f.force >= 0.0) || !(f.velocity > 0.0)) t.Fail("force", where + ": force must be >= 0 and velocity > 0");
      if (!(f.stiffness >= 0.0)) t.Fail("stiffness", where + ".stiffness must be >= 0 (0: the regularised law)");
      if (follows) {
        f.coefficient = c.Required(t, "coefficient", where);
        if (!(f.coefficient >= 0.0)) t.Fail("coefficient", where + ".coefficient must be >= 0");
        const std::string source = t.String("normal");
        auto named = [&](const auto& list) {
          for (std::size_t i = 0; i < list.size(); ++i)
            if (list[i].name == source) return static_cast<int>(i);
          return -1;
        };
        f.normal.axis = c.Axis(t, "normal_axis", "z");
        if (const int i = named(m.elements); i >= 0) {
          f.normal = {ForceSource::kLinear, i, f.normal.axis};
        } else if (const int s = named(m.stops); s >= 0) {
          f.normal = {ForceSource::kStop, s, f.normal.axis};
        } else if (const int b = named(m.bipolars); b >= 0) {
          if (m.bipolars[static_cast<std::size_t>(b)].series())
            t.Fail("normal",
                   where + ".normal: bipolar '" + source + "' has a damper in series; name its spring instead");
          f.normal = {ForceSource::kBipolar, b, f.normal.axis};
        } else {
          t.Fail("normal", where + ".normal: no element, bump stop or bipolar element named '" + source + "'");
        }
      } else if (t.Has("coefficient") || t.Has("normal_axis")) {
        t.Fail(t.Has("coefficient") ? "coefficient" : "normal_axis",
               where + ": a coefficient needs normal = \"element name\" (the force the limit follows)");
      }
      t.Done();
      m.frictions.push_back(f);
    }
  }

  void Loads(std::vector<Table> sections) {
    for (Table& t : sections) {
      StaticLoad l;
      l.name = t.String("name", "load");
      const std::string where = "load '" + l.name + "'";
      l.body = BodyOf(t, "body", where, false);
      l.point = c.Point(t, "point", where, true);
      l.force = c.Vector(t, "force", where, true);
      t.Done();
      m.loads.push_back(l);
    }
  }

  void Sensors(std::vector<Table> sections) {
    for (Table& t : sections) {
      SensorDef d;
      d.name = t.String("name", "");
      const std::string where = "sensor '" + d.name + "'";
      if (d.name.empty()) t.Fail("name", "a sensor needs a name");
      d.body = BodyOf(t, "body", where, false);
      d.point = c.Point(t, "point", where, true);
      for (const SensorDef& other : m.sensors)
        if (other.name == d.name) t.Fail("name", "two sensors named '" + d.name + "'");
      t.Done();
      m.sensors.push_back(d);
    }
  }

 private:
  int BodyOf(Table& t, const char* key, const std::string& where, bool track_ok) {
    return c.Body(t, key, where, track_ok);
  }
  // what every force element has: a name, a stage and the two bodies it joins
  template <class Element>
  std::string Connect(Table& t, Element& e, const char* kind) {
    e.name = t.String("name", kind);
    e.stage = t.String("stage", "");
    const std::string where = std::string(kind) + " '" + e.name + "'";
    e.body_a = BodyOf(t, "a", where, true);
    e.body_b = BodyOf(t, "b", where, false);
    return where;
  }
  // a characteristic from a linear coefficient or from x and force lists
  Curve CurveOf(Table& t, const char* linear, const char* xs, const char* ys, const std::string& where) {
    Curve k;
    const bool has_lists = t.Has(xs) || t.Has(ys);
    if (t.Has(linear) && has_lists)
      t.Fail(linear, where + ": give " + linear + " or " + xs + " with " + ys + ", not both");
    if (t.Has(linear)) {
      k.x = {0.0, 1.0};
      k.y = {0.0, c.Required(t, linear, where)};
    } else if (has_lists) {
      k.x = c.List(t, xs, where);
      k.y = c.List(t, ys, where);
    }
    std::string bad;
    if (!k.IsValid(&bad)) t.Fail(xs, where + "." + xs + ": " + bad);
    return k;
  }
};

VehicleModel ReadVehicle(const toml_input::Document& doc, const std::string& file, const std::string& stem,
                         const std::map<std::string, std::string>& overrides) {
  Reader r(file);
  Table root = doc.Root();
  r.Parameters(root.Section("parameters"), overrides);
  VehicleModel& m = r.m;
  m.name = root.String("name", stem);
  (void)root.String("source", "");
  // the wheel and rail profiles the vehicle runs on, checked against the
  // run's contact table
  Table profiles = root.Section("profiles");
  m.wheel_profile = profiles.String("wheel", "");
  m.rail_profile = profiles.String("rail", "");
  profiles.Done();
  r.Bodies(root.Sections("body"));
  r.LinearElements(root.Sections("element"));
  r.BumpStops(root.Sections("bump_stop"));
  r.Bipolars(root.Sections("bipolar"));
  r.Frictions(root.Sections("friction"));
  r.Loads(root.Sections("load"));
  r.Sensors(root.Sections("sensor"));
  vehicle_file::ReadJoints(root.Sections("joint"), r.c, &m);
  vehicle_file::ReadGears(root.Sections("gear"), r.c, &m);
  vehicle_file::ReadRacks(root.Sections("rack"), r.c, &m);
  root.Done();
  std::string why;
  if (!m.IsValid(&why)) throw InputError(r.c.file, "", why);
  ComputePreloads(&m);
  return std::move(m);
}

}  // namespace

VehicleModel ReadVehicleFile(const std::filesystem::path& path, const std::map<std::string, std::string>& overrides) {
  return ReadVehicle(toml_input::Document::Read(path), path.string(), path.stem().string(), overrides);
}

VehicleModel ReadVehicleText(const std::string& name, const std::string& text,
                             const std::map<std::string, std::string>& overrides) {
  return ReadVehicle(toml_input::Document(name, text), name, std::filesystem::path(name).stem().string(), overrides);
}

}  // namespace flange::runtime
