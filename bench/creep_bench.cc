// flange creep's computation (runtime/creep_case): one evaluation of each
// creep model for a Hertz patch from curvatures (Hertz included), the spin
// moments, and a 101-point sweep of all five models, as `flange creep
// --sweep xi_y=0:0.01:101` runs it (bench/README.md).
#include <benchmark/benchmark.h>

#include "flange/runtime/contact/creep_case.h"

namespace {

using namespace flange::runtime;

CreepCase Contact() {
  CreepCase c;
  c.curvatures = CurvaturesFromRadii(0.46, 0.0, 0.3);  // S1002-like tread on a 300 mm crown
  c.normal_force = 8e4;
  c.creepage = {5e-4, 1e-3, 0.2};
  return c;
}

void OneModel(benchmark::State& state, CreepModel model) {
  const CreepCase c = Contact();
  const CreepSettings s;
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateCreep(c, {model}, s));
}
BENCHMARK_CAPTURE(OneModel, kalker, CreepModel::kLinearKalker)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(OneModel, fastsim, CreepModel::kFastsim)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(OneModel, polach, CreepModel::kPolach)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(OneModel, mueller, CreepModel::kMueller)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(OneModel, minov, CreepModel::kMinov)->Unit(benchmark::kMicrosecond);

void FastsimSpinMoment(benchmark::State& state) {
  PatchInput p;
  p.a = 6.7e-3;
  p.b = 5.0e-3;
  p.normal_force = 8e4;
  for (auto _ : state) benchmark::DoNotOptimize(FastsimMoment(p, {5e-4, 1e-3, 0.2}));
}
BENCHMARK(FastsimSpinMoment)->Unit(benchmark::kMicrosecond);

void Sweep101AllModels(benchmark::State& state) {
  const std::vector<CreepModel> models = ParseCreepModels("kalker,fastsim,polach,mueller,minov");
  const CreepSettings s;
  for (auto _ : state) {
    CreepCase c = Contact();
    for (int i = 0; i <= 100; ++i) {
      c.creepage.eta = 1e-4 * i;
      benchmark::DoNotOptimize(EvaluateCreep(c, models, s));
    }
  }
}
BENCHMARK(Sweep101AllModels)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
