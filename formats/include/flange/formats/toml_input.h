// Strict reading of TOML input files: scenarios, vehicle files, track
// layouts and line/arc specs all read through this one layer.
//
// - values are type-checked: a number must be a finite number, an integer a
//   TOML integer, a boolean true or false (a quoted "true" is refused), a
//   choice one of its listed words;
// - a section of the wrong shape ([[run]] where [run] is meant, element = 5
//   where [[element]] tables are meant) is refused, never skipped;
// - keys a reader did not ask for are refused by Done() ("unknown key");
// - every error is one InputError line: file, line, the key's full name and
//   what was expected.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

namespace flange::toml_input {

// One table of a TOML document, or an absent one (every key falls back).
// The table must outlive this view (a Document owns it).
class Table {
 public:
  // file: for messages; table: nullptr for an absent section; name: the
  // section's name for messages ("run", "body 'car body'"; "" the root).
  Table(std::string file, const toml::table* table, std::string name);

  bool present() const { return table_ != nullptr; }
  bool Has(const std::string& key) const;
  // the table's keys in key order (none when absent)
  std::vector<std::string> Keys() const;
  const std::string& file() const { return file_; }
  const std::string& name() const { return name_; }
  // the table's line in its file (0: absent, or made by an override)
  std::size_t line() const { return table_ ? table_->source().begin.line : 0; }
  // the key's full name for messages: "run.speed" ("speed" at the root)
  std::string Name(const std::string& key) const;
  // "line N" of the key (of the table when the key is absent; "" when
  // neither has a line, e.g. a --set override)
  std::string Where(const std::string& key = "") const;
  // InputError naming the file and the key's line, or "<command line>" and
  // "--set run.speed" for a key a --set override gave
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  // the same place as a message prefix, for warnings: "s.toml: line 9" or
  // "<command line>: --set run.speed"
  std::string Place(const std::string& key) const;

  // Numbers: finite, integers accepted. The bounded forms also name the range.
  std::optional<double> OptionalNumber(const std::string& key);
  double Number(const std::string& key, double fallback);
  double Number(const std::string& key);  // required
  double NumberIn(const std::string& key, double fallback, double lo, double hi);
  double Positive(const std::string& key, double fallback);     // > 0
  double NonNegative(const std::string& key, double fallback);  // >= 0
  // A TOML integer (2, not 2.0 or "2") within [lo, hi].
  std::int64_t Integer(const std::string& key, std::int64_t fallback,
                       std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t hi = std::numeric_limits<std::int64_t>::max());
  bool Bool(const std::string& key, bool fallback);
  std::string String(const std::string& key, const std::string& fallback);
  std::string String(const std::string& key);  // required, non-empty
  // One of `choices` (the fallback when absent).
  std::string Choice(const std::string& key, const std::string& fallback, std::initializer_list<const char*> choices);
  // The word mapped to its enum value.
  template <class E>
  E Enum(const std::string& key, E fallback, std::initializer_list<std::pair<const char*, E>> choices);
  // An array of finite numbers of at least min_size entries (absent: empty).
  std::vector<double> Numbers(const std::string& key, std::size_t min_size = 0);
  // An array of strings (absent: empty).
  std::vector<std::string> Strings(const std::string& key);
  // [x, y, z], three finite numbers.
  std::optional<std::array<double, 3>> Triple(const std::string& key);
  // An array of rows of `width` finite numbers each (absent: empty).
  std::vector<std::vector<double>> Rows(const std::string& key, std::size_t width);

  // A [key] sub-table (absent: an absent Table); refused when the key holds
  // anything else, e.g. [[key]].
  Table Section(const std::string& key);
  // The [[key]] tables in order (absent: none); refused when the key holds
  // anything else (key = 5, key = [1, 2], [key]).
  std::vector<Table> Sections(const std::string& key);
  // The raw node for values of a caller's own form (expressions); marks
  // the key as read. nullptr when absent.
  const toml::node* Node(const std::string& key);
  // Marks keys as read without reading them.
  void Use(const std::string& key) { used_.insert(key); }

  // Refuses every key not read: "unknown key run.spede (known: ...)".
  void Done() const;

 private:
  std::string Expected(const std::string& key, const std::string& what) const;
  std::string file_;
  const toml::table* table_;
  std::string name_;
  std::set<std::string> used_;
};

// A parsed file; its root Table reads the top level.
class Document {
 public:
  // Parses text (syntax errors: one line with the file and line).
  Document(const std::filesystem::path& file, const std::string& text);
  // Reads and parses the file.
  static Document Read(const std::filesystem::path& file);
  Table Root() const { return Table(file_, &root_, ""); }
  toml::table& root() { return root_; }  // for command-line overrides
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  toml::table root_;
};

// Applies "section.key=value" overrides (numbers, true/false, TOML arrays
// [..], otherwise strings) to the document, creating sections as needed;
// returns the overridden full key names. Throws InputError naming
// "<command line>" for a malformed one.
std::set<std::string> ApplyOverrides(Document* doc, const std::vector<std::string>& overrides);

template <class E>
E Table::Enum(const std::string& key, E fallback, std::initializer_list<std::pair<const char*, E>> choices) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const std::string word = String(key, "");
  std::string list;
  for (const auto& [w, e] : choices) {
    if (word == w) return e;
    list += (list.empty() ? "" : ", ") + std::string(w);
  }
  Fail(key, Name(key) + ": expected one of " + list + ", got '" + word + "'");
}

}  // namespace flange::toml_input
