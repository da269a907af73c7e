// Contact geometry benchmarks: building the default S1002/60E1 table
// (target: under 1 s on one core), one interpolated contact lookup (target:
// well under 1 us), one nearest-point search, a pair analysis and one
// EN 15302 conicity evaluation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "flange/contact/pair.h"
#include "flange/contact/table.h"
#include "flange/profiles/standard.h"
#include "flange/runtime/contact/contact_table.h"

namespace {

using namespace flange;
using namespace flange::contact;

WheelsetSetup S1002On60E1() {
  return SymmetricSetup(std::make_shared<Profile>(MakeStandardProfile("s1002")),
                        std::make_shared<Profile>(MakeStandardProfile("60e1")), std::atan(1.0 / 40.0));
}

void BM_BuildDefaultTable(benchmark::State& state) {
  const WheelsetSetup s = S1002On60E1();
  for (auto _ : state) benchmark::DoNotOptimize(BuildContactTable(s, {}, {}));
  state.SetLabel("S1002/60E1 1:40, 281 x 21 per side, both sides");
}
BENCHMARK(BM_BuildDefaultTable)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_TableLookup(benchmark::State& state) {
  const runtime::ContactTable t(BuildContactTable(S1002On60E1(), {}, {}));
  double dy = 0.0, acc = 0.0;
  for (auto _ : state) {
    dy = dy > 8e-3 ? -8e-3 : dy + 1.37e-6;  // walk across the grid
    const runtime::ContactLookup l = t.Lookup(runtime::WheelSide::kLeft, dy, 0.0013);
    acc += l.tread.value[kWheelHeight];
  }
  benchmark::DoNotOptimize(acc);
  state.SetLabel("tread and flange candidates, all 12 fields");
}
BENCHMARK(BM_TableLookup);

void BM_NearestPoints(benchmark::State& state) {
  const WheelsetSetup s = S1002On60E1();
  const NearestPoints np(s.left, {});
  for (auto _ : state) benchmark::DoNotOptimize(np.Minima(1.0, 0.003));
}
BENCHMARK(BM_NearestPoints)->Unit(benchmark::kMicrosecond);

void BM_PairAnalysis(benchmark::State& state) {
  const WheelsetSetup s = S1002On60E1();
  for (auto _ : state) benchmark::DoNotOptimize(AnalysePair(s, {}));
  state.SetLabel("201 positions, roll solved, flange contact refined");
}
BENCHMARK(BM_PairAnalysis)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_En15302Conicity(benchmark::State& state) {
  const RrdCurve c = AnalysePair(S1002On60E1(), {}).Rrd();
  for (auto _ : state) benchmark::DoNotOptimize(EquivalentConicity(c, 3.0));
}
BENCHMARK(BM_En15302Conicity)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
