// Stability studies (flange::stability): the modes of Vehicle 1 at one
// speed (equilibrium, Jacobian, eigenvalues), a 20-speed root locus, and
// one multivariant point (a 10 s run of the Manchester bogie with the
// excitation), on the S1002 / 60E1 1:40 table.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "flange/contact/table.h"
#include "flange/formats/contact_table_file.h"
#include "flange/profiles/standard.h"
#include "flange/runtime/run/scenario_file.h"
#include "flange/stability/nonlinear_critical_speed.h"
#include "flange/stability/root_locus.h"

namespace {

using namespace flange::stability;

std::filesystem::path Table() {
  static const std::filesystem::path file = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("flange_stability_bench_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto path = dir / "s1002_60e1.h5";
    flange::WriteContactTable(
        path, flange::contact::BuildContactTable(
                  flange::contact::SymmetricSetup(
                      std::make_shared<flange::Profile>(flange::MakeStandardProfile("s1002")),
                      std::make_shared<flange::Profile>(flange::MakeStandardProfile("60e1")), std::atan(1.0 / 40.0)),
                  {}, {}));
    return path;
  }();
  return file;
}

const StabilityCase& Case(const char* scenario, const char* creep, double length) {
  static std::map<std::string, std::unique_ptr<StabilityCase>> cases;
  auto& c = cases[std::string(scenario) + creep];
  if (!c)
    c = std::make_unique<StabilityCase>(
        flange::runtime::ReadScenario(
            std::string(FLANGE_SOURCE_DIR "/runtime/scenarios/") + scenario,
            {"contact.table=" + Table().string(), std::string("contact.creep_model=") + creep}),
        length);
  return *c;
}

void BM_Vehicle1ModesAtOneSpeed(benchmark::State& state, const char* creep) {
  const StabilityCase& c = Case("vehicle1_stability.toml", creep, 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(ModesAtSpeed(c, 50.0, {}));
}
BENCHMARK_CAPTURE(BM_Vehicle1ModesAtOneSpeed, kalker, "kalker")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Vehicle1ModesAtOneSpeed, fastsim, "fastsim")->Unit(benchmark::kMillisecond);

void BM_Vehicle1RootLocus20Speeds(benchmark::State& state) {
  const StabilityCase& c = Case("vehicle1_stability.toml", "kalker", 1.0);
  const std::vector<double> speeds = ParseSpeeds("5:100:5", false);  // 20 speeds
  for (auto _ : state) benchmark::DoNotOptimize(ComputeRootLocus(c, speeds, {}));
}
BENCHMARK(BM_Vehicle1RootLocus20Speeds)->Unit(benchmark::kMillisecond);

void BM_BogieMultivariantPoint(benchmark::State& state) {
  const StabilityCase& c = Case("bogie_stability.toml", "fastsim", 60.0 * 10.0 + 200.0);
  const double lead = LeadingStation(c);
  const flange::runtime::RailIrregularities e = MakeExcitation({}, lead, lead + 800.0);
  MultivariantSettings o;
  o.speeds = {60.0};
  for (auto _ : state) benchmark::DoNotOptimize(Multivariant(c, e, o, {}));
  state.counters["simulated_s"] = o.duration;
}
BENCHMARK(BM_BogieMultivariantPoint)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
