#include "stats_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_common.h"
#include "comfort_command.h"
#include "flange/analysis/functionals.h"
#include "flange/analysis/signal.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/csv_table.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/formats/text_fields.h"

namespace flange::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";

}  // namespace

StatsCommand::StatsCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("stats", "statistics and functionals of results datasets or a CSV record (§1.4.3.5)");
  app_->footer(
      "Example: flange stats results.h5 --var wheelset1/left/Y --window 100:600 --filter lowpass:20 \\\n"
      "           --functional rms,p99.85,_4max_mean\n"
      "         flange stats results.h5 --var 'wheelset*/*/Y' --sliding-mean 2 --json\n"
      "Functionals: max, min, mean, rms, std, pNN (e.g. p99.85), _3min_mean, _3max_mean, _3max_zero,\n"
      "_4min_mean, _4max_mean, _4max_zero.");
  app_->add_option("input", input_, "results file (HDF5) or a CSV record (first column time_s or distance_m)")
      ->required();
  app_->add_option("--var", vars_, "datasets (results, * and ? within a path part) or CSV columns")
      ->required()
      ->delimiter(',');
  app_->add_option("--window", window_, "from:to on the abscissa (m or s); default the whole record");
  app_->add_option("--axis", axis_, "abscissa of --window and --sliding-mean: distance or time (results: distance)")
      ->check(CLI::IsMember({"distance", "time"}));
  app_->add_option("--filter", filter_, "lowpass:F: a 4-pole Butterworth low-pass at F Hz before the statistics");
  app_->add_option("--sliding-mean", sliding_, "a centred sliding mean over this length of the abscissa first (m or s)")
      ->check(Within(1e-9, 1e9));
  app_->add_option("--functional", functionals_, "functionals, comma-separated")->capture_default_str();
  app_->add_flag("--json", json_, "print the result as JSON");
  app_->add_option("--csv", csv_, "write one row per variable to this CSV file");
}

int StatsCommand::Run() {
  const std::vector<analysis::Functional> functionals = analysis::ParseFunctionals(functionals_);
  double from = 1.0, to = 0.0;
  if (!window_.empty()) ParseRange(window_, "--window", &from, &to);
  double cutoff = 0.0;
  if (!filter_.empty()) {
    const auto f = filter_.rfind("lowpass:", 0) == 0 ? ParseNumber(Trim(filter_.substr(8))) : std::nullopt;
    if (!f || !(*f > 0.0) || !std::isfinite(*f))
      throw InputError(kCommandLine, "--filter", "expected lowpass:F with F in Hz, got '" + filter_ + "'");
    cutoff = *f;
  }
  const bool results = h5::PeekFormatKind(input_) == h5::kResultsKind;
  if (!results && ToLower(std::filesystem::path(input_).extension().string()) != ".csv")
    throw InputError(input_, "", "expected a flange results file or a CSV record (.csv)");
  // the variables: wildcards expanded over the results' time histories
  std::vector<std::string> names;
  std::size_t n_time = 0;
  if (results) {
    const h5::Reader r(input_, h5::kResultsKind, h5::kResultsVersion);
    n_time = r.ReadVector("/time", 2).size();
    for (const std::string& v : vars_) {
      if (v.find_first_of("*?") == std::string::npos) {
        names.push_back(v);
        continue;
      }
      for (const std::string& d : analysis::MatchResultsDatasets(input_, v)) {
        const h5::Dataset ds = r.ReadDataset(d);
        if (ds.shape.size() == 1 && ds.shape[0] == n_time) names.push_back(d);
      }
    }
  } else {
    names = vars_;
  }
  const analysis::Abscissa axis =
      axis_ == "time" || (axis_.empty() && !results) ? analysis::Abscissa::kTime : analysis::Abscissa::kDistance;
  nlohmann::json j = nlohmann::json::array();
  std::string csv = "variable,units";
  for (const analysis::Functional& f : functionals) csv += "," + f.name;
  csv += ",samples\n";
  std::string text;
  char cell[128];
  std::snprintf(cell, sizeof cell, "%-34s %-7s", "variable", "units");
  text += cell;
  for (const analysis::Functional& f : functionals) {
    std::snprintf(cell, sizeof cell, " %12s", f.name.c_str());
    text += cell;
  }
  text += "\n";
  for (const std::string& name : names) {
    analysis::Signal s;
    std::vector<double> abscissa;
    if (results) {
      s = analysis::ReadResultsSignal(input_, name, analysis::Abscissa::kTime);
      abscissa = axis == analysis::Abscissa::kTime ? s.x : analysis::ReadResultsSignal(input_, name, axis).x;
    } else {
      s = analysis::ReadCsvSignal(input_, name);
      if (!axis_.empty() && (axis == analysis::Abscissa::kTime) != (s.axis == analysis::Abscissa::kTime))
        throw InputError(input_, "line 1", "the record's abscissa is not " + axis_);
      abscissa = s.x;
    }
    std::vector<double> v = s.v;
    if (cutoff > 0.0) {
      if (s.axis != analysis::Abscissa::kTime) throw InputError(input_, name, "--filter needs a record against time");
      const double dt = analysis::UniformStep(s);
      try {
        v = analysis::LowPass(v, dt, cutoff);
      } catch (const std::invalid_argument& e) {
        throw InputError(input_, name,
                         std::string(e.what()) + " (the record is sampled at " + FormatNumber(1.0 / dt) + " Hz)");
      }
    }
    if (sliding_ > 0.0) v = analysis::SlidingMean(abscissa, v, sliding_);
    std::vector<double> kept;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (window_.empty() || (abscissa[i] >= from && abscissa[i] <= to)) kept.push_back(v[i]);
    if (kept.empty()) throw InputError(input_, name, "no samples in the window " + window_);
    nlohmann::json row = {{"variable", name}, {"units", s.units}, {"samples", kept.size()}};
    std::snprintf(cell, sizeof cell, "%-34s %-7s", name.c_str(), s.units.c_str());
    text += cell;
    csv += name + "," + s.units;
    for (const analysis::Functional& f : functionals) {
      double value = 0.0;
      try {
        value = analysis::Evaluate(f, kept);
      } catch (const std::invalid_argument& e) {
        throw InputError(input_, name, e.what());
      }
      row["values"][f.name] = value;
      std::snprintf(cell, sizeof cell, " %12s", FormatNumber(value, 6).c_str());
      text += cell;
      csv += "," + CsvNumber(value, csv_, name + " " + f.name);
    }
    text += "\n";
    csv += "," + std::to_string(kept.size()) + "\n";
    j.push_back(row);
  }
  if (!csv_.empty()) WriteTextAtomically(csv_, csv);
  if (json_) PrintJson(j);
  else std::cout << text << (csv_.empty() ? "" : "  -> " + csv_ + "\n");
  return kExitOk;
}

}  // namespace flange::cli
