// The numbers of a vehicle file: named parameters with expressions, and
// the typed readers of a section's numbers, vectors, lists and rows that
// evaluate them (every error an InputError naming the file and line).
// Internal to the runtime (vehicle_file.cc).
#pragma once
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/formats/toml_input.h"
#include "flange/runtime/vehicle/expression.h"
#include "flange/runtime/vehicle/vehicle_model.h"

namespace flange::runtime::vehicle_file {

using toml_input::Table;

struct Values {
  std::string file;
  std::map<std::string, std::string> raw;  // parameter expressions
  std::map<std::string, double> values;    // evaluated parameters
  std::set<std::string> evaluating;
  std::map<std::string, int> bodies;  // body names, in the model's order

  // the body a section's `key` names; -1 for "track" where track_ok
  int Body(Table& t, const char* key, const std::string& where, bool track_ok) {
    const std::string name = t.String(key, "");
    if (track_ok && name == "track") return -1;
    const auto it = bodies.find(name);
    if (it == bodies.end()) t.Fail(key, where + "." + key + ": unknown body '" + name + "'");
    return it->second;
  }

  double Parameter(const std::string& name, std::size_t line) {
    if (const auto it = values.find(name); it != values.end()) return it->second;
    const auto it = raw.find(name);
    if (it == raw.end()) return NAN;
    if (!evaluating.insert(name).second)
      throw InputError(file, AtLine(line), "parameter '" + name + "' refers to itself");
    const double v = Evaluate(it->second, line, "parameter '" + name + "'");
    evaluating.erase(name);
    values[name] = v;
    return v;
  }
  double Evaluate(const std::string& text, std::size_t line, const std::string& what) {
    double v = NAN;
    try {
      v = EvaluateExpression(text, [&](const std::string& n, double* out) {
        if (!raw.count(n)) return false;
        *out = Parameter(n, line);
        return true;
      });
    } catch (const std::invalid_argument& e) {
      throw InputError(file, AtLine(line), what + ": " + e.what());
    }
    if (!std::isfinite(v)) throw InputError(file, AtLine(line), what + " is not a finite number ('" + text + "')");
    return v;
  }
  // a number or an expression string, finite
  double Number(const toml::node& n, const std::string& what) {
    const std::size_t line = n.source().begin.line;
    if (n.is_number()) {
      const double v = n.value<double>().value_or(NAN);
      if (!std::isfinite(v)) throw InputError(file, AtLine(line), what + " must be a finite number");
      return v;
    }
    if (auto s = n.value<std::string>()) return Evaluate(*s, line, what);
    throw InputError(file, AtLine(line), what + " must be a number or an expression");
  }
  double Required(Table& t, const char* key, const std::string& where) {
    const toml::node* n = t.Node(key);
    if (!n) throw InputError(file, t.Where(), where + ": missing '" + key + "'");
    return Number(*n, where + "." + key);
  }
  double Optional(Table& t, const char* key, const std::string& where, double fallback) {
    return t.Has(key) ? Required(t, key, where) : fallback;
  }
  Eigen::Vector3d Vector(Table& t, const char* key, const std::string& where, bool required) {
    const toml::node* n = t.Node(key);
    if (!n) {
      if (required) throw InputError(file, t.Where(), where + ": missing '" + key + "'");
      return Eigen::Vector3d::Zero();
    }
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3)
      throw InputError(file, AtLine(n->source().begin.line), where + "." + key + " must be an array of 3 values");
    return Eigen::Vector3d(Number((*a)[0], where + "." + key), Number((*a)[1], where + "." + key),
                           Number((*a)[2], where + "." + key));
  }
  // a point of the vehicle (m, vehicle frame): within kMaxVehiclePoint of its origin
  Eigen::Vector3d Point(Table& t, const char* key, const std::string& where, bool required) {
    const Eigen::Vector3d p = Vector(t, key, where, required);
    if (!(p.cwiseAbs().maxCoeff() <= kMaxVehiclePoint))
      t.Fail(key,
             where + "." + key + " must lie within " + FormatNumber(kMaxVehiclePoint) + " m of the vehicle's origin");
    return p;
  }
  std::vector<double> List(Table& t, const char* key, const std::string& where) {
    std::vector<double> out;
    const toml::node* n = t.Node(key);
    const toml::array* a = n ? n->as_array() : nullptr;
    if (!a) throw InputError(file, t.Where(key), where + ": '" + key + "' must be an array of numbers");
    for (const toml::node& v : *a) out.push_back(Number(v, where + "." + key));
    return out;
  }
  // rows of `width` numbers or expressions (absent: none)
  std::vector<std::vector<double>> Rows(Table& t, const char* key, const std::string& where, std::size_t width) {
    std::vector<std::vector<double>> out;
    const toml::node* n = t.Node(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    const std::string what = where + "." + key;
    if (!a) throw InputError(file, t.Where(key), what + " must be an array of rows of " + std::to_string(width));
    for (const toml::node& row : *a) {
      const toml::array* r = row.as_array();
      if (!r || r->size() != width)
        throw InputError(file, AtLine(row.source().begin.line),
                         what + ": every row must hold " + std::to_string(width) + " values");
      std::vector<double> numbers;
      for (const toml::node& v : *r) numbers.push_back(Number(v, what));
      out.push_back(numbers);
    }
    return out;
  }
  int Axis(Table& t, const char* key = "axis", const char* fallback = "y") {
    const std::string axis = t.Choice(key, fallback, {"x", "y", "z"});
    return axis == "x" ? 0 : axis == "y" ? 1 : 2;
  }
};

}  // namespace flange::runtime::vehicle_file
