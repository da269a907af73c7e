#include "run_app.h"

#include "cli_units.h"
#include "flange/formats/text_fields.h"

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/results_check.h"
#include "flange/runtime/run/run_setup.h"

#include <nlohmann/json.hpp>
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/scenario_file.h"

namespace flange::runtime {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void OnSignal(int sig) {
  g_signal = sig;
  RequestStop(sig == SIGINT ? "SIGINT" : "SIGTERM");
}

// SIGINT and SIGTERM stop the run after its current output step for as
// long as this lives; the previous handlers come back after.
class StopOnSignals {
 public:
  StopOnSignals() {
    ClearStopRequest();
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace

void AddRunOptions(CLI::App& app, RunOptions* o) {
  app.add_option("scenario", o->scenario, "scenario file (TOML, see docs/commands/run.md)");
  app.add_option("-o,--output,--out", o->out, "results HDF5 file");
  app.add_option("--set", o->sets, "override section.key=value, e.g. run.speed=5");
  app.add_flag("-q,--quiet", o->quiet, "no progress on stderr");
  app.add_option("--check", o->check,
                 "check a results file's schema (units, descriptions, finite values) instead of running");
  app.add_flag("--forces-at-start", o->forces_at_start,
               "print every force element's force at t = 0 and each suspension stage's sum against the weight it "
               "carries, then stop (§1.1.7.2.2.3)");
  app.add_option("--speed", o->speed, "the run's speed (m/s, or with a unit: 160km/h), as --set run.speed")
      ->transform(cli::SpeedIn("m/s"))
      ->check(CLI::Range(1e-3, 1e3));
  app.add_option("--speed-kmh", o->speed_kmh, "the run's speed (km/h), as --set run.speed_kmh")
      ->transform(cli::SpeedIn("km/h"))
      ->check(CLI::Range(3.6e-3, 3.6e3));
  app.add_option("--duration", o->duration, "the run's duration (s), as --set run.duration")
      ->check(CLI::Range(1e-6, 1e7));
  app.add_flag("--json", o->json, "print the summary (or, with --forces-at-start, the forces) as JSON");
  app.footer(
      "Examples:\n  flange run scenario.toml -o results.h5 --set run.speed_kmh=160\n  flange run --check results.h5\n"
      "Ctrl-C (SIGINT) or SIGTERM ends a run after its current output step; the results so far are written, "
      "marked complete = 0.");
}

int RunFromCommandLine(const RunOptions& o) {
  if (!o.check.empty()) {
    const ResultsCheck r = CheckResultsFile(o.check);
    std::fputs(FormatResultsCheck(o.check, r).c_str(), r.ok() ? stdout : stderr);
    return r.ok() ? 0 : 1;
  }
  if (o.speed > 0 && o.speed_kmh > 0)
    throw InputError("<command line>", "--speed", "--speed and --speed-kmh name the same speed: give one");
  std::vector<std::string> sets = o.sets;
  if (o.speed > 0) sets.push_back("run.speed=" + ShortestNumber(o.speed));
  if (o.speed_kmh > 0) sets.push_back("run.speed_kmh=" + ShortestNumber(o.speed_kmh));
  if (o.duration > 0) sets.push_back("run.duration=" + ShortestNumber(o.duration));
  if (o.forces_at_start) {
    if (o.scenario.empty()) throw InputError("<command line>", "", "--forces-at-start needs a scenario file");
    const Scenario s = ReadScenario(o.scenario, sets);
    PrintScenarioWarnings(s);
    const RunSetup setup = SetUpRun(s);
    const StartForces f = ForcesAtStart(*setup.dynamics, setup.x0);
    const std::string& vehicle = setup.dynamics->model().name;
    std::fputs((o.json ? StartForcesJson(o.scenario, vehicle, f) : FormatStartForces(o.scenario, vehicle, f)).c_str(),
               stdout);
    return 0;
  }
  if (o.scenario.empty() || o.out.empty())
    throw InputError("<command line>", "", "a scenario file and -o results.h5 are required (see --help)");
  const Scenario s = ReadScenario(o.scenario, sets);
  PrintScenarioWarnings(s);
  NoteLeftoverResults(o.out);
  const StopOnSignals signals;
  const RunSummary r = RunScenario(s, o.out, o.quiet ? ProgressFunction{} : TerminalProgress());
  if (r.interrupted) {
    std::fprintf(stderr, "flange-run: %s; wrote %s (complete = 0)\n", r.status.c_str(), o.out.c_str());
    return 128 + static_cast<int>(g_signal);
  }
  std::fputs((o.json ? RunSummaryJson(o.scenario, r, o.out) : FormatRunSummary(o.scenario, r, o.out)).c_str(), stdout);
  return r.ok ? 0 : 1;
}

void NoteLeftoverResults(const std::string& out) {
  for (const LeftoverPart& p : LeftoverParts(out)) {
    std::string holds;
    try {
      const ResultsCheck c = CheckResultsFile(p.path);
      holds = std::to_string(c.samples) + " output times" +
              (c.complete ? ", marked complete" : ", marked running (complete = 0)") +
              (c.ok() ? "" : ", " + std::to_string(c.problems.size()) + " problems (flange run --check)");
    } catch (const InputError&) {
      holds = "not readable as results (killed before its first block)";
    }
    std::fprintf(stderr,
                 "flange: note: %s was left by a run killed outright (process %ld is gone): %s; it is kept (open it "
                 "with h5py or flange run --check, or delete it)\n",
                 p.path.string().c_str(), p.pid, holds.c_str());
  }
}

void PrintScenarioWarnings(const Scenario& s) {
  for (const std::string& w : s.warnings) std::fprintf(stderr, "flange: warning: %s\n", w.c_str());
}

std::string FormatStartForces(const std::string& scenario, const std::string& vehicle, const StartForces& f) {
  std::string out =
      "forces at t = 0 of " + vehicle + " (" + scenario + "), on body b in the track axes at the element:\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-34s %-10s %-10s %-30s %11s %11s %11s %11s\n", "element", "kind", "stage",
                "a -> b", "Fx (N)", "Fy (N)", "Fz (N)", "static Fz");
  out += line;
  for (const StartForceRow& r : f.rows) {
    std::snprintf(line, sizeof line, "%-34s %-10s %-10s %-30s %11.1f %11.1f %11.1f %11.1f\n", r.name.c_str(),
                  r.kind.c_str(), r.stage.empty() ? "-" : r.stage.c_str(), (r.body_a + " -> " + r.body_b).c_str(),
                  r.force.x(), r.force.y(), r.force.z(), r.static_vertical);
    out += line;
  }
  for (const StartStage& st : f.stages) {
    if (std::abs(st.static_vertical) < 1.0 && std::abs(st.vertical) < 1.0) {
      std::snprintf(line, sizeof line, "stage %s: %d elements, no vertical force (they act across and along)\n",
                    st.name.c_str(), st.elements);
      out += line;
      continue;
    }
    std::snprintf(line, sizeof line,
                  "stage %s: %d elements, vertical %.1f N (static %.1f N); the bodies resting on it weigh %.1f N "
                  "(%+.3f %%)\n",
                  st.name.c_str(), st.elements, st.vertical, st.static_vertical, st.weight,
                  st.weight != 0.0 ? 100.0 * (st.vertical - st.weight) / st.weight : 0.0);
    out += line;
  }
  if (f.stages.empty()) out += "no element names a stage (stage = \"primary\", ... in the vehicle file)\n";
  return out;
}

std::string StartForcesJson(const std::string& scenario, const std::string& vehicle, const StartForces& f) {
  nlohmann::json j;
  j["scenario"] = scenario;
  j["vehicle"] = vehicle;
  j["elements"] = nlohmann::json::array();
  for (const StartForceRow& r : f.rows)
    j["elements"].push_back({{"name", r.name},
                             {"kind", r.kind},
                             {"stage", r.stage},
                             {"body_a", r.body_a},
                             {"body_b", r.body_b},
                             {"force_n", {r.force.x(), r.force.y(), r.force.z()}},
                             {"moment_nm", {r.moment.x(), r.moment.y(), r.moment.z()}},
                             {"static_vertical_force_n", r.static_vertical}});
  j["stages"] = nlohmann::json::array();
  for (const StartStage& st : f.stages)
    j["stages"].push_back({{"name", st.name},
                           {"elements", st.elements},
                           {"vertical_force_n", st.vertical},
                           {"static_vertical_force_n", st.static_vertical},
                           {"weight_carried_n", st.weight}});
  return j.dump(2) + "\n";
}

namespace {

// " (wheelset1 left, t 2.35 s)" for a peak's place, "" if none recorded
std::string PeakAt(const std::string& where, double t) {
  if (where.empty()) return "";
  char buf[160];
  std::snprintf(buf, sizeof buf, " (%s, t %.2f s)", where.c_str(), t);
  return buf;
}

double MeanSpeed(const RunSummary& r) {
  return r.simulated > 0 ? (r.last_distance - r.first_distance) / r.simulated : r.start_speed;
}

}  // namespace

std::string FormatRunSummary(const std::string& scenario, const RunSummary& r, const std::string& results) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%s: %s after %.3f s simulated in %.3f s wall (%.1fx real time), %ld steps, %ld rhs\n"
                "  speed %.2f m/s (%.1f km/h) at the start, %.2f m/s (%.1f km/h) mean over %.1f m\n"
                "  max |y| %.2f mm%s\n  max Q %.1f kN%s\n  max |Y| %.1f kN%s\n  max |Y/Q| %.3f%s\n  -> %s\n",
                scenario.c_str(), r.status.c_str(), r.simulated, r.wall, r.wall > 0 ? r.simulated / r.wall : 0.0,
                r.stats.steps, r.stats.rhs_evaluations, r.start_speed, r.start_speed * 3.6, MeanSpeed(r),
                MeanSpeed(r) * 3.6, r.last_distance - r.first_distance, r.max_lateral * 1e3,
                PeakAt(r.max_lateral_at, r.max_lateral_t).c_str(), r.max_q * 1e-3,
                PeakAt(r.max_q_at, r.max_q_t).c_str(), r.max_y * 1e-3, PeakAt(r.max_y_at, r.max_y_t).c_str(),
                r.max_l_over_v, PeakAt(r.max_l_over_v_at, r.max_l_over_v_t).c_str(), results.c_str());
  return buf;
}

std::string RunSummaryJson(const std::string& scenario, const RunSummary& r, const std::string& results) {
  auto peak = [](double value, const std::string& at, double t) {
    return nlohmann::json{{"value", value}, {"at", at}, {"time_s", t}};
  };
  nlohmann::json j;
  j["scenario"] = scenario;
  j["results"] = results;
  j["status"] = r.status;
  j["ok"] = r.ok;
  j["simulated_s"] = r.simulated;
  j["wall_s"] = r.wall;
  j["real_time_factor"] = r.wall > 0 ? r.simulated / r.wall : 0.0;
  j["steps"] = r.stats.steps;
  j["rhs_evaluations"] = r.stats.rhs_evaluations;
  j["start_speed_m_s"] = r.start_speed;
  j["mean_speed_m_s"] = MeanSpeed(r);
  j["distance_m"] = r.last_distance - r.first_distance;
  j["max_lateral_m"] = peak(r.max_lateral, r.max_lateral_at, r.max_lateral_t);
  j["max_Q_n"] = peak(r.max_q, r.max_q_at, r.max_q_t);
  j["max_Y_n"] = peak(r.max_y, r.max_y_at, r.max_y_t);
  j["max_Y_over_Q"] = peak(r.max_l_over_v, r.max_l_over_v_at, r.max_l_over_v_t);
  return j.dump(2) + "\n";
}

std::string FormatRunProgress(const RunProgress& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "t %.2f / %.2f s, s %.1f m, v %.2f m/s, %.1fx real time", p.t, p.duration, p.distance,
                p.speed, p.wall > 0.0 ? p.t / p.wall : 0.0);
  return buf;
}

ProgressFunction TerminalProgress() {
  if (!isatty(2)) return {};
  auto last = std::make_shared<double>(-1.0);
  return [last](const RunProgress& p) {
    if (!p.last && p.wall - *last < 0.5) return;
    *last = p.wall;
    std::fprintf(stderr, "\rrun: %s   ", FormatRunProgress(p).c_str());
    if (p.last) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

}  // namespace flange::runtime
