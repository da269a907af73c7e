// Profile benchmarks: spline evaluation (the contact-table builder calls it
// millions of times), standard profile generation and measured-file import.
// Run from a Release build: build-release/bench/profiles_bench
#include <benchmark/benchmark.h>

#include "flange/profiles/import.h"
#include "flange/profiles/profile.h"
#include "flange/profiles/standard.h"

namespace {

void BM_SplineEvaluate(benchmark::State& state) {
  const flange::Profile p(flange::MakeStandardProfile("s1002"));
  double y = -50.0, sum = 0.0;
  for (auto _ : state) {
    sum += p.Evaluate(y).d2f;
    y += 0.0137;
    if (y > 65.0) y = -50.0;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SplineEvaluate);

void BM_StandardS1002(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(flange::MakeStandardProfile("s1002"));
}
BENCHMARK(BM_StandardS1002)->Unit(benchmark::kMicrosecond);

void BM_SplineFitSmoothed(benchmark::State& state) {
  const auto d = flange::MakeStandardProfile("s1002", 0.1);
  for (auto _ : state) {
    flange::SmoothingSpline s(d.y_mm, d.z_mm, 1.0);
    benchmark::DoNotOptimize(s);
  }
  state.counters["points"] = static_cast<double>(d.y_mm.size());
}
BENCHMARK(BM_SplineFitSmoothed)->Unit(benchmark::kMicrosecond);

void BM_ImportMpt(benchmark::State& state) {
  const std::string f = std::string(FLANGE_REFERENCE_DIR) + "/contact-repo/SNX00500.mpt";
  for (auto _ : state) benchmark::DoNotOptimize(flange::ImportProfile(f));
}
BENCHMARK(BM_ImportMpt)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
