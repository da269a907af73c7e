#include "flange/formats/csv_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/finite_values.h"
#include "flange/formats/text_fields.h"

namespace flange {
namespace {

std::vector<std::string_view> SplitCommas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(Trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

const std::vector<double>& CsvTable::Column(const std::string& name, const std::string& file) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw InputError(file, "header", "missing column '" + name + "'");
  return columns[static_cast<std::size_t>(it - names.begin())];
}

CsvTable ReadCsvTable(const std::filesystem::path& path, const std::vector<std::string>& required) {
  const std::string file = path.string();
  const std::string text = ReadTextFile(path);
  CsvTable t;
  std::size_t line_no = 0;
  for (std::string_view raw : SplitLines(text)) {
    ++line_no;
    const std::string_view line = Trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> fields = SplitCommas(line);
    if (t.names.empty()) {
      for (std::string_view f : fields) {
        if (f.empty()) throw InputError(file, AtLine(line_no), "empty column name in the header row");
        if (ParseNumber(f))
          throw InputError(file, AtLine(line_no), "expected a header row of column names, got numbers");
        t.names.emplace_back(f);
      }
      t.columns.resize(t.names.size());
      continue;
    }
    if (fields.size() != t.names.size())
      throw InputError(file, AtLine(line_no),
                       "expected " + std::to_string(t.names.size()) + " fields, got " + std::to_string(fields.size()));
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const auto v = ParseNumber(fields[i]);
      if (!v)
        throw InputError(file, AtLine(line_no),
                         "field " + std::to_string(i + 1) + " ('" + std::string(fields[i]) + "') is not a number");
      t.columns[i].push_back(*v);
    }
  }
  if (t.names.empty()) throw InputError(file, "", "no header row (expected column names such as y_mm,dr_mm)");
  for (const std::string& name : required) t.Column(name, file);
  return t;
}

std::string CsvNumber(double v, const std::string& file, const std::string& field, int significant) {
  RequireFinite(&v, 1, file, field, /*gaps=*/true);  // NaN: an empty field
  return std::isnan(v) ? std::string() : FormatNumber(v, significant);
}

std::string CsvFixed(double v, int decimals, const std::string& file, const std::string& field) {
  RequireFinite(&v, 1, file, field, /*gaps=*/true);  // NaN: an empty field
  return std::isnan(v) ? std::string() : FormatFixed(v, decimals);
}

std::string FormatCsvTable(const CsvTable& t, const std::string& file) {
  std::string out;
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    if (i) out += ',';
    out += t.names[i];
  }
  out += '\n';
  const std::size_t rows = t.columns.empty() ? 0 : t.columns.front().size();
  char buf[40];
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const double v = t.columns[c][r];
      RequireFinite(&v, 1, file, "column " + t.names[c] + " row " + std::to_string(r + 1));
      std::snprintf(buf, sizeof buf, "%s%.9g", c ? "," : "", v);
      out += buf;
    }
    out += '\n';
  }
  return out;
}

void WriteCsvTable(const std::filesystem::path& file, const CsvTable& t) {
  WriteTextAtomically(file, FormatCsvTable(t, file.string()));
}

}  // namespace flange
