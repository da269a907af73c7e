#include "flange/runtime/run/simulation_loop.h"

#include <atomic>
#include <chrono>
#include <cmath>

#include "flange/formats/text_fields.h"

namespace flange::runtime {
namespace {

std::atomic<const char*> g_stop{nullptr};
static_assert(std::atomic<const char*>::is_always_lock_free, "a signal handler may only store lock-free atomics");

}  // namespace

void RequestStop(const char* why) { g_stop.store(why); }
void ClearStopRequest() { g_stop.store(nullptr); }

std::vector<double> OutputTimes(double duration, double output_step) {
  std::vector<double> t;
  // whole steps, with a relative slack so that 0.6 / 0.005 is 120 steps
  const double whole = std::floor(duration / output_step * (1.0 + 1e-12) + 1e-9);
  const std::size_t n = static_cast<std::size_t>(whole);
  t.reserve(n + 1);
  for (std::size_t k = 1; k <= n; ++k) t.push_back(static_cast<double>(k) * output_step);
  if (t.empty() || duration - t.back() > 1e-9 * output_step) t.push_back(duration);
  else t.back() = duration;  // the end time exactly, not k * step's round-off
  return t;
}

void RunLoop(double duration, double output_step, Stepper& in, double* x, const std::function<void(double)>& record,
             const std::function<Stop(double)>& check, const SpeedProfile& frame, const ProgressFunction& progress,
             RunSummary* sum) {
  const auto start = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto report = [&](double t, bool last) {
    if (!progress) return;
    const SpeedProfile::Point p = frame.At(t);
    progress({t, duration, p.s, p.v, wall(), last});
  };
  record(0.0);
  sum->status = "completed";
  sum->ok = true;
  sum->interrupted = false;
  sum->simulated = 0.0;
  for (const double t : OutputTimes(duration, output_step)) {
    if (const char* why = g_stop.load()) {
      sum->status = "interrupted at t = " + FormatNumber(sum->simulated) + " s (" + why + "); results up to there";
      sum->ok = false;
      sum->interrupted = true;
      break;
    }
    if (!in.Advance(t, x)) {
      sum->status = in.error();
      sum->ok = false;
      break;
    }
    record(t);
    sum->simulated = t;
    report(t, false);
    if (const Stop stop = check(t); !stop.status.empty()) {
      sum->status = stop.status;
      sum->ok = stop.ok;
      break;
    }
  }
  report(sum->simulated, true);
  sum->wall = wall();
  sum->stats = in.Stats();
}

}  // namespace flange::runtime
