// The run pipeline's last step: the results file, written as the run goes
// from the recorder's output steps (recorder.h), with the run's scenario,
// inputs, derailment limits, status and solver counts. Internal to the
// runtime (run_scenario.cc).
#pragma once
#include <cstddef>
#include <filesystem>

#include "flange/formats/h5file.h"
#include "flange/runtime/run/run_setup.h"
#include "flange/runtime/run/run_summary.h"
#include "flange/runtime/run/scenario.h"
#include "recorder.h"

namespace flange::runtime {

// The results file as the run goes (streamed, so that memory stays flat
// with the run's duration): created beside the target when the run starts,
// marked incomplete (complete 0, status "running"), the recorder's output
// steps appended in blocks of kBlock and flushed to disk, so that a run
// killed outright leaves `<target>.part-<pid>` readable up to its last
// block; Finish() writes the status and solver counts and renames the file
// into place. The scenario's [output] section chooses the series and their
// storage.
class ResultsFile {
 public:
  static constexpr std::size_t kBlock = 1024;  // output steps per block (the datasets' chunk)
  ResultsFile(const std::filesystem::path& results, const Scenario& s, const RunSetup& setup);
  void Record(double t, const double* x, RunSummary* sum);
  const VehicleRecorder& recorder() const { return recorder_; }
  void Finish(const RunSummary& sum);

 private:
  h5::Writer out_;
  VehicleRecorder recorder_;
};

}  // namespace flange::runtime
