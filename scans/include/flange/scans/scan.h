// A scan from its file to its summary, whatever runs the cases:
//   Scan scan(file, folder)   read the scan file, expand the cases
//   scan.Prepare(flange)      build the prepared inputs, check every case's scenario
//   scan.Pending()            the cases the journal does not hold yet
//   (an executor runs them: local_pool.h here, MPI in tools/scan_mpi.cc)
//   scan.Record(r)            journal a finished case, report progress
//   scan.Finish()             the summary files
// Nothing runs before every case's scenario has been read without error.
#pragma once
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "flange/scans/case_record.h"
#include "flange/scans/preparation.h"
#include "flange/scans/scan_cases.h"
#include "flange/scans/scan_file.h"

namespace flange::scans {

class Scan {
 public:
  // Reads the scan file (InputError on a malformed one); folder: the scan's
  // output folder, created when missing (its parent must exist).
  Scan(const std::filesystem::path& file, const std::filesystem::path& folder);

  const ScanDefinition& definition() const { return def_; }
  const std::vector<ScanCase>& cases() const { return cases_; }
  const std::filesystem::path& folder() const { return folder_; }

  // Builds the missing prepared inputs with `flange`, reads every case's
  // scenario and sets the first case to run up with its results file's
  // series (not run); throws InputError for the first that fails.
  // progress: lines for the user (may be empty).
  PreparationCounts Prepare(const std::filesystem::path& flange,
                            const std::function<void(const std::string&)>& progress);

  // The cases not in the journal (or journaled with another key).
  std::vector<const ScanCase*> Pending() const;
  int journaled() const { return static_cast<int>(records_.size()); }

  // Journals a finished case; returns its progress line.
  std::string Record(const CaseRecord& r);

  // Writes the summary; the line to print.
  std::string Finish();

  int failed() const;  // cases that did not complete or settle

 private:
  ScanDefinition def_;
  std::vector<ScanCase> cases_;
  std::filesystem::path folder_;
  Journal journal_;
  std::map<int, CaseRecord> records_;
  int pending_ = 0;  // cases not in the journal when the scan started
  int done_now_ = 0;
  double wall_now_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace flange::scans
