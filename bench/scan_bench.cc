// Benchmarks of flange scan (issue: scans): cases per minute with one and
// two worker processes on a short case (Vehicle 1, 1 s through the
// R 1200 m curve's transition, sixteen cases over two contact tables), and
// what a scan's preparation costs once its inputs are in the cache.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "flange/scans/local_pool.h"
#include "flange/scans/scan.h"

namespace {

namespace fs = std::filesystem;

const fs::path& Folder() {
  static const fs::path dir = fs::temp_directory_path() / ("flange_scan_bench_" + std::to_string(::getpid()));
  return dir;
}

fs::path ScanFile() {
  static const fs::path file = [] {
    fs::create_directories(Folder());
    const fs::path f = Folder() / "scan.toml";
    std::ofstream(f) << "scenario = \"" << FLANGE_SOURCE_DIR << "/runtime/scenarios/vehicle1_curve_r1200.toml\"\n"
                     << "[set]\n\"run.duration\" = 1.0\n\"track.start\" = 150.0\n"
                     << "[prepare.contact_table]\nwheel = \"s1002\"\nrail = \"60e1\"\n"
                     << "[prepare.irregularities]\nspectrum = \"erri-high\"\nlength = 1100\nstep = 0.25\nlmin = 3\n"
                     << "[[parameter]]\nkey = \"run.speed_kmh\"\nvalues = [100, 110, 120, 130, 140, 150, 160, 170]\n"
                     << "[[parameter]]\nkey = \"prepare.contact_table.inclination\"\nvalues = [\"1:40\", \"1:30\"]\n"
                     << "[[collect]]\nname = \"Y_max\"\nvariable = \"wheelset*/*/Y\"\n";
    return f;
  }();
  return file;
}

// the sixteen cases, all run again each iteration (journal and results removed)
void BM_ScanCases(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const fs::path out = Folder() / "scan";
  int cases = 0;
  double seconds = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove(out / "journal.jsonl");
    fs::remove_all(out / "cases");
    flange::scans::Scan scan(ScanFile(), out);
    scan.Prepare(FLANGE_CLI, {});
    const auto pending = scan.Pending();
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    cases += flange::scans::RunLocal(
        scan.definition(), pending, scan.folder(), jobs, [&](const flange::scans::CaseRecord& r) { scan.Record(r); },
        nullptr);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["cases_per_minute"] = cases * 60.0 / seconds;
  state.counters["workers"] = jobs;
}
BENCHMARK(BM_ScanCases)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// Preparation with every input cached: the cases' scenarios and vehicle
// parameters checked, no table built
void BM_ScanPrepareCached(benchmark::State& state) {
  const fs::path out = Folder() / "scan";
  flange::scans::PreparationCounts counts;
  for (auto _ : state) {
    flange::scans::Scan scan(ScanFile(), out);
    counts = scan.Prepare(FLANGE_CLI, {});
  }
  state.counters["distinct"] = counts.distinct;
  state.counters["cached"] = counts.cached;
  state.counters["uses"] = counts.uses;
}
BENCHMARK(BM_ScanPrepareCached)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove_all(Folder());
  return 0;
}
