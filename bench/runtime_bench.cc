// Runtime kernels: one Hertz patch, one FASTSIM evaluation at the default
// 10 x 20 discretisation, Polach and linear Kalker, as called per contact
// per right-hand side.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "flange/contact/roller_table.h"
#include "flange/contact/table.h"
#include "flange/formats/contact_table_file.h"
#include "flange/formats/irregularity_file.h"
#include "flange/profiles/standard.h"
#include "flange/runtime/contact/creep_force.h"
#include "flange/runtime/integrator/integrator.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/scenario_file.h"
#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "flange/runtime/vehicle/state_layout.h"
#include "flange/runtime/vehicle/vehicle.h"
#include "flange/runtime/vehicle/wheelset_dynamics.h"
#include "flange/tracks/file_data.h"
#include "flange/tracks/irregularity.h"
#include "flange/tracks/spectrum.h"
#include "flange/tracks/synthesis.h"

namespace {

using namespace flange::runtime;

PatchInput Patch() {
  PatchInput p;
  p.a = 6e-3;
  p.b = 4e-3;
  p.normal_force = 8e4;
  p.friction = 0.3;
  return p;
}

void BM_Hertz(benchmark::State& state) {
  double n = 7e4;
  for (auto _ : state) {
    n = n > 9e4 ? 7e4 : n + 1.0;
    benchmark::DoNotOptimize(Hertz(1.0 / 0.92, 1.0 / 0.6, n));
  }
}
BENCHMARK(BM_Hertz);

void BM_Fastsim10x20(benchmark::State& state) {
  const PatchInput p = Patch();
  for (auto _ : state) benchmark::DoNotOptimize(Fastsim(p, {1e-3, 5e-4, 0.2}));
}
BENCHMARK(BM_Fastsim10x20);

void BM_Polach(benchmark::State& state) {
  const PatchInput p = Patch();
  for (auto _ : state) benchmark::DoNotOptimize(Polach(p, {1e-3, 5e-4, 0.2}));
}
BENCHMARK(BM_Polach);

void BM_LinearKalker(benchmark::State& state) {
  const PatchInput p = Patch();
  for (auto _ : state) benchmark::DoNotOptimize(LinearKalker(p, {1e-3, 5e-4, 0.2}));
}
BENCHMARK(BM_LinearKalker);

// The default contact table of S1002 on 60E1 at 1:40, built once.
const ContactTable& S1002Table() {
  static const ContactTable table(flange::contact::BuildContactTable(
      flange::contact::SymmetricSetup(std::make_shared<flange::Profile>(flange::MakeStandardProfile("s1002")),
                                      std::make_shared<flange::Profile>(flange::MakeStandardProfile("60e1")),
                                      std::atan(1.0 / 40.0)),
      {}, {}));
  return table;
}

// the same for other wheels: r0 0.625 m (the locomotive's 1250 mm), 0.42 m
// (the freight wagon's 840 mm)
flange::ContactTableData S1002TableData(double r0) {
  flange::contact::WheelsetSetup setup = flange::contact::SymmetricSetup(
      std::make_shared<flange::Profile>(flange::MakeStandardProfile("s1002")),
      std::make_shared<flange::Profile>(flange::MakeStandardProfile("60e1")), std::atan(1.0 / 40.0));
  setup.r0_m = r0;
  return flange::contact::BuildContactTable(setup, {}, {});
}

// One wheelset (Manchester Vehicle 1 mass and inertias, 100 kN axle load)
// released 1 mm off centre at 20 m/s on the S1002/60E1 1:40 table, 2 s.
void WheelsetRun(benchmark::State& state, CreepModel model) {
  const ContactTable& table = S1002Table();
  WheelsetParameters p;
  p.speed = 20.0;
  p.axle_load = 1e5;
  p.contact.creep_model = model;
  const WheelsetDynamics w(table, p);
  IntegratorStats stats;
  double wall = 0.0;
  for (auto _ : state) {
    auto x = w.InitialState(1e-3);
    Integrator in(
        x.size(), [&](double t, const double* a, double* d) { return w.Rhs(t, a, d); }, {}, 0.0, x.data());
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 1; k <= 400; ++k) in.Advance(0.005 * k, x.data());
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats = in.Stats();
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  std::printf("real-time factor (%s): %.1fx real time\n", model == CreepModel::kFastsim ? "FASTSIM" : "linear Kalker",
              2.0 / wall);
}
BENCHMARK_CAPTURE(WheelsetRun, fastsim, CreepModel::kFastsim)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(WheelsetRun, kalker, CreepModel::kLinearKalker)->Unit(benchmark::kMillisecond)->Iterations(1);

// The case: Manchester Vehicle 1 for 20 s at 50 m/s on tangent
// track (S1002/60E1 1:40) with ERRI high irregularities (3 to 100 m, 0.25 m
// step, seed 1, the standard 10 m + 20 m start ramp), speed controller,
// the shipped scenario's tolerances (runtime/scenarios/vehicle1_erri_high.toml).
// Target: 20x real time on one core.
const flange::IrregularityFileData& ErriHighData() {
  static const flange::IrregularityFileData data = [] {
    flange::tracks::SynthesisOptions o;
    o.length = 1100.0;
    o.step = 0.25;
    o.lmin = 3.0;
    o.lmax = 100.0;
    o.seed = 1;
    flange::tracks::IrregularityChannels c =
        flange::tracks::Combine(flange::tracks::Synthesise(*flange::tracks::MakeSpectrum("erri-high"), o));
    flange::tracks::ApplyStartRamp(c, {});
    return flange::tracks::ToIrregularityFile(c);
  }();
  return data;
}
const RailIrregularities& ErriHigh() {
  static const RailIrregularities r(ErriHighData(), 1.0);
  return r;
}

void Vehicle1Run(benchmark::State& state, CreepModel model, RailModel rail) {
  const ContactTable& table = S1002Table();
  ContactSettings c;
  c.creep_model = model;
  c.rail_model = rail;
  RunConditions conditions = RunConditions::AtSpeed(50.0, c);
  conditions.controller.gain = 2.0 * 44482.0;
  TrackInput track;
  track.irregularities = ErriHigh();
  track.start = 11.0;
  const VehicleDynamics v(ManchesterVehicle1(), conditions, table, track);
  IntegratorOptions base;
  base.rtol = 1e-4;
  base.atol = 1e-6;
  // the rail bodies' tolerances a scenario gives them by default
  const IntegratorOptions o = v.SolverOptions(base, 1e-3, false, {Scenario::kRailAtol, Scenario::kRailAtolRate});
  IntegratorStats stats;
  double wall = 0.0;
  bool ok = true;
  for (auto _ : state) {
    std::vector<double> x = v.InitialState();
    Integrator in(
        x.size(), [&](double t, const double* a, double* d) { return v.Rhs(t, a, d); }, o, 0.0, x.data());
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 1; k <= 4000 && ok; ++k) ok = in.Advance(0.005 * k, x.data());
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats = in.Stats();
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["jacobians"] = static_cast<double>(stats.jacobian_evaluations);
  std::printf("real-time factor (Vehicle 1, ERRI high, 20 s, %s, %s rail): %.1fx real time, %ld rhs, %ld steps%s\n",
              model == CreepModel::kFastsim ? "FASTSIM" : "linear Kalker",
              rail == RailModel::kInertial ? "inertial" : "massless", 20.0 / wall, stats.rhs_evaluations, stats.steps,
              ok ? "" : " (SOLVER FAILED)");
}
// the massless and the inertial rail side by side
BENCHMARK_CAPTURE(Vehicle1Run, fastsim, CreepModel::kFastsim, RailModel::kMassless)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(Vehicle1Run, fastsim_inertial, CreepModel::kFastsim, RailModel::kInertial)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(Vehicle1Run, kalker, CreepModel::kLinearKalker, RailModel::kMassless)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(Vehicle1Run, kalker_inertial, CreepModel::kLinearKalker, RailModel::kInertial)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The force elements' recording per output step (the recorder's
// ElementRecorder calls this): Vehicle 1's 14 elements evaluated at a
// state; times 4001 output steps of a 20 s run at 200 Hz, against the run.
void Vehicle1ElementsPerOutput(benchmark::State& state) {
  const VehicleDynamics v(ManchesterVehicle1(), RunConditions::AtSpeed(50.0), S1002Table());
  std::vector<double> x = v.InitialState();
  x[StateLayout::Index(0, Coordinate::kY)] = 2e-3;
  ElementStates s;
  v.Elements(0.0, x.data(), &s);
  for (auto _ : state) {
    v.Elements(0.1, x.data(), &s);
    benchmark::DoNotOptimize(s.linear.data());
  }
}
BENCHMARK(Vehicle1ElementsPerOutput)->Unit(benchmark::kMicrosecond);

// Through the same code path as `flange run` (scenario file, run set-up,
// loop, results file written): a single wheelset, now a one-body vehicle,
// against Vehicle 1, per wheelset. Same case as WheelsetRun (2 s at 20 m/s,
// 100 kN axle load, 1 mm off centre) at Vehicle 1's scenario tolerances
// (rtol 1e-4, atol 1e-6 m, atol_rate 1e-3 m/s) so that the per-wheelset
// figures compare, and Vehicle 1's shipped ERRI-high scenario.
std::filesystem::path BenchDir() {
  static const std::filesystem::path d = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("flange_bench_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    flange::WriteContactTable(dir / "s1002_60e1.h5", S1002Table().data());
    flange::WriteContactTable(dir / "s1002_60e1_r625.h5", S1002TableData(0.625));
    flange::WriteContactTable(dir / "s1002_60e1_r420.h5", S1002TableData(0.42));
    flange::ContactTableData rollers = S1002Table().data();
    flange::contact::FitToRollers(0.5, &rollers);
    flange::WriteContactTable(dir / "s1002_60e1_roller500.h5", rollers);
    flange::WriteIrregularityFile(dir / "erri_high.h5", ErriHighData());
    return dir;
  }();
  return d;
}

void ReportScenario(benchmark::State& state, const char* what, const RunSummary& r, int wheelsets) {
  const double rtf = r.simulated / r.wall;
  state.counters["steps"] = static_cast<double>(r.stats.steps);
  state.counters["rhs"] = static_cast<double>(r.stats.rhs_evaluations);
  std::printf("flange run (%s): %s, %.1fx real time, %.1f wheelset-seconds per second, %ld steps, %ld rhs\n", what,
              r.status.c_str(), rtf, rtf * wheelsets, r.stats.steps, r.stats.rhs_evaluations);
}

void WheelsetScenarioRun(benchmark::State& state, const char* creep) {
  const auto dir = BenchDir();
  const auto file = dir / "wheelset.toml";
  std::ofstream(file) << "[vehicle]\ntype = \"wheelset\"\naxle_load = 1e5\n[contact]\ntable = \"s1002_60e1.h5\"\n"
                      << "creep_model = \"" << creep
                      << "\"\n[run]\nspeed = 20.0\nduration = 2.0\ninitial_lateral = 0.001\n"
                      << "[solver]\nrtol = 1e-4\natol = 1e-6\natol_rate = 1e-3\n";
  RunSummary r;
  for (auto _ : state) r = RunScenario(ReadScenario(file), dir / "wheelset.h5");
  ReportScenario(state, (std::string("single wheelset, ") + creep).c_str(), r, 1);
}
BENCHMARK_CAPTURE(WheelsetScenarioRun, fastsim, "fastsim")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(WheelsetScenarioRun, kalker, "kalker")->Unit(benchmark::kMillisecond)->Iterations(1);

void Vehicle1ScenarioRun(benchmark::State& state, const char* creep, const char* rail) {
  const auto dir = BenchDir();
  const std::string src = FLANGE_SOURCE_DIR;
  RunSummary r;
  for (auto _ : state)
    r = RunScenario(ReadScenario(src + "/runtime/scenarios/vehicle1_erri_high.toml",
                                 {"contact.table=" + (dir / "s1002_60e1.h5").string(),
                                  "irregularities.file=" + (dir / "erri_high.h5").string(),
                                  std::string("contact.creep_model=") + creep, std::string("contact.rail=") + rail}),
                    dir / "vehicle1.h5");
  ReportScenario(state, (std::string("Vehicle 1, ERRI high, 20 s, ") + creep + ", " + rail + " rail").c_str(), r, 4);
}
BENCHMARK_CAPTURE(Vehicle1ScenarioRun, fastsim, "fastsim", "massless")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(Vehicle1ScenarioRun, fastsim_inertial, "fastsim", "inertial")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(Vehicle1ScenarioRun, kalker, "kalker", "massless")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(Vehicle1ScenarioRun, kalker_inertial, "kalker", "inertial")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// A shipped scenario (runtime/scenarios/NAME.toml) through the flange run
// path on the bench folder's inputs (`sets`, paths relative to it).
void ShippedScenarioRun(benchmark::State& state, const std::string& name, const std::vector<std::string>& sets,
                        const char* what) {
  const auto dir = BenchDir();
  std::vector<std::string> inputs;
  for (const std::string& set : sets) {
    const std::size_t eq = set.find('=');
    inputs.push_back(set.substr(0, eq + 1) + (dir / set.substr(eq + 1)).string());
  }
  RunSummary r;
  for (auto _ : state)
    r = RunScenario(ReadScenario(std::string(FLANGE_SOURCE_DIR) + "/runtime/scenarios/" + name + ".toml", inputs),
                    dir / (name + ".h5"));
  ReportScenario(state, what, r, 4);
}

// The representative Bo-Bo locomotive's shipped scenario beside Vehicle 1's:
// 20 s pulling away from 20 to 40 m/s at half throttle on ERRI high track
// (runtime/scenarios/locomotive_traction.toml), FASTSIM.
void LocomotiveScenarioRun(benchmark::State& state) {
  ShippedScenarioRun(state, "locomotive_traction",
                     {"contact.table=s1002_60e1_r625.h5", "irregularities.file=erri_high.h5"},
                     "Bo-Bo locomotive, traction 20 to 40 m/s, ERRI high, 20 s, fastsim");
}
BENCHMARK(LocomotiveScenarioRun)->Unit(benchmark::kMillisecond)->Iterations(1);

// The same with axle-hung motors as bodies (runtime/scenarios/
// locomotive_axle_hung_traction.toml): four casings and rotors on eight
// revolute joints, four gear meshes of 2 GN/m.
void AxleHungLocomotiveScenarioRun(benchmark::State& state) {
  ShippedScenarioRun(state, "locomotive_axle_hung_traction",
                     {"contact.table=s1002_60e1_r625.h5", "irregularities.file=erri_high.h5"},
                     "Bo-Bo locomotive, axle-hung motors with gears, traction 20 to 40 m/s, ERRI high, 20 s, fastsim");
}
BENCHMARK(AxleHungLocomotiveScenarioRun)->Unit(benchmark::kMillisecond)->Iterations(1);

// The representative rack railcar (runtime/vehicles/rack_railcar.toml)
// climbing onto its 125 per mille rack gradient at 5 m/s for 36 s under the
// PI speed control (runtime/scenarios/rack_railcar_gradient.toml): four
// pinions on revolute joints, four racks of 2e8 N/m.
void RackRailcarScenarioRun(benchmark::State& state) {
  ShippedScenarioRun(state, "rack_railcar_gradient", {"contact.table=s1002_60e1.h5"},
                     "rack railcar, PI speed control, onto 125 per mille at 5 m/s, 36 s, fastsim");
}
BENCHMARK(RackRailcarScenarioRun)->Unit(benchmark::kMillisecond)->Iterations(1);

// Vehicle 1's wheelset on 500 mm rollers at 5 m/s for 12 s (runtime/
// scenarios/wheelset_roller_rig.toml), its rollers held at speed, beside
// the same run on track.
void RollerRigScenarioRun(benchmark::State& state, const char* rig) {
  const auto dir = BenchDir();
  const bool on_track = std::string(rig) == "track";
  std::vector<std::string> sets = {
      "contact.table=" + (dir / (on_track ? "s1002_60e1.h5" : "s1002_60e1_roller500.h5")).string(),
      std::string("track.rig=") + (on_track ? "none" : "rollers")};
  RunSummary r;
  for (auto _ : state)
    r = RunScenario(ReadScenario(std::string(FLANGE_SOURCE_DIR) + "/runtime/scenarios/wheelset_roller_rig.toml", sets),
                    dir / "roller_rig.h5");
  ReportScenario(state, (std::string("wheelset at 5 m/s, 12 s, ") + rig).c_str(), r, 1);
}
BENCHMARK_CAPTURE(RollerRigScenarioRun, held_rollers, "held_rollers")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(RollerRigScenarioRun, track, "track")->Unit(benchmark::kMillisecond)->Iterations(1);

// The representative freight wagon on three-piece bogies, loaded, in the
// R 600 m curve at 20 m/s for 15 s (runtime/scenarios/
// freight_wagon_curve_r600.toml): the manual's Table 1.8 case, whose
// 114-degree-of-freedom hopper took 8.4 s on one thread (target: 30x real
// time, 0.5 s, on one core).
void FreightWagonScenarioRun(benchmark::State& state) {
  ShippedScenarioRun(state, "freight_wagon_curve_r600", {"contact.table=s1002_60e1_r420.h5"},
                     "freight wagon, three-piece bogies, loaded, R 600 m at 20 m/s, 15 s, fastsim");
}
BENCHMARK(FreightWagonScenarioRun)->Unit(benchmark::kMillisecond)->Iterations(1);

// A train's cost against one vehicle's: N Manchester Vehicle 1 coaches
// coupled by tightened screw couplings (runtime/scenarios/
// train_curve_r1200.toml's), coasting at 50 m/s on ERRI high track for 5 s,
// FASTSIM; one coach alone (a train of one) beside 3 and 10 (target: 10
// coaches at most 12x one per simulated second). Each coach on its own
// solver, a train's default (solver.partition = "vehicles"); the steps
// printed are every coach's together.
std::string TrainScenario(int coaches, const std::filesystem::path& dir) {
  const std::string vehicle = std::string(FLANGE_SOURCE_DIR) + "/runtime/vehicles/manchester_vehicle1.toml";
  std::string t;
  for (int k = 1; k <= coaches; ++k)
    t += "[[train]]\nname = \"car" + std::to_string(k) + "\"\nfile = \"" + vehicle + "\"\n" +
         (k > 1 ? "spacing = 26.0\n" : "");
  for (int k = 1; k < coaches; ++k)
    t += "[[coupling]]\nfront = \"car" + std::to_string(k) + "\"\nrear = \"car" + std::to_string(k + 1) +
         "\"\nfront_point = [-12.0, 0.0, 1.06]\nrear_point = [12.0, 0.0, 1.06]\n"
         "buffer = [[0.0, 0.0], [0.02, 1.2e5], [0.105, 7.0e5], [0.115, 4.0e6]]\n"
         "draw = [[0.0, 0.0], [0.03, 1.5e5], [0.06, 4.5e5], [0.065, 4.0e6]]\npreload = 30e3\nfriction = 0.2\n";
  t += "[contact]\ntable = \"" + (dir / "s1002_60e1.h5").string() + "\"\ncreep_model = \"fastsim\"\nfriction = 0.3\n";
  t += "[track]\nstart = " + std::to_string(11.0 + 26.0 * (coaches - 1)) + "\n[irregularities]\nfile = \"" +
       (dir / "erri_high.h5").string() + "\"\n";
  t += "[run]\nspeed = 50.0\nduration = 5.0\n[solver]\nrtol = 1e-4\natol = 1e-6\natol_rate = 1e-3\n";
  const std::filesystem::path file = dir / ("train_" + std::to_string(coaches) + ".toml");
  std::ofstream(file) << t;
  return file.string();
}

void TrainScenarioRun(benchmark::State& state) {
  const auto dir = BenchDir();
  double one = 0.0;
  for (auto _ : state)
    for (int coaches : {1, 3, 10}) {
      const auto start = std::chrono::steady_clock::now();
      const RunSummary r = RunScenario(ReadScenario(TrainScenario(coaches, dir), {}), dir / "train.h5");
      const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      // the run's own wall time (RunSummary::wall: the steps and the
      // recording), without reading the tables and setting up
      if (coaches == 1) one = r.wall;
      std::printf(
          "train of %2d coaches, ERRI high, 50 m/s, 5 s: %s, %.2f s run (%.1fx real time; %.2f s with the "
          "set-up), %.2fx one coach (%.2fx per coach), %ld steps (every coach's)\n",
          coaches, r.status.c_str(), r.wall, r.simulated / r.wall, total, r.wall / one, r.wall / one / coaches,
          r.stats.steps);
      state.counters["run_" + std::to_string(coaches) + "_s"] = r.wall;
    }
}
BENCHMARK(TrainScenarioRun)->Unit(benchmark::kMillisecond)->Iterations(1);

// Peak resident memory of `flange run` against the run's duration: the
// results are streamed in blocks, so a 10-minute run should peak where a
// 10-second one does. Vehicle 1 on tangent track (its shipped scenario),
// the peak (VmHWM) reset before each run (Linux: "5" > /proc/self/clear_refs).
double PeakResidentMb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

void Vehicle1RunMemory(benchmark::State& state) {
  const auto dir = BenchDir();
  const std::string src = FLANGE_SOURCE_DIR;
  double peak[2] = {0.0, 0.0};
  const double durations[2] = {10.0, 600.0};
  for (auto _ : state)
    for (int k = 0; k < 2; ++k) {
      std::ofstream("/proc/self/clear_refs") << "5";
      const RunSummary r = RunScenario(ReadScenario(src + "/runtime/scenarios/vehicle1_tangent.toml",
                                                    {"contact.table=" + (dir / "s1002_60e1.h5").string(),
                                                     "run.duration=" + std::to_string(durations[k])}),
                                       dir / "vehicle1_memory.h5");
      peak[k] = PeakResidentMb();
      std::printf("flange run (Vehicle 1, tangent, %.0f s): %s, peak resident memory %.1f MB, results %.1f MB\n",
                  durations[k], r.status.c_str(), peak[k],
                  static_cast<double>(std::filesystem::file_size(dir / "vehicle1_memory.h5")) / 1e6);
    }
  state.counters["peak_10s_MB"] = peak[0];
  state.counters["peak_600s_MB"] = peak[1];
  std::printf("peak resident memory, 600 s against 10 s: %+.1f %%\n", 100.0 * (peak[1] / peak[0] - 1.0));
}
BENCHMARK(Vehicle1RunMemory)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
