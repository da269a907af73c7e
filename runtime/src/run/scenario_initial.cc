// [initial]: the fixation list and the initial values of coordinates
// (§1.1.7.1.4-5), by body name and coordinate
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flange/formats/text_fields.h"
#include "flange/runtime/vehicle/expression.h"
#include "scenario_sections.h"

namespace flange::runtime::scenario_file {

namespace {
constexpr const char* kCoordinates[6] = {"x", "y", "z", "roll", "pitch", "yaw"};

// "BODY.COORDINATE" (and "_rate" when rates may be named); false when the
// coordinate is not one of the six
bool SplitKey(const std::string& key, bool rates, InitialValue* out) {
  const std::size_t dot = key.rfind('.');
  if (dot == std::string::npos || dot == 0) return false;
  out->body = key.substr(0, dot);
  std::string c = key.substr(dot + 1);
  out->rate = rates && c.size() > 5 && c.compare(c.size() - 5, 5, "_rate") == 0;
  if (out->rate) c.resize(c.size() - 5);
  for (int k = 0; k < 6; ++k)
    if (c == kCoordinates[k]) {
      out->coordinate = static_cast<Coordinate>(k);
      return true;
    }
  // a joint's own coordinate (joint.h), its body's name a joint's
  out->joint = c == "coordinate";
  return out->joint;
}
}  // namespace

void ReadInitialSection(Table t, Scenario* s) {
  if (!t.present()) return;
  const std::string form = "BODY.C with C one of x, y, z, roll, pitch, yaw (m, rad)";
  for (const std::string& f : t.Strings("fixed")) {
    InitialValue v;
    if (!SplitKey(f, false, &v) || v.joint) t.Fail("fixed", "initial.fixed: '" + f + "' is not " + form);
    s->fixed.push_back(v);
  }
  for (const std::string& key : t.Keys()) {
    if (key == "fixed") continue;
    InitialValue v;
    if (!SplitKey(key, true, &v))
      t.Fail(key, "initial: '" + key + "' is not " + form + ", JOINT.coordinate (rad or m) or their rate C_rate");
    const toml::node* n = t.Node(key);
    if (n->is_number()) {
      v.value = n->value<double>().value_or(0.0);
    } else if (n->is_string()) {
      try {
        v.value =
            EvaluateExpression(n->value<std::string>().value_or(""), [](const std::string&, double*) { return false; });
      } catch (const std::invalid_argument& e) {
        t.Fail(key, t.Name(key) + ": " + e.what());
      }
    } else {
      t.Fail(key, t.Name(key) + " must be a number or an expression in quotes");
    }
    // a joint may start turned by up to a half turn (a pendulum held out)
    const double limit = v.rate ? kMaxSpeed : v.joint ? std::numbers::pi : 1.0;
    if (!std::isfinite(v.value) || std::abs(v.value) > limit)
      t.Fail(key, t.Name(key) + " must be finite and within " +
                      (v.rate    ? FormatNumber(kMaxSpeed) + " m/s"
                       : v.joint ? std::string("pi rad (or m)")
                                 : std::string("1 m or rad")) +
                      " of the rest state");
    s->initial_values.push_back(v);
  }
  t.Done();
}

}  // namespace flange::runtime::scenario_file
