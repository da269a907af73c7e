#include "comfort_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_common.h"
#include "flange/analysis/comfort_report.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/csv_table.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/formats/text_fields.h"

namespace flange::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";

std::string F(double v, int decimals) { return Fmt(v, decimals); }

}  // namespace

void ParseRange(const std::string& text, const std::string& option, double* from, double* to) {
  const std::size_t colon = text.find(':');
  const auto a = colon == std::string::npos ? std::nullopt : ParseNumber(Trim(std::string_view(text).substr(0, colon)));
  const auto b =
      colon == std::string::npos ? std::nullopt : ParseNumber(Trim(std::string_view(text).substr(colon + 1)));
  if (!a || !b || !std::isfinite(*a) || !std::isfinite(*b) || !(*a < *b))
    throw InputError(kCommandLine, option, "expected from:to with from < to, got '" + text + "'");
  *from = *a;
  *to = *b;
}

ComfortCommand::ComfortCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("comfort", "ride comfort of a measuring point: N_MV, Cc, P_CT, P_DE, Sperling's Wz");
  app_->footer(
      "From a run:       flange comfort results.h5 --sensor \"car body centre\"\n"
      "Named datasets:   flange comfort results.h5 --x sensors/s/accelerometer_x --y ... --z ... --roll-rate "
      "bodies/car_body/roll_rate\n"
      "A measured CSV:   flange comfort test.csv --x ax_m_s2 --y ay_m_s2 --z az_m_s2   (first column time_s)\n"
      "Time series:      flange comfort results.h5 --sensor s -o comfort.h5; flange plot comfort comfort.h5 -o c.png");
  app_->add_option("input", input_, "results file (HDF5) or a CSV record")->required();
  app_->add_option("--sensor", sensor_, "a sensor of the run: its accelerometer x, y, z and its body's roll rate");
  app_->add_option("--x", x_, "longitudinal acceleration: a results dataset or a CSV column (m/s^2)");
  app_->add_option("--y", y_, "lateral acceleration (m/s^2)");
  app_->add_option("--z", z_, "vertical acceleration (m/s^2)");
  app_->add_option("--roll-rate", roll_, "car body roll rate for P_CT (rad/s)");
  app_->add_option("--index", indices_, "indices: nmv, cc, pct, pde, sperling (comma-separated)")
      ->capture_default_str();
  app_->add_option("--curve", curve_, "P_CT: the curve with its transitions, from:to (s); default the whole record");
  app_->add_flag("--json", json_, "print the result as JSON");
  app_->add_option("--csv", csv_, "write index,value,units rows to this CSV file");
  app_->add_option("-o,--output,--out", out_,
                   "write the time series (Cc(t), P_DE(t), the 1 s means, block values) to HDF5");
}

int ComfortCommand::Run() {
  const std::vector<analysis::ComfortIndex> indices = analysis::ParseComfortIndices(indices_);
  double from = 1.0, to = 0.0;
  if (!curve_.empty()) ParseRange(curve_, "--curve", &from, &to);
  const bool results = h5::PeekFormatKind(input_) == h5::kResultsKind;
  analysis::ComfortInputs in;
  if (!sensor_.empty()) {
    if (!results) throw InputError(input_, "", "--sensor needs a results file");
    if (!x_.empty() || !y_.empty() || !z_.empty())
      throw InputError(kCommandLine, "--sensor", "give a sensor or the datasets, not both");
    in = analysis::SensorInputs(input_, sensor_);
  } else {
    if (x_.empty() && y_.empty() && z_.empty())
      throw InputError(kCommandLine, "--sensor", "give a --sensor, or the accelerations with --x, --y, --z");
    auto read = [&](const std::string& name) {
      return results ? analysis::ReadResultsSignal(input_, name) : analysis::ReadCsvSignal(input_, name);
    };
    if (!results && ToLower(std::filesystem::path(input_).extension().string()) != ".csv")
      throw InputError(input_, "", "expected a flange results file or a CSV record (.csv)");
    if (!x_.empty()) in.x = read(x_);
    if (!y_.empty()) in.y = read(y_);
    if (!z_.empty()) in.z = read(z_);
    in.where = input_;
  }
  if (!roll_.empty())
    in.roll = results ? analysis::ReadResultsSignal(input_, roll_) : analysis::ReadCsvSignal(input_, roll_);
  const analysis::ComfortReport r = analysis::EvaluateComfort(in, indices, from, to);
  if (!out_.empty()) analysis::WriteComfortFile(out_, r);
  // the values as rows: index, value, units
  struct Row {
    std::string name;
    double value;
    std::string units;
  };
  std::vector<Row> rows;
  if (r.mean) {
    rows.push_back({"nmv", r.mean->nmv, "1"});
    rows.push_back({"nvd", r.mean->nvd, "1"});
    rows.push_back({"ax95", r.mean->ax95, "m/s^2"});
    rows.push_back({"ay95", r.mean->ay95, "m/s^2"});
    rows.push_back({"az95", r.mean->az95, "m/s^2"});
  }
  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (r.cc[k]) rows.push_back({std::string("cc_") + axis[k] + "_max", r.cc[k]->max, "m/s^2"});
  if (r.pct) {
    rows.push_back({"pct_standing", r.pct->pct_standing, "%"});
    rows.push_back({"pct_seated", r.pct->pct_seated, "%"});
  }
  if (r.pde) rows.push_back({"pde_max", r.pde->pde_max, "%"});
  if (r.sperling_lateral) rows.push_back({"wz_lateral", r.sperling_lateral->wz, "1"});
  if (r.sperling_vertical) rows.push_back({"wz_vertical", r.sperling_vertical->wz, "1"});
  if (!csv_.empty()) {
    std::string csv = "index,value,units\n";
    for (const Row& row : rows) csv += row.name + "," + CsvNumber(row.value, csv_, row.name) + "," + row.units + "\n";
    WriteTextAtomically(csv_, csv);
  }
  if (json_) {
    nlohmann::json j;
    j["source"] = r.where;
    j["duration_s"] = r.duration;
    j["step_s"] = r.step;
    for (const Row& row : rows) j["values"][row.name] = row.value;
    if (r.mean) j["nmv_blocks"] = r.mean->blocks;
    for (int k = 0; k < 3; ++k)
      if (r.cc[k]) {
        nlohmann::json c = {{"max_m_s2", r.cc[k]->max}, {"t_max_s", r.cc[k]->t_max}};
        for (int cls = 0; cls < 4; ++cls) c["share"][analysis::ComfortClassName(cls)] = r.cc[k]->share[cls];
        j["cc"][axis[k]] = c;
      }
    if (r.pct)
      j["pct"] = {{"from_s", r.pct_from},
                  {"to_s", r.pct_to},
                  {"y_max_m_s2", r.pct->y_max},
                  {"jerk_max_m_s3", r.pct->jerk_max},
                  {"roll_max_rad_s", r.pct->roll_max}};
    if (r.pde) j["pde"] = {{"max_percent", r.pde->pde_max}, {"t_max_s", r.pde->t_max}};
    PrintJson(j);
    return kExitOk;
  }
  std::cout << "comfort of " << r.where << ": " << F(r.duration, 1) << " s at " << F(1.0 / r.step, 0) << " Hz\n";
  if (r.mean)
    std::cout << "  N_MV " << F(r.mean->nmv, 2) << " (aXP95 " << F(r.mean->ax95, 3) << ", aYP95 " << F(r.mean->ay95, 3)
              << ", aZP95 " << F(r.mean->az95, 3) << " m/s^2 over " << r.mean->blocks << " blocks of 5 s"
              << (r.mean->blocks < 60 ? "; EN 12299 evaluates 5 min (60 blocks)" : "") << "), N_VD standing "
              << F(r.mean->nvd, 2) << "\n";
  for (int k = 0; k < 3; ++k) {
    if (!r.cc[k]) continue;
    const analysis::ContinuousComfort& c = *r.cc[k];
    std::cout << "  Cc_" << axis[k] << " max " << F(c.max, 3) << " m/s^2 at " << F(c.t_max, 2) << " s ("
              << analysis::ComfortClassName(analysis::ComfortClass(c.max)) << "); time in classes";
    for (int cls = 0; cls < 4; ++cls) std::cout << (cls ? ", " : " ") << F(100.0 * c.share[cls], 0) << " %";
    std::cout << "\n";
  }
  if (r.pct)
    std::cout << "  P_CT standing " << F(r.pct->pct_standing, 1) << " %, seated " << F(r.pct->pct_seated, 1)
              << " % over " << F(r.pct_from, 1) << ":" << F(r.pct_to, 1) << " s (|y| " << F(r.pct->y_max, 3)
              << " m/s^2, jerk " << F(r.pct->jerk_max, 3) << " m/s^3, roll rate " << F(r.pct->roll_max, 4)
              << " rad/s)\n";
  if (r.pde) std::cout << "  P_DE max " << F(r.pde->pde_max, 1) << " % at " << F(r.pde->t_max, 2) << " s\n";
  if (r.sperling_lateral || r.sperling_vertical)
    std::cout << "  Sperling Wz" << (r.sperling_lateral ? " lateral " + F(r.sperling_lateral->wz, 2) : "")
              << (r.sperling_vertical ? " vertical " + F(r.sperling_vertical->wz, 2) : "") << "\n";
  if (!out_.empty()) std::cout << "  -> " << out_ << "\n";
  if (!csv_.empty()) std::cout << "  -> " << csv_ << "\n";
  return kExitOk;
}

}  // namespace flange::cli
