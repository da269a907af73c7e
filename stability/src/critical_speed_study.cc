#include "flange/stability/critical_speed_study.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "flange/formats/error.h"
#include "flange/formats/irregularity_file.h"
#include "flange/formats/text_fields.h"
#include "flange/stability/root_locus.h"

namespace flange::stability {
namespace {

constexpr double kMargin = 100.0;  // m of track beyond the runs' end

bool Slow(const CriticalSpeedStudy& study) { return study.method == CriticalSpeedStudy::kSlowDecrease; }

double TopSpeed(const CriticalSpeedStudy& study) {
  return Slow(study) ? study.slow.start_speed : study.multivariant.speeds.back();
}

runtime::RailIrregularities Excite(const CriticalSpeedStudy& study, const StabilityCase& c, double length) {
  if (study.irregularities.empty()) return MakeExcitation(study.excitation, LeadingStation(c), length);
  runtime::RailIrregularities r;
  try {
    r = runtime::RailIrregularities(ReadIrregularityFile(study.irregularities), 1.0);
  } catch (const std::invalid_argument& e) {
    throw InputError(study.irregularities.string(), "", e.what());
  }
  if (r.end() < length - kMargin)
    throw InputError(
        study.irregularities.string(), "",
        "covers up to s = " + FormatNumber(r.end()) + " m but the runs need " + FormatNumber(length - kMargin) + " m");
  return r;
}

void SlowDecreaseInto(const runtime::Scenario& s, const StabilityCase& c, const runtime::RailIrregularities& e,
                      const CriticalSpeedStudy& study, const NonlinearProgress& progress, CriticalSpeedData* d) {
  const SlowDecreaseSettings& o = study.slow;
  const SlowDecreaseResult r = SlowDecrease(c, e, o, study.nonlinear, progress);
  if (!r.ok && r.time.size() < 2)
    throw InputError(s.file.string(), "", "the run fails at the start speed: " + r.status);
  if (!r.ok && !r.found)
    throw InputError(s.file.string(), "",
                     "the run at the start speed " + FormatNumber(o.start_speed) + " m/s " + r.status);
  d->time = r.time;
  d->speed = r.speed;
  d->lateral = r.lateral;
  d->amplitude = r.amplitude;
  d->status = r.status;
  d->found = r.found;
  d->critical = r.critical;
  d->numbers["deceleration_m_s2"] = o.deceleration;
  d->numbers["window_s"] = o.window;
  d->numbers["dwell_s"] = o.dwell;
  d->numbers["start_speed_m_s"] = o.start_speed;
  d->numbers["end_speed_m_s"] = o.end_speed;
}

void MultivariantInto(const StabilityCase& c, const runtime::RailIrregularities& e, const CriticalSpeedStudy& study,
                      const NonlinearProgress& progress, CriticalSpeedData* d) {
  const MultivariantResult r = Multivariant(c, e, study.multivariant, study.nonlinear, progress);
  for (const VariantResult& v : r.variants) {
    d->speed.push_back(v.speed);
    d->amplitude.push_back(v.amplitude);
    d->rms.push_back(v.rms);
    d->stable.push_back(v.stable ? 1.0 : 0.0);
    d->statuses.push_back(v.status);
  }
  d->found = r.found;
  d->critical = r.critical;
  d->low = r.low;
  d->high = r.high;
  d->status = r.found                     ? "bracketed"
              : r.variants.front().stable ? "stable at every speed"
                                          : "unstable from the lowest speed";
  d->numbers["duration_s"] = study.multivariant.duration;
  d->numbers["last_s"] = study.multivariant.last;
}

}  // namespace

double StudyRunLength(const CriticalSpeedStudy& study) {
  if (!Slow(study)) return TopSpeed(study) * study.multivariant.duration;
  const SlowDecreaseSettings& o = study.slow;
  return o.start_speed * o.dwell + (o.start_speed * o.start_speed - o.end_speed * o.end_speed) / (2.0 * o.deceleration);
}

CriticalSpeedData RunCriticalSpeedStudy(const runtime::Scenario& s, const CriticalSpeedStudy& study,
                                        const NonlinearProgress& progress) {
  if (!Slow(study) && study.multivariant.speeds.empty())
    throw std::invalid_argument("critical-speed study: no speeds for the multivariant runs");
  const double run = StudyRunLength(study);
  const StabilityCase c(s, run + kMargin);
  const runtime::RailIrregularities excitation = Excite(study, c, LeadingStation(c) + run + kMargin);
  CriticalSpeedData d;
  d.method = Slow(study) ? "slow-decrease" : "multivariant";
  d.vehicle = c.model().name;
  d.scenario = s.text;
  d.numbers["threshold_m"] = study.nonlinear.threshold;
  if (Slow(study)) SlowDecreaseInto(s, c, excitation, study, progress, &d);
  else MultivariantInto(c, excitation, study, progress, &d);
  if (study.linear) {
    // from the lowest speed up to three times the highest: the linear
    // critical speed often lies well above the nonlinear one
    const double lo = Slow(study) ? study.slow.end_speed : study.multivariant.speeds.front();
    const double hi = 3.0 * TopSpeed(study), step = std::max(1.0, (hi - lo) / 100.0);
    std::vector<double> grid;
    for (double v = lo; v < hi + 1e-9; v += step) grid.push_back(v);
    try {
      const RootLocus locus = ComputeRootLocus(c, grid, {});
      if (locus.critical.found) d.linear = locus.critical.speed;
    } catch (const std::runtime_error& e) {
      throw InputError(s.file.string(), "", std::string("--linear: ") + e.what());
    }
  }
  return d;
}

}  // namespace flange::stability
