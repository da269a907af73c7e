// Benchmarks of the renders (issue 6 targets): a 1920 x 1080 off-screen
// snapshot (target: under 2 s), a frame of a sequence with the context
// reused, and a report figure.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>

#include "flange/renders/figure.h"
#include "flange/renders/snapshot.h"

namespace {

namespace fs = std::filesystem;
using flange::renders::SnapshotScene;

SnapshotScene Scene() {
  SnapshotScene s;
  auto add = [&](bool ws, double x, double z) {
    flange::renders::BodyState b;
    b.wheelset = ws;
    b.nominal = {x, 0.0, z};
    b.s = 100.0 + x;
    s.bodies.push_back(b);
  };
  add(false, 0.0, 1.8);
  for (double xb : {9.5, -9.5}) {
    add(false, xb, 0.6);
    add(true, xb + 1.28, 0.46);
    add(true, xb - 1.28, 0.46);
  }
  s.track.s = {80.0, 120.0};
  s.track.curvature = {1.0 / 600.0, 1.0 / 600.0};
  s.track.cant = {0.07, 0.07};
  // a rail head and a wheel with as many points as the shipped profiles
  for (int i = 0; i <= 150; ++i) {
    const double y = -37.0 + 74.0 * i / 150.0;
    s.rail_y_mm.push_back(y);
    s.rail_z_mm.push_back(-0.002 * y * y);
  }
  for (int i = 0; i <= 300; ++i) {
    const double y = -60.0 + 130.0 * i / 300.0;
    s.wheel_y_mm.push_back(y);
    s.wheel_z_mm.push_back(y > 30.0 ? -(y - 30.0) * 0.7 : -0.05 * y);
  }
  return s;
}

fs::path Out(const char* name) {
  return fs::temp_directory_path() / (std::string("flange_bench_") + std::to_string(::getpid()) + name);
}

// the whole snapshot: context, scene, PNG; argument: anti-aliasing samples per pixel side
void BM_Snapshot1920x1080(benchmark::State& state) {
  const SnapshotScene scene = Scene();
  flange::renders::SnapshotOptions o;
  for (auto _ : state) {
    flange::renders::SnapshotRenderer r(1920, 1080, static_cast<int>(state.range(0)));
    r.Render(scene, o, Out("snap.png"));
  }
  fs::remove(Out("snap.png"));
}
BENCHMARK(BM_Snapshot1920x1080)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

// a frame of a sequence: the context made once
void BM_SequenceFrame1920x1080(benchmark::State& state) {
  const SnapshotScene scene = Scene();
  flange::renders::SnapshotOptions o;
  flange::renders::SnapshotRenderer r(1920, 1080);
  for (auto _ : state) r.Render(scene, o, Out("frame.png"));
  fs::remove(Out("frame.png"));
}
BENCHMARK(BM_SequenceFrame1920x1080)->Unit(benchmark::kMillisecond)->Iterations(10);

// a report figure of four curves of 4000 points
void BM_Figure(benchmark::State& state) {
  flange::renders::Panel p;
  p.x_label = "time (s)";
  p.y_label = "(N)";
  for (int k = 0; k < 4; ++k) {
    flange::renders::Series s{"curve", {}, {}};
    for (int i = 0; i < 4000; ++i) {
      s.x.push_back(0.005 * i);
      s.y.push_back(5e4 + 1e4 * std::sin(0.01 * i * (k + 1)));
    }
    p.series.push_back(s);
  }
  for (auto _ : state) flange::renders::WriteFigure(Out("fig.png"), {}, {p});
  fs::remove(Out("fig.png"));
}
BENCHMARK(BM_Figure)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
