#include "critical_speed_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <thread>

#include "cli_common.h"
#include "flange/formats/critical_speed_file.h"
#include "flange/formats/csv_table.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/runtime/run/scenario_file.h"
#include "flange/stability/critical_speed_study.h"
#include "flange/stability/root_locus.h"
#include "run_app.h"

namespace flange::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";
constexpr double kDecelerationRange[2] = {0.1, 0.2};  // m/s^2, §1.7.1

// the result as --json prints it
nlohmann::json CriticalSpeedJson(const CriticalSpeedData& d) {
  nlohmann::json j = {{"method", d.method}, {"vehicle", d.vehicle}, {"found", d.found}, {"status", d.status}};
  if (d.found) j["critical_speed_m_s"] = d.critical;
  if (d.found && d.method == "multivariant") {
    j["low_m_s"] = d.low;
    j["high_m_s"] = d.high;
  }
  if (d.linear) j["linear_critical_speed_m_s"] = *d.linear;
  if (d.method == "multivariant") {
    j["runs"] = nlohmann::json::array();
    for (std::size_t i = 0; i < d.speed.size(); ++i)
      j["runs"].push_back({{"speed_m_s", d.speed[i]},
                           {"amplitude_m", d.amplitude[i]},
                           {"rms_m", d.rms[i]},
                           {"stable", d.stable[i] > 0.5},
                           {"status", d.statuses[i]}});
  }
  return j;
}

// the result as the command prints it: the runs (multivariant, judged over
// their `last` seconds), the critical speed, and the linear one if asked
void PrintCriticalSpeed(const CriticalSpeedData& d, double last, bool linear) {
  if (d.method == "multivariant") {
    std::printf("multivariant runs of %s: amplitude of the leading wheelset over the last %s s\n", d.vehicle.c_str(),
                Fmt(last, 2).c_str());
    std::printf("  %9s  %9s  %14s  %10s  %s\n", "v (m/s)", "v (km/h)", "amplitude (mm)", "RMS (mm)", "");
    for (std::size_t i = 0; i < d.speed.size(); ++i)
      std::printf("  %9s  %9s  %14s  %10s  %s\n", Fmt(d.speed[i], 2).c_str(), Fmt(3.6 * d.speed[i], 1).c_str(),
                  Fmt(1e3 * d.amplitude[i], 3).c_str(), Fmt(1e3 * d.rms[i], 3).c_str(),
                  d.stable[i] > 0.5 ? "stable" : ("unstable: " + d.statuses[i]).c_str());
  }
  if (d.found) {
    std::printf("critical speed (%s): %s m/s (%s km/h)", d.method.c_str(), Fmt(d.critical, 2).c_str(),
                Fmt(3.6 * d.critical, 1).c_str());
    if (d.method == "multivariant")
      std::printf(", between %s and %s m/s", Fmt(d.low, 2).c_str(), Fmt(d.high, 2).c_str());
    std::printf("\n");
  } else {
    std::printf("critical speed (%s): not found: %s\n", d.method.c_str(), d.status.c_str());
  }
  if (linear)
    std::printf("linear critical speed: %s\n",
                d.linear ? (Fmt(*d.linear, 2) + " m/s (" + Fmt(3.6 * *d.linear, 1) + " km/h)").c_str()
                         : "none up to three times the highest speed");
}

}  // namespace

CriticalSpeedCommand::CriticalSpeedCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("critical-speed",
                               "nonlinear critical speed: slow decrease of speed or multivariant runs (§1.7)");
  app_->footer(
      "Multivariant:   flange critical-speed scenario.toml --speeds 40:110:5 --jobs 2 -o cs.h5 --csv cs.csv\n"
      "Slow decrease:  flange critical-speed scenario.toml --method slow-decrease --from 110 --to 40 -o cs.h5\n"
      "Then:           flange plot critical-speed cs.h5 -o bifurcation.png\n"
      "The excitation: one lateral wave (--kick-mm, --kick-length) ahead of the leading wheelset, and\n"
      "vertical waves on both rails over the whole run (--vertical-mm, --vertical-length); or --irregularities.");
  app_->add_option("scenario", scenario_, "scenario file (TOML), as for flange run")
      ->required()
      ->check(CLI::ExistingFile);
  app_->add_option("--set", overrides_, "override a scenario key, section.key=value (repeatable)");
  app_->add_option("--method", method_, "slow-decrease or multivariant")
      ->capture_default_str()
      ->check(CLI::IsMember({"slow-decrease", "multivariant"}));
  app_->add_option("--speeds", speeds_, "multivariant: the speeds FROM:TO:STEP or a comma list (m/s)");
  app_->add_option("--speeds-kmh", speeds_kmh_, "the same in km/h");
  app_->add_option("--duration", duration_, "multivariant: seconds per run")
      ->capture_default_str()
      ->check(Within(0.1, 1e4));
  app_->add_option("--last", last_, "multivariant: seconds at each run's end that are judged")
      ->capture_default_str()
      ->check(Within(0.01, 1e4));
  app_->add_option("--jobs", jobs_, "multivariant: runs at a time (default the machine's cores)")
      ->check(CLI::Range(1, 1024));
  app_->add_option("--from", from_, "slow decrease: the start speed, above the critical speed (m/s)")
      ->check(Within(1e-3, 1e3));
  app_->add_option("--to", to_, "slow decrease: the end speed, below it (m/s)")->check(Within(1e-3, 1e3));
  app_->add_option("--deceleration", deceleration_, "slow decrease: m/s^2 (the manual: 0.1-0.2)")
      ->capture_default_str()
      ->check(Within(1e-4, 10.0));
  app_->add_option("--window", window_, "slow decrease: the amplitude's trailing window (s)")
      ->capture_default_str()
      ->check(Within(0.01, 100.0));
  app_->add_option("--dwell", dwell_, "slow decrease: seconds at the start speed before braking")
      ->capture_default_str()
      ->check(Within(0.0, 1e4));
  app_->add_option("--threshold-mm", threshold_mm_, "an amplitude of the leading wheelset at or above this is hunting")
      ->capture_default_str()
      ->check(Within(1e-3, 100.0));
  app_->add_option("--kick-mm", kick_mm_, "height of the single lateral wave (mm, both rails)")
      ->capture_default_str()
      ->check(Within(0.0, 100.0));
  app_->add_option("--kick-length", kick_length_, "its wavelength (m)")->capture_default_str()->check(Within(0.5, 1e3));
  app_->add_option("--kick-at", kick_at_, "its start ahead of the leading wheelset (m)")
      ->capture_default_str()
      ->check(Within(0.0, 1e4));
  app_->add_option("--vertical-mm", vertical_mm_, "height of the vertical waves (mm, both rails; 0: none)")
      ->capture_default_str()
      ->check(Within(0.0, 100.0));
  app_->add_option("--vertical-length", vertical_length_, "their wavelength (m)")
      ->capture_default_str()
      ->check(Within(0.5, 1e3));
  app_->add_option("--irregularities", irregularities_, "an irregularity file instead of the excitation above")
      ->check(CLI::ExistingFile);
  app_->add_flag("--linear", linear_,
                 "also the linear critical speed (flange modes' root locus from the lowest speed to three times the "
                 "highest)");
  app_->add_flag("--json", json_, "print the result as JSON");
  app_->add_flag("-q,--quiet", quiet_, "no progress on stderr");
  app_->add_option("-o,--output,--out", out_, "write the curve (amplitude against speed) to this HDF5 file");
  app_->add_option("--csv", csv_, "write the curve to this CSV file");
}

int CriticalSpeedCommand::Run() {
  const bool slow = method_ == "slow-decrease";
  std::vector<double> speeds;
  if (slow) {
    if (app_->count("--speeds") > 0 || app_->count("--speeds-kmh") > 0)
      throw InputError(kCommandLine, "--speeds", "the slow decrease takes --from and --to, not speeds");
    if (!(from_ > 0.0) || !(to_ > 0.0))
      throw InputError(kCommandLine, "--from", "the slow decrease needs --from and --to");
    if (!(from_ > to_)) throw InputError(kCommandLine, "--from", "expected --from above --to (the speed decreases)");
  } else {
    if (from_ > 0.0 || to_ > 0.0)
      throw InputError(kCommandLine, "--from", "--from and --to belong to --method slow-decrease");
    if ((app_->count("--speeds") > 0) == (app_->count("--speeds-kmh") > 0))
      throw InputError(kCommandLine, "--speeds", "the multivariant method needs one of --speeds or --speeds-kmh");
    try {
      const bool kmh = app_->count("--speeds-kmh") > 0;
      speeds = stability::ParseSpeeds(kmh ? speeds_kmh_ : speeds_, kmh);
    } catch (const std::invalid_argument& e) {
      throw InputError(kCommandLine, app_->count("--speeds-kmh") > 0 ? "--speeds-kmh" : "--speeds", e.what());
    }
    if (!(duration_ > last_)) throw InputError(kCommandLine, "--last", "expected --last shorter than --duration");
  }
  // §1.7.1: a deceleration of 0.1-0.2 m/s^2 keeps the hunting amplitude in step
  // with the speed; faster, the amplitude lags and the critical speed comes
  // out low; slower, the run is longer for nothing
  if (slow && (deceleration_ < kDecelerationRange[0] || deceleration_ > kDecelerationRange[1]))
    Warn("--deceleration", FormatNumber(deceleration_) + " m/s^2 is outside the manual's 0.1-0.2 m/s^2 for the slow " +
                               (deceleration_ > kDecelerationRange[1]
                                    ? "decrease: the amplitude lags the speed and the critical speed comes out low"
                                    : "decrease: the run grows long for no better figure"));
  const runtime::Scenario s = runtime::ReadScenario(scenario_, overrides_);
  runtime::PrintScenarioWarnings(s);
  stability::CriticalSpeedStudy study;
  study.method = slow ? stability::CriticalSpeedStudy::kSlowDecrease : stability::CriticalSpeedStudy::kMultivariant;
  study.slow.start_speed = from_;
  study.slow.end_speed = to_;
  study.slow.deceleration = deceleration_;
  study.slow.window = window_;
  study.slow.dwell = dwell_;
  study.multivariant.speeds = speeds;
  study.multivariant.duration = duration_;
  study.multivariant.last = last_;
  study.multivariant.jobs = jobs_ > 0 ? jobs_ : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  study.nonlinear.threshold = threshold_mm_ * 1e-3;
  study.excitation.kick_height = kick_mm_ * 1e-3;
  study.excitation.kick_wavelength = kick_length_;
  study.excitation.kick_ahead = kick_at_;
  study.excitation.vertical_height = vertical_mm_ * 1e-3;
  study.excitation.vertical_wavelength = vertical_length_;
  study.irregularities = irregularities_;
  study.linear = linear_;
  const bool progress = !quiet_ && isatty(2);
  const auto wall0 = std::chrono::steady_clock::now();
  // each run's share done, for the whole study's share and its ETA
  std::map<std::string, double> done;
  const double runs = slow ? 1.0 : static_cast<double>(speeds.size());
  auto report = [&](const std::string& what, double speed, double t, double duration) {
    if (!progress) return;
    done[what] = duration > 0.0 ? t / duration : 1.0;
    double share = 0.0;
    for (const auto& [name, f] : done) share += f;
    share /= runs;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double eta = share > 0.0 ? wall * (1.0 - share) / share : 0.0;
    std::fprintf(stderr, "\rcritical-speed: %s, t = %.0f of %.0f s, v = %.2f m/s; %.0f %% done, ETA %.0f s   ",
                 what.c_str(), t, duration, speed, 100.0 * share, eta);
  };
  const CriticalSpeedData d = [&] {
    try {
      const CriticalSpeedData r = stability::RunCriticalSpeedStudy(s, study, report);
      if (progress) std::fprintf(stderr, "\n");
      return r;
    } catch (...) {
      if (progress) std::fprintf(stderr, "\n");
      throw;
    }
  }();
  if (!out_.empty()) WriteCriticalSpeedFile(out_, d);
  if (!csv_.empty()) {
    CsvTable t;
    t.names = slow ? std::vector<std::string>{"time_s", "speed_m_s", "lateral_m", "amplitude_m"}
                   : std::vector<std::string>{"speed_m_s", "amplitude_m", "rms_m", "stable"};
    t.columns = slow ? std::vector<std::vector<double>>{d.time, d.speed, d.lateral, d.amplitude}
                     : std::vector<std::vector<double>>{d.speed, d.amplitude, d.rms, d.stable};
    WriteCsvTable(csv_, t);
  }
  if (json_) PrintJson(CriticalSpeedJson(d));
  else PrintCriticalSpeed(d, last_, linear_);
  return kExitOk;
}

}  // namespace flange::cli
