// flange creep's computation (runtime/creep_case): one evaluation of each
// creep model for a Hertz patch from curvatures (Hertz included), the spin
// moments, and a 101-point sweep of all five models, as `flange creep
// --sweep xi_y=0:0.01:101` runs it (bench/README.md).
#include <benchmark/benchmark.h>

#include <vector>

#include "flange/runtime/contact/creep_case.h"
#include "flange/runtime/contact/kik_piotrowski.h"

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

// Kik and Piotrowski's patch on the same contact's quadratic gap (B = 1/(2
// 0.3 m), A = 1/(2 0.46 m)) at the approach that carries about 80 kN: the
// normal problem at the runtime's 16 strips and the library's 24, and
// FASTSIM over the patch at 10 x 20 (as the Hertz patch's FASTSIM above)
struct KpCase {
  std::vector<double> y, h;
  KpCase() {
    for (int i = -400; i <= 400; ++i) {
      y.push_back(i * 0.05e-3);
      h.push_back(y.back() * y.back() / 0.6);
    }
  }
};

void KikPiotrowskiNormalProblem(benchmark::State& state) {
  const KpCase k;
  KikPiotrowskiOptions o;
  o.strips = static_cast<int>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(KikPiotrowskiNormal({k.y, k.h}, 0.0, 1.1e-4, 1.0 / 0.92, {}, o).normal_force);
}
BENCHMARK(KikPiotrowskiNormalProblem)->Arg(16)->Arg(24)->Unit(benchmark::kMicrosecond);

void KikPiotrowskiFastsim(benchmark::State& state) {
  const KpCase k;
  const KikPiotrowskiPatch p = KikPiotrowskiNormal({k.y, k.h}, 0.0, 1.1e-4, 1.0 / 0.92);
  for (auto _ : state) benchmark::DoNotOptimize(KikPiotrowskiCreep(p, 0.3, {5e-4, 1e-3, 0.2}));
}
BENCHMARK(KikPiotrowskiFastsim)->Unit(benchmark::kMicrosecond);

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
