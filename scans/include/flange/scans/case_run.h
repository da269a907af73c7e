// One case of a scan: its scenario read with the case's overrides, run to
// <folder>/cases/case_NNNN.h5 (written beside, then renamed: never half
// written), and its quantities evaluated from the run's summary and the
// results file. A case whose run stops (derailment, solver failure) keeps
// its status and the quantities of what it ran; one that cannot run at all
// is "failed: <why>".
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "flange/runtime/run/run_summary.h"
#include "flange/runtime/run/scenario.h"
#include "flange/scans/case_record.h"
#include "flange/scans/scan_cases.h"

namespace flange::scans {

// The overrides of the case with its prepared inputs' paths in `folder`.
std::vector<std::string> CaseOverrides(const ScanCase& c, const std::filesystem::path& folder);

// The case's scenario (ReadScenario with its overrides). Throws InputError
// naming the scan file, the case and its parameter values.
runtime::Scenario ReadCaseScenario(const ScanDefinition& d, const ScanCase& c, const std::filesystem::path& folder);

// "run.speed_kmh = 120, prepare.contact_table.inclination = 1:40"
std::string DescribeCase(const ScanDefinition& d, const ScanCase& c);

// Runs check; an InputError it throws comes out again naming the scan
// file, the case and its parameter values.
void InCase(const ScanDefinition& d, const ScanCase& c, const std::function<void()>& check);

// "cases/case_0003.h5"
std::string CaseResultsName(const ScanCase& c);

CaseRecord RunCase(const ScanDefinition& d, const ScanCase& c, const std::filesystem::path& folder);

// The quantities of a finished run (NaN and a note for each one that cannot
// be evaluated from the results, e.g. a series not recorded).
void EvaluateQuantities(const ScanDefinition& d, const runtime::RunSummary& sum, const std::filesystem::path& results,
                        CaseRecord* r);

}  // namespace flange::scans
