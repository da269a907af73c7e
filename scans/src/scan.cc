#include "flange/scans/scan.h"

#include <cmath>
#include <cstdio>

#include <set>

#include "flange/formats/error.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/vehicle/vehicle_file.h"
#include "flange/scans/case_run.h"
#include "flange/scans/summary.h"

namespace flange::scans {
namespace {

std::string Duration(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s) / 3600, static_cast<int>(s) % 3600 / 60);
  return buf;
}

}  // namespace

Scan::Scan(const std::filesystem::path& file, const std::filesystem::path& folder)
    : def_(ReadScanFile(file)),
      cases_(ExpandCases(def_)),
      folder_(std::filesystem::absolute(folder).lexically_normal()),
      journal_(folder_ / "journal.jsonl") {
  std::error_code ec;
  if (std::filesystem::exists(folder_, ec) && !std::filesystem::is_directory(folder_, ec))
    throw InputError(folder.string(), "", "the scan's output folder is a file (expected a folder)");
  if (!std::filesystem::is_directory(folder_.parent_path(), ec))
    throw InputError(folder.string(), "", "the folder it would be created in does not exist");
  std::filesystem::create_directories(folder_ / "cases");
  // results left by a case killed while running (written beside, never renamed)
  for (const auto& e : std::filesystem::directory_iterator(folder_ / "cases"))
    if (e.path().filename().string().find(".part-") != std::string::npos || e.path().extension() == ".record")
      std::filesystem::remove(e.path(), ec);
  journal_.Repair();
  for (auto& [id, r] : journal_.Read())
    if (id >= 1 && id <= static_cast<int>(cases_.size()) && cases_[static_cast<std::size_t>(id - 1)].key == r.key &&
        r.values.size() == def_.quantities.size())
      records_[id] = r;
  pending_ = static_cast<int>(cases_.size() - records_.size());
  start_ = std::chrono::steady_clock::now();
}

PreparationCounts Scan::Prepare(const std::filesystem::path& flange,
                                const std::function<void(const std::string&)>& progress) {
  const PreparationCounts counts = PrepareInputs(def_, cases_, folder_, flange, progress);
  // every case's scenario, and its vehicle file with the case's parameters
  // (once per distinct set: an unknown parameter is refused there)
  std::set<std::string> vehicles;
  for (const ScanCase& c : cases_) {
    const runtime::Scenario s = ReadCaseScenario(def_, c, folder_);
    if (s.vehicle != runtime::VehicleKind::kFile) continue;
    std::string key = s.vehicle_file.string();
    for (const auto& [k, v] : s.vehicle_parameters) key += '\0' + k + '=' + v;
    if (!vehicles.insert(key).second) continue;
    InCase(def_, c, [&] { (void)runtime::ReadVehicleFile(s.vehicle_file, s.vehicle_parameters); });
  }
  // the first case to run set up with its results file's series (about as
  // long as a run's start): what every case shares, such as an [output]
  // pattern that selects nothing, is refused here rather than case by case
  const std::vector<const ScanCase*> pending = Pending();
  if (!pending.empty()) {
    const ScanCase& c = *pending.front();
    const runtime::Scenario s = ReadCaseScenario(def_, c, folder_);
    InCase(def_, c, [&] { runtime::CheckRunSetUp(s, folder_ / CaseResultsName(c)); });
  }
  return counts;
}

std::vector<const ScanCase*> Scan::Pending() const {
  std::vector<const ScanCase*> pending;
  for (const ScanCase& c : cases_)
    if (!records_.count(c.id)) pending.push_back(&c);
  return pending;
}

std::string Scan::Record(const CaseRecord& r) {
  journal_.Append(r);
  records_[r.id] = r;
  ++done_now_;
  wall_now_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int left = pending_ - done_now_;
  const double eta = done_now_ > 0 ? wall_now_ / done_now_ * left : 0.0;
  const ScanCase& c = cases_[static_cast<std::size_t>(r.id - 1)];
  std::string line = "scan: case " + std::to_string(r.id) + "/" + std::to_string(cases_.size()) + " " + r.status +
                     " in " + Duration(r.wall) + " (" + DescribeCase(def_, c) + "); " + std::to_string(done_now_) +
                     " of " + std::to_string(pending_) + " done, " + std::to_string(failed()) + " not ok";
  if (left > 0) line += ", about " + Duration(eta) + " left";
  return line;
}

int Scan::failed() const {
  int n = 0;
  for (const auto& [id, r] : records_) n += r.ok ? 0 : 1;
  return n;
}

std::string Scan::Finish() {
  WriteSummary(def_, cases_, records_, folder_);
  const int missing = static_cast<int>(cases_.size() - records_.size());
  std::string line = "scan: " + std::to_string(cases_.size()) + " cases, " + std::to_string(done_now_) + " run now, " +
                     std::to_string(static_cast<int>(records_.size()) - done_now_) + " from the journal, " +
                     std::to_string(failed()) + " not completed";
  if (missing > 0) line += ", " + std::to_string(missing) + " missing";
  return line + " -> " + (folder_ / "summary.h5").string() + ", summary.csv";
}

}  // namespace flange::scans
