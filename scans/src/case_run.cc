#include "flange/scans/case_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "flange/analysis/comfort_report.h"
#include "flange/analysis/functionals.h"
#include "flange/analysis/signal.h"
#include "flange/formats/error.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/scenario_file.h"

namespace flange::scans {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The functional of one series over the quantity's window, after its filters.
double SeriesValue(const Quantity& q, const std::string& results, const std::string& series, std::string* units) {
  const analysis::Signal s = analysis::ReadResultsSignal(results, series, analysis::Abscissa::kDistance);
  *units = s.units;
  std::vector<double> v = s.v;
  if (q.lowpass > 0.0)  // the filter's step is in time: the series against time too
    v = analysis::LowPass(v, analysis::UniformStep(analysis::ReadResultsSignal(results, series)), q.lowpass);
  if (q.sliding > 0.0) v = analysis::SlidingMean(s.x, v, q.sliding);
  std::vector<double> kept;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (q.from > q.to || (s.x[i] >= q.from && s.x[i] <= q.to)) kept.push_back(v[i]);
  if (kept.empty()) throw std::invalid_argument("no samples in the window");
  return analysis::Evaluate(q.functional, kept);
}

double FunctionalValue(const Quantity& q, const std::string& results, std::string* units) {
  std::vector<std::string> series = {q.variable};
  if (q.variable.find_first_of("*?") != std::string::npos) {
    series = analysis::MatchResultsDatasets(results, q.variable);
    if (series.empty()) throw std::invalid_argument("no series matches " + q.variable);
  }
  double best = kNaN;
  for (const std::string& name : series) {
    const double v = SeriesValue(q, results, name, units);
    if (std::isnan(best) || (q.smallest ? v < best : v > best)) best = v;
  }
  return best;
}

double ComfortValue(const Quantity& q, const std::string& results, std::string* units) {
  using analysis::ComfortIndex;
  const analysis::ComfortInputs in = analysis::SensorInputs(results, q.sensor);
  const bool mean = q.comfort == "nmv" || q.comfort == "nvd";
  const bool sperling = q.comfort.rfind("sperling", 0) == 0;
  const ComfortIndex index = mean ? ComfortIndex::kNmv : sperling ? ComfortIndex::kSperling : ComfortIndex::kCc;
  const analysis::ComfortReport r = analysis::EvaluateComfort(in, {index}, 1.0, 0.0);
  *units = index == ComfortIndex::kCc ? "m/s^2" : "1";
  if (q.comfort == "nmv") return r.mean->nmv;
  if (q.comfort == "nvd") return r.mean->nvd;
  if (q.comfort == "sperling_lateral") return r.sperling_lateral->wz;
  if (q.comfort == "sperling_vertical") return r.sperling_vertical->wz;
  const int axis = q.comfort == "cc_x_max" ? 0 : q.comfort == "cc_y_max" ? 1 : 2;
  return r.cc[axis]->max;
}

double RunValue(const Quantity& q, const runtime::RunSummary& sum, const std::string& results, std::string* units) {
  if (q.run == "simulated") return *units = "s", sum.simulated;
  if (q.run == "max_lateral") return *units = "m", sum.max_lateral;
  if (q.run == "max_Q") return *units = "N", sum.max_q;
  if (q.run == "max_Y") return *units = "N", sum.max_y;
  if (q.run == "max_L_over_V") return *units = "1", sum.max_l_over_v;
  *units = "1";
  Quantity sf;
  sf.variable = "wheelset*/*/safety_factor";
  sf.functional = analysis::ParseFunctional("min");
  sf.smallest = true;
  return FunctionalValue(sf, results, units);
}

}  // namespace

std::vector<std::string> CaseOverrides(const ScanCase& c, const std::filesystem::path& folder) {
  std::vector<std::string> sets = c.sets;
  for (const PreparedInput& in : c.prepared)
    sets.push_back(in.sets + "=" + (folder / "prepared" / in.file_name).string());
  return sets;
}

std::string DescribeCase(const ScanDefinition& d, const ScanCase& c) {
  std::string s;
  for (std::size_t i = 0; i < d.parameters.size(); ++i)
    s += (i ? ", " : "") + d.parameters[i].key + " = " + d.parameters[i].values[c.level[i]].text;
  return s;
}

void InCase(const ScanDefinition& d, const ScanCase& c, const std::function<void()>& check) {
  try {
    check();
  } catch (const InputError& e) {
    throw InputError(d.file.string(), "case " + std::to_string(c.id) + " (" + DescribeCase(d, c) + ")", e.what());
  }
}

runtime::Scenario ReadCaseScenario(const ScanDefinition& d, const ScanCase& c, const std::filesystem::path& folder) {
  runtime::Scenario s;
  InCase(d, c, [&] { s = runtime::ReadScenario(d.scenario, CaseOverrides(c, folder)); });
  return s;
}

std::string CaseResultsName(const ScanCase& c) {
  char name[48];
  std::snprintf(name, sizeof name, "cases/case_%04d.h5", c.id);
  return name;
}

void EvaluateQuantities(const ScanDefinition& d, const runtime::RunSummary& sum, const std::filesystem::path& results,
                        CaseRecord* r) {
  r->values.assign(d.quantities.size(), kNaN);
  r->units.assign(d.quantities.size(), "");
  for (std::size_t k = 0; k < d.quantities.size(); ++k) {
    const Quantity& q = d.quantities[k];
    try {
      switch (q.kind) {
        case Quantity::Kind::kRun:
          r->values[k] = RunValue(q, sum, results.string(), &r->units[k]);
          break;
        case Quantity::Kind::kFunctional:
          r->values[k] = FunctionalValue(q, results.string(), &r->units[k]);
          break;
        case Quantity::Kind::kComfort:
          r->values[k] = ComfortValue(q, results.string(), &r->units[k]);
          break;
      }
    } catch (const std::exception& e) {
      r->values[k] = kNaN;
      r->notes += (r->notes.empty() ? "" : "; ") + q.name + ": " + e.what();
    }
  }
}

CaseRecord RunCase(const ScanDefinition& d, const ScanCase& c, const std::filesystem::path& folder) {
  CaseRecord r;
  r.id = c.id;
  r.key = c.key;
  const auto t0 = std::chrono::steady_clock::now();
  const std::filesystem::path results = folder / CaseResultsName(c);
  try {
    const runtime::Scenario s = ReadCaseScenario(d, c, folder);
    std::filesystem::create_directories(results.parent_path());
    runtime::CheckRunOutputs(s, results);
    const runtime::RunSummary sum = runtime::RunScenario(s, results);
    r.status = sum.status;
    r.ok = sum.ok;
    r.results = CaseResultsName(c);
    EvaluateQuantities(d, sum, results, &r);
  } catch (const std::exception& e) {
    r.status = std::string("failed: ") + e.what();
    r.ok = false;
    r.values.assign(d.quantities.size(), kNaN);
    r.units.assign(d.quantities.size(), "");
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace flange::scans
