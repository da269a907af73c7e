#include "flange/scans/scan_file.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/formats/toml_input.h"

namespace flange::scans {
namespace {

namespace ti = toml_input;

// A TOML value as a --set or command-line value; nullopt for tables.
std::optional<Value> ValueOf(const toml::node& n) {
  Value v;
  if (const auto* i = n.as_integer()) {
    v.text = std::to_string(i->get());
    v.number = static_cast<double>(i->get());
  } else if (const auto* f = n.as_floating_point()) {
    if (!std::isfinite(f->get())) return std::nullopt;
    v.text = ShortestNumber(f->get());
    v.number = f->get();
  } else if (const auto* b = n.as_boolean()) {
    v.text = b->get() ? "true" : "false";
    v.flag = true;
  } else if (const auto* s = n.as_string()) {
    v.text = s->get();
  } else if (const auto* a = n.as_array()) {
    std::ostringstream os;
    os << toml::toml_formatter(*a, toml::format_flags::none);
    v.text = os.str();
  } else {
    return std::nullopt;
  }
  return v;
}

std::size_t LineOf(const toml::node& n) { return n.source().begin.line; }

[[noreturn]] void FailAt(const std::string& file, std::size_t line, const std::string& message) {
  throw InputError(file, line ? AtLine(line) : "", message);
}

// The overrides of [set]: "section.key" quoted, or nested tables, flattened.
void Flatten(const std::string& file, const toml::table& t, const std::string& prefix, std::vector<std::string>* out,
             std::vector<std::string>* keys) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table()) {
      Flatten(file, *sub, key, out, keys);
      continue;
    }
    const std::optional<Value> v = ValueOf(node);
    if (!v) FailAt(file, LineOf(node), "set." + key + ": expected a finite number, string, boolean or array");
    if (key.find('.') == std::string::npos)
      FailAt(file, LineOf(node), "set." + key + ": expected a scenario key section.key (e.g. \"run.duration\")");
    out->push_back(key + "=" + v->text);
    keys->push_back(key);
  }
}

bool ValidName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
  });
}

struct PrepareKind {
  const char* name;
  const char* command;
  const char* sets;
};
constexpr PrepareKind kPrepareKinds[] = {{"contact_table", "contact-table", "contact.table"},
                                         {"irregularities", "irregularities", "irregularities.file"}};

Parameter ReadParameter(ti::Table& p, const std::vector<Parameter>& earlier, const std::vector<Prepare>& prepare) {
  Parameter par;
  par.key = p.String("key");
  par.line = p.line();
  if (par.key.find('.') == std::string::npos || par.key.front() == '.' || par.key.back() == '.')
    p.Fail("key", p.Name("key") +
                      ": expected a scenario key section.key (e.g. run.speed_kmh) or prepare.NAME.OPTION, "
                      "got '" +
                      par.key + "'");
  if (par.key.rfind("prepare.", 0) == 0) {
    const std::string rest = par.key.substr(8);
    const std::size_t dot = rest.find('.');
    const std::string section = rest.substr(0, dot);
    const bool known = std::any_of(prepare.begin(), prepare.end(), [&](const Prepare& q) { return q.name == section; });
    if (dot == std::string::npos || dot + 1 == rest.size() || !known)
      p.Fail("key",
             p.Name("key") + ": '" + par.key + "' names no option of a [prepare.*] section of this file " +
                 "(expected prepare.contact_table.OPTION or prepare.irregularities.OPTION with the section present)");
  }
  for (const Parameter& e : earlier)
    if (e.key == par.key)
      p.Fail("key",
             p.Name("key") + ": '" + par.key + "' is varied twice (also at line " + std::to_string(e.line) + ")");
  const bool has_values = p.Has("values"), has_range = p.Has("range");
  if (has_values == has_range)
    p.Fail("", "parameter '" + par.key + "': expected either values = [...] or range = [from, to, step]");
  if (has_values) {
    const toml::node* n = p.Node("values");
    const toml::array* a = n->as_array();
    if (!a) p.Fail("values", p.Name("values") + ": expected a list of values, e.g. [100, 140]");
    if (a->empty()) p.Fail("values", p.Name("values") + ": the list is empty (a parameter needs at least one value)");
    for (const toml::node& item : *a) {
      const std::optional<Value> v = ValueOf(item);
      if (!v) p.Fail("values", p.Name("values") + ": expected finite numbers, strings, booleans or arrays");
      par.values.push_back(*v);
    }
  } else {
    const std::vector<double> r = p.Numbers("range");
    if (r.size() != 3 || !(r[2] > 0.0) || r[1] < r[0])
      p.Fail("range", p.Name("range") + ": expected [from, to, step] with to >= from and step > 0");
    const double count = std::floor((r[1] - r[0]) / r[2] * (1.0 + 1e-12) + 1e-9) + 1.0;
    if (count > 100000)
      p.Fail("range", p.Name("range") + ": gives " + ShortestNumber(count) + " values (at most 100000)");
    for (int i = 0; i < static_cast<int>(count); ++i) {
      // each value from its index (no accumulated rounding), e.g. 0.1 + 2 * 0.1
      const double x = r[0] + i * r[2];
      par.values.push_back({ShortestNumber(x), x, false});
    }
  }
  par.zip = p.String("zip", "");
  if (!par.zip.empty()) {
    const auto it = std::find_if(earlier.begin(), earlier.end(), [&](const Parameter& e) { return e.key == par.zip; });
    if (it == earlier.end())
      p.Fail("zip", p.Name("zip") + ": '" + par.zip + "' is not a parameter given before this one");
    if (it->values.size() != par.values.size())
      p.Fail("zip", p.Name("zip") + ": " + std::to_string(par.values.size()) + " values zipped with '" + par.zip +
                        "', which has " + std::to_string(it->values.size()) + " (zipped lists have equal lengths)");
    if (!it->zip.empty()) par.zip = it->zip;  // zipped with the factor's first parameter
  }
  p.Done();
  return par;
}

Quantity ReadQuantity(ti::Table& c) {
  Quantity q;
  q.line = c.line();
  q.name = c.String("name");
  if (!ValidName(q.name))
    c.Fail("name",
           c.Name("name") + ": expected letters, digits, '_', '.' or '-' (a column name), got '" + q.name + "'");
  if (c.Has("variable") == c.Has("comfort"))
    c.Fail("", "collect '" + q.name + "': expected either variable = \"...\" (a results series) or comfort = \"...\"");
  if (c.Has("variable")) {
    q.variable = c.String("variable");
    const std::string f = c.String("functional", "max");
    try {
      q.functional = analysis::ParseFunctional(f);
    } catch (const std::invalid_argument& e) {
      c.Fail("functional", c.Name("functional") + ": " + e.what());
    }
    const bool min_type = q.functional.kind == analysis::Functional::Kind::kMin ||
                          (q.functional.kind == analysis::Functional::Kind::kExtremes && !q.functional.maxima);
    q.smallest = c.Choice("of_series", min_type ? "smallest" : "largest", {"largest", "smallest"}) == "smallest";
    const std::vector<double> w = c.Numbers("window");
    if (c.Has("window")) {
      if (w.size() != 2 || !(w[1] > w[0])) c.Fail("window", c.Name("window") + ": expected [from, to] in m, to > from");
      q.from = w[0];
      q.to = w[1];
    }
    q.lowpass = c.NonNegative("lowpass", 0.0);
    q.sliding = c.NonNegative("sliding_mean", 0.0);
  } else {
    q.kind = Quantity::Kind::kComfort;
    q.comfort = c.Choice("comfort", "nmv",
                         {"nmv", "nvd", "sperling_lateral", "sperling_vertical", "cc_x_max", "cc_y_max", "cc_z_max"});
    q.sensor = c.String("sensor");
  }
  c.Done();
  return q;
}

}  // namespace

const std::vector<std::string>& RunQuantityNames() {
  static const std::vector<std::string> names = {"simulated", "max_lateral",  "max_Q",
                                                 "max_Y",     "max_L_over_V", "min_safety_factor"};
  return names;
}

ScanDefinition ReadScanFile(const std::filesystem::path& path) {
  ScanDefinition d;
  d.file = std::filesystem::absolute(path).lexically_normal();
  ti::Document doc = ti::Document::Read(path);
  const std::string file = path.string();
  ti::Table root = doc.Root();
  const std::string scenario = root.String("scenario");
  d.scenario = (d.file.parent_path() / scenario).lexically_normal();
  if (!std::filesystem::is_regular_file(d.scenario))
    root.Fail("scenario", "scenario: no such file '" + scenario + "' (relative to the scan file's folder)");
  std::vector<std::string> set_keys;
  if (root.Has("set")) {
    const toml::node* n = root.Node("set");
    if (!n->is_table()) root.Fail("set", "set: expected a [set] section of scenario keys");
    Flatten(file, *n->as_table(), "", &d.sets, &set_keys);
  }
  ti::Table prep = root.Section("prepare");
  for (const PrepareKind& k : kPrepareKinds) {
    if (!prep.Has(k.name)) continue;
    const toml::node* n = prep.Node(k.name);
    if (!n->is_table()) prep.Fail(k.name, prep.Name(k.name) + ": expected a [prepare." + k.name + "] section");
    Prepare p{k.name, k.command, k.sets, {}, LineOf(*n)};
    for (const auto& [key, node] : *n->as_table()) {
      const std::optional<Value> v = ValueOf(node);
      if (!v || node.is_array())
        FailAt(file, LineOf(node),
               "prepare." + std::string(k.name) + "." + std::string(key.str()) +
                   ": expected a number, string or boolean (an option of flange " + k.command + ")");
      p.options.emplace_back(std::string(key.str()), *v);
    }
    for (const std::string& s : set_keys)
      if (s == k.sets)
        FailAt(file, p.line,
               std::string("prepare.") + k.name + " and set." + s + " both give the scenario's " + s + " (keep one)");
    d.prepare.push_back(p);
  }
  prep.Done();
  for (const std::string& name : RunQuantityNames()) {
    Quantity q;
    q.kind = Quantity::Kind::kRun;
    q.name = q.run = name;
    d.quantities.push_back(q);
  }
  for (ti::Table& p : root.Sections("parameter")) {
    d.parameters.push_back(ReadParameter(p, d.parameters, d.prepare));
    const Parameter& par = d.parameters.back();
    for (const std::string& s : set_keys)
      if (s == par.key) p.Fail("key", p.Name("key") + ": '" + s + "' is both varied and in [set] (keep one)");
    for (const Prepare& q : d.prepare)
      if (par.key == q.sets)
        p.Fail("key", p.Name("key") + ": '" + par.key + "' is made by [prepare." + q.name +
                          "]; vary its options (prepare." + q.name + ".OPTION) instead");
  }
  if (d.parameters.empty()) root.Fail("", "no [[parameter]]: a scan varies at least one key");
  for (ti::Table& c : root.Sections("collect")) {
    Quantity q = ReadQuantity(c);
    for (const Quantity& e : d.quantities)
      if (e.name == q.name)
        c.Fail("name", c.Name("name") + ": '" + q.name + "' is already a column of the summary" +
                           (e.kind == Quantity::Kind::kRun ? " (a run quantity)" : ""));
    if (q.name == "case" || q.name == "status" || q.name == "ok")
      c.Fail("name", c.Name("name") + ": '" + q.name + "' is a column of its own in the summary");
    d.quantities.push_back(q);
  }
  root.Done();
  d.text = ReadTextFile(path);
  return d;
}

}  // namespace flange::scans
