// The cases of a scan on this machine's cores: up to `jobs` worker
// processes at a time, one per case (fork), each running its case and
// leaving its record beside its results; a worker that dies (a crash, the
// OOM killer) gives a "failed" record and the scan goes on. Cases are
// handed out in order as workers finish.
#pragma once
#include <atomic>
#include <filesystem>
#include <functional>
#include <vector>

#include "flange/scans/case_record.h"
#include "flange/scans/scan_cases.h"

namespace flange::scans {

// Runs `pending`; done(record) in this process for each case as it finishes.
// When *stop becomes true no further case starts, the running workers get
// SIGTERM and are waited for (their cases are not recorded). Returns the
// number of cases recorded.
int RunLocal(const ScanDefinition& d, const std::vector<const ScanCase*>& pending, const std::filesystem::path& folder,
             int jobs, const std::function<void(const CaseRecord&)>& done, const std::atomic<bool>* stop);

// The machine's cores (at least 1).
int MachineCores();

}  // namespace flange::scans
