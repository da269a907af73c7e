// Numeric CSV tables with one header row of column names (e.g. y_mm,dr_mm).
// Lines starting with '#' and blank lines are skipped.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace flange {

struct CsvTable {
  std::vector<std::string> names;            // column names from the header row
  std::vector<std::vector<double>> columns;  // one vector per column, same length
  const std::vector<double>& Column(const std::string& name, const std::string& file) const;
};

// Throws InputError naming the file and line on a missing header, a row with
// the wrong number of fields or a field that is not a number; `required`
// column names must all be present.
CsvTable ReadCsvTable(const std::filesystem::path& file, const std::vector<std::string>& required = {});

// Formats and writes atomically (beside, then rename). %.9g per value.
// Throws InputError (naming `file`, the column and row) at a non-finite value.
std::string FormatCsvTable(const CsvTable& table, const std::string& file = "<csv>");

// One number as a CSV field: %.<significant>g, or (CsvFixed) %.<decimals>f.
// NaN stands for "not available" and is an empty field; an infinity is
// refused with an InputError naming `file` and `field`, so that no CSV flange
// writes holds "nan" or "inf".
std::string CsvNumber(double v, const std::string& file, const std::string& field, int significant = 9);
std::string CsvFixed(double v, int decimals, const std::string& file, const std::string& field);
void WriteCsvTable(const std::filesystem::path& file, const CsvTable& table);

}  // namespace flange
