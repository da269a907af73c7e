#include "flange/formats/column_file.h"

#include <cmath>
#include <string>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"

namespace flange {

std::vector<std::vector<double>> ReadColumnFile(const std::filesystem::path& path, std::size_t count,
                                                std::size_t min_rows) {
  const std::string file = path.string();
  const std::string text = ReadTextFile(path);
  std::vector<std::vector<double>> columns(count);
  std::size_t line_no = 0;
  for (std::string_view raw : SplitLines(text)) {
    ++line_no;
    const std::string_view line = Trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> fields = SplitFields(line);
    if (fields.size() != count)
      throw InputError(
          file, AtLine(line_no),
          "expected " + std::to_string(count) + " numbers, got " + std::to_string(fields.size()) + " fields");
    for (std::size_t k = 0; k < count; ++k) {
      const auto v = ParseNumber(fields[k]);
      if (!v || !std::isfinite(*v))
        throw InputError(
            file, AtLine(line_no),
            "field " + std::to_string(k + 1) + " ('" + std::string(fields[k]) + "') is not a finite number");
      if (k == 0 && !columns[0].empty() && !(*v > columns[0].back()))
        throw InputError(
            file, AtLine(line_no),
            "the first column must increase, got " + FormatNumber(*v) + " after " + FormatNumber(columns[0].back()));
      columns[k].push_back(*v);
    }
  }
  if (columns[0].size() < min_rows)
    throw InputError(
        file, "",
        "expected at least " + std::to_string(min_rows) + " rows of numbers, got " + std::to_string(columns[0].size()));
  return columns;
}

}  // namespace flange
