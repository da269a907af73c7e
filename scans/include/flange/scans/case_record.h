// What a scan keeps of each case, and its journal: one JSON line per
// finished case appended to <folder>/journal.jsonl (and synced) once the
// case's results file is in place. A scan started again reads the journal
// and runs only the cases missing from it (or whose key changed); a line
// cut short by a kill is ignored.
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace flange::scans {

struct CaseRecord {
  int id = 0;
  std::string key;                 // the case's key (scan_cases.h)
  std::string status;              // the run's status ("completed", "derailed: ..."), or "failed: <why>"
  bool ok = false;                 // completed or settled
  std::vector<double> values;      // per quantity of the definition, NaN when not available
  std::vector<std::string> units;  // per quantity
  std::string notes;               // why quantities are not available ("; " separated)
  std::string results;             // the results file, relative to the scan folder ("" when none)
  double wall = 0;                 // s, the case's run time (not in the summary: it differs between runs)
};

// One line of JSON (numbers as the shortest text that reads back exactly,
// NaN as null).
std::string RecordLine(const CaseRecord& r);
// nullopt for a line that is not a whole record.
std::optional<CaseRecord> ParseRecordLine(const std::string& line);

class Journal {
 public:
  explicit Journal(std::filesystem::path file) : file_(std::move(file)) {}
  // The records by case id (a later line for the same case replaces an earlier one).
  std::map<int, CaseRecord> Read() const;
  // Appends one record and syncs it to disk.
  void Append(const CaseRecord& r) const;
  // Ends a last line cut short by a kill, so that the next record starts a line of its own.
  void Repair() const;
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace flange::scans
