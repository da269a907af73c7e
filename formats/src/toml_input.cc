#include "flange/formats/toml_input.h"

#include <cmath>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"

namespace flange::toml_input {
namespace {

std::string LineOf(const toml::node& n) {
  const auto line = n.source().begin.line;
  return line > 0 ? AtLine(line) : std::string();
}

const char* KindOf(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

std::optional<double> FiniteNumber(const toml::node& n) {
  if (!n.is_number()) return std::nullopt;
  const double v = n.value<double>().value_or(NAN);
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

Table::Table(std::string file, const toml::table* table, std::string name)
    : file_(std::move(file)), table_(table), name_(std::move(name)) {}

bool Table::Has(const std::string& key) const { return table_ && table_->contains(key); }

std::vector<std::string> Table::Keys() const {
  std::vector<std::string> keys;
  if (table_)
    for (const auto& [k, v] : *table_) keys.emplace_back(k.str());
  return keys;
}

std::string Table::Name(const std::string& key) const { return name_.empty() ? key : name_ + "." + key; }

std::string Table::Where(const std::string& key) const {
  if (table_ && !key.empty())
    if (const toml::node* n = table_->get(key)) {
      if (const std::string w = LineOf(*n); !w.empty()) return w;
    }
  return table_ ? LineOf(*table_) : std::string();
}

namespace {
// a key without a line in its file came from the command line (--set)
bool FromCommandLine(const toml::table* table, const std::string& key) {
  if (!table || key.empty()) return false;
  const toml::node* n = table->get(key);
  return n && LineOf(*n).empty();
}
}  // namespace

void Table::Fail(const std::string& key, const std::string& message) const {
  if (FromCommandLine(table_, key)) throw InputError("<command line>", "--set " + Name(key), message);
  throw InputError(file_, Where(key), message);
}

std::string Table::Place(const std::string& key) const {
  if (FromCommandLine(table_, key)) return "<command line>: --set " + Name(key);
  const std::string w = Where(key);
  return w.empty() ? file_ : file_ + ": " + w;
}

std::string Table::Expected(const std::string& key, const std::string& what) const {
  const toml::node* n = table_->get(key);
  return Name(key) + " must be " + what + ", got " + KindOf(*n);
}

std::optional<double> Table::OptionalNumber(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) return std::nullopt;
  const toml::node& n = *table_->get(key);
  if (!n.is_number()) Fail(key, Expected(key, "a number"));
  const std::optional<double> v = FiniteNumber(n);
  if (!v) Fail(key, Name(key) + " must be a finite number, got " + FormatNumber(n.value<double>().value_or(NAN)));
  return v;
}

double Table::Number(const std::string& key, double fallback) { return OptionalNumber(key).value_or(fallback); }

double Table::Number(const std::string& key) {
  const std::optional<double> v = OptionalNumber(key);
  if (!v) Fail(key, "missing " + Name(key) + " (a number)");
  return *v;
}

double Table::NumberIn(const std::string& key, double fallback, double lo, double hi) {
  const double v = Number(key, fallback);
  if (Has(key) && !(v >= lo && v <= hi))
    Fail(key, Name(key) + " must be in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "], got " + FormatNumber(v));
  return v;
}

double Table::Positive(const std::string& key, double fallback) {
  const double v = Number(key, fallback);
  if (Has(key) && !(v > 0.0)) Fail(key, Name(key) + " must be > 0, got " + FormatNumber(v));
  return v;
}

double Table::NonNegative(const std::string& key, double fallback) {
  const double v = Number(key, fallback);
  if (Has(key) && !(v >= 0.0)) Fail(key, Name(key) + " must be >= 0, got " + FormatNumber(v));
  return v;
}

std::int64_t Table::Integer(const std::string& key, std::int64_t fallback, std::int64_t lo, std::int64_t hi) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const toml::node& n = *table_->get(key);
  const std::optional<std::int64_t> v = n.value_exact<std::int64_t>();
  if (!v) Fail(key, Expected(key, "an integer"));
  if (*v < lo || *v > hi)
    Fail(key,
         Name(key) + " must be in " + std::to_string(lo) + " .. " + std::to_string(hi) + ", got " + std::to_string(*v));
  return *v;
}

bool Table::Bool(const std::string& key, bool fallback) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const toml::node& n = *table_->get(key);
  if (!n.is_boolean()) Fail(key, Expected(key, "true or false (unquoted)"));
  return *n.value<bool>();
}

std::string Table::String(const std::string& key, const std::string& fallback) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const toml::node& n = *table_->get(key);
  if (!n.is_string()) Fail(key, Expected(key, "a string"));
  return *n.value<std::string>();
}

std::string Table::String(const std::string& key) {
  const std::string v = String(key, "");
  if (v.empty()) Fail(key, (Has(key) ? "empty " : "missing ") + Name(key));
  return v;
}

std::string Table::Choice(const std::string& key, const std::string& fallback,
                          std::initializer_list<const char*> choices) {
  const std::string v = String(key, fallback);
  std::string list;
  for (const char* c : choices) {
    if (v == c) return v;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  Fail(key, Name(key) + ": expected one of " + list + ", got '" + v + "'");
}

std::vector<double> Table::Numbers(const std::string& key, std::size_t min_size) {
  used_.insert(key);
  std::vector<double> out;
  if (!Has(key)) return out;
  const toml::array* a = table_->get(key)->as_array();
  if (!a) Fail(key, Expected(key, "an array of numbers"));
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::optional<double> v = FiniteNumber((*a)[i]);
    if (!v) Fail(key, Name(key) + "[" + std::to_string(i) + "] must be a finite number, got " + KindOf((*a)[i]));
    out.push_back(*v);
  }
  if (out.size() < min_size)
    Fail(key, Name(key) + " needs at least " + std::to_string(min_size) + " values, got " + std::to_string(out.size()));
  return out;
}

std::vector<std::string> Table::Strings(const std::string& key) {
  used_.insert(key);
  std::vector<std::string> out;
  if (!Has(key)) return out;
  const toml::array* a = table_->get(key)->as_array();
  if (!a) Fail(key, Expected(key, "an array of strings"));
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::optional<std::string> v = (*a)[i].value<std::string>();
    if (!(*a)[i].is_string() || !v)
      Fail(key, Name(key) + "[" + std::to_string(i) + "] must be a string, got " + KindOf((*a)[i]));
    out.push_back(*v);
  }
  return out;
}

std::optional<std::array<double, 3>> Table::Triple(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) return std::nullopt;
  const toml::array* a = table_->get(key)->as_array();
  if (!a || a->size() != 3) Fail(key, Name(key) + " must be [x, y, z], three numbers");
  std::array<double, 3> p{};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::optional<double> v = FiniteNumber((*a)[i]);
    if (!v) Fail(key, Name(key) + " must be [x, y, z], three finite numbers");
    p[i] = *v;
  }
  return p;
}

std::vector<std::vector<double>> Table::Rows(const std::string& key, std::size_t width) {
  used_.insert(key);
  std::vector<std::vector<double>> out;
  if (!Has(key)) return out;
  const toml::array* a = table_->get(key)->as_array();
  if (!a) Fail(key, Expected(key, "an array of rows"));
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::array* row = (*a)[i].as_array();
    const std::string what =
        Name(key) + "[" + std::to_string(i) + "] must hold " + std::to_string(width) + " finite numbers";
    if (!row || row->size() != width) Fail(key, what);
    std::vector<double> r;
    for (std::size_t k = 0; k < width; ++k) {
      const std::optional<double> v = FiniteNumber((*row)[k]);
      if (!v) Fail(key, what);
      r.push_back(*v);
    }
    out.push_back(std::move(r));
  }
  return out;
}

Table Table::Section(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) return Table(file_, nullptr, Name(key));
  const toml::node& n = *table_->get(key);
  if (!n.is_table()) Fail(key, Expected(key, "a table [" + Name(key) + "]"));
  return Table(file_, n.as_table(), Name(key));
}

std::vector<Table> Table::Sections(const std::string& key) {
  used_.insert(key);
  std::vector<Table> out;
  if (!Has(key)) return out;
  const toml::array* a = table_->get(key)->as_array();
  if (!a) Fail(key, Expected(key, "a list of tables [[" + Name(key) + "]]"));
  for (const toml::node& n : *a) {
    if (!n.is_table()) Fail(key, Name(key) + " must be a list of tables [[" + Name(key) + "]], but holds " + KindOf(n));
    out.emplace_back(file_, n.as_table(), Name(key));
  }
  return out;
}

const toml::node* Table::Node(const std::string& key) {
  used_.insert(key);
  return Has(key) ? table_->get(key) : nullptr;
}

void Table::Done() const {
  if (!table_) return;
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    if (used_.count(key)) continue;
    std::string known;
    for (const std::string& u : used_) known += (known.empty() ? "" : ", ") + u;
    const bool section = name_.empty() && (v.is_table() || v.is_array_of_tables());
    const std::string near = ClosestWord(key, std::vector<std::string>(used_.begin(), used_.end()));
    const std::string hint = near.empty() ? std::string() : "; did you mean " + Name(near) + "?";
    const std::string what = (section ? "unknown section [" + key + "]" : "unknown key " + Name(key)) + hint +
                             (known.empty() ? std::string() : " (known: " + known + ")");
    if (FromCommandLine(table_, key)) throw InputError("<command line>", "--set " + Name(key), what);
    throw InputError(file_, LineOf(v), what);
  }
}

Document::Document(const std::filesystem::path& file, const std::string& text) : file_(file.string()) {
  try {
    root_ = toml::parse(text, file_);
  } catch (const toml::parse_error& e) {
    throw InputError(file_, AtLine(e.source().begin.line), std::string(e.description()));
  }
}

Document Document::Read(const std::filesystem::path& file) { return Document(file, ReadTextFile(file)); }

std::set<std::string> ApplyOverrides(Document* doc, const std::vector<std::string>& overrides) {
  std::set<std::string> keys;
  toml::table& root = doc->root();
  for (const std::string& o : overrides) {
    const std::size_t eq = o.find('='), dot = o.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
      throw InputError("<command line>", "--set", "expected section.key=value, got '" + o + "'");
    const std::string sec = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1), val = o.substr(eq + 1);
    if (root.contains(sec) && !root[sec].is_table())
      throw InputError("<command line>", "--set",
                       "'" + sec + "' is not a [" + sec + "] section (a list [[" + sec +
                           "]]?); --set cannot reach it, edit the file");
    if (!root.contains(sec)) root.insert(sec, toml::table{});
    toml::table* t = root[sec].as_table();
    keys.insert(sec + "." + key);
    if (const auto num = ParseNumber(val)) {
      double ip = 0.0;
      // integers stay integers, so that strict integer keys take them
      if (std::isfinite(*num) && std::modf(*num, &ip) == 0.0 && std::abs(*num) < 9e15 &&
          val.find_first_of(".eE") == std::string::npos)
        t->insert_or_assign(key, static_cast<std::int64_t>(*num));
      else t->insert_or_assign(key, *num);
    } else if (val == "true" || val == "false") {
      t->insert_or_assign(key, val == "true");
    } else if (!val.empty() && val.front() == '[') {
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
  return keys;
}

}  // namespace flange::toml_input
