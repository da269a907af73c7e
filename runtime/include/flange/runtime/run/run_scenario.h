// A run from scenario to results file, the pipeline in one call:
//   scenario_file.h   read and check the scenario        (ReadScenario)
//   run_setup.h       model, track, initial state, solver (SetUpRun)
//   simulation_loop.h steps, recording, stop criteria     (RunLoop)
//   results_file.h    the results file                    (ResultsFile)
// Progress lines and the summary printed are the applications' (runtime/app).
#pragma once
#include <filesystem>

#include "flange/runtime/run/run_summary.h"
#include "flange/runtime/run/scenario.h"
#include "flange/runtime/run/simulation_loop.h"

namespace flange::runtime {

// Refuses, before any work, a results path (or run.save_state) that is one
// of the run's inputs, or whose folder is missing or not writable. Throws
// InputError.
void CheckRunOutputs(const Scenario& s, const std::filesystem::path& results);

// Sets the run up and creates its results file's series at `results`
// without running it, then removes the file: refuses before any work what
// only the built model can judge, such as an [output] pattern that selects
// no series of this vehicle. Throws InputError as RunScenario would.
void CheckRunSetUp(const Scenario& s, const std::filesystem::path& results);

// Runs the scenario and writes the results file (also when the run stops
// early or is interrupted: then its `complete` attribute is 0); progress,
// when given, sees every output step and then once more the end.
RunSummary RunScenario(const Scenario& s, const std::filesystem::path& results, const ProgressFunction& progress = {});

}  // namespace flange::runtime
