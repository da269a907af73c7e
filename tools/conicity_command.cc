#include "conicity_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli_common.h"
#include "flange/contact/pair.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/csv_table.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/profiles/flange_dimensions.h"
#include "pair_command.h"

namespace flange::cli {

std::vector<double> ParseAmplitudes(const std::string& text) {
  auto num = [&](std::string_view f) {
    const auto v = ParseNumber(Trim(f));
    if (!v || !(*v > 0.0))
      throw InputError("<command line>", "--amplitudes", "expected positive numbers in mm, got '" + text + "'");
    return *v;
  };
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    const std::size_t a = text.find(':'), b = text.find(':', a + 1);
    if (b == std::string::npos)
      throw InputError("<command line>", "--amplitudes", "expected from:step:to, got '" + text + "'");
    const double from = num(std::string_view(text).substr(0, a)),
                 step = num(std::string_view(text).substr(a + 1, b - a - 1)),
                 to = num(std::string_view(text).substr(b + 1));
    if (to < from || (to - from) / step > 10000)
      throw InputError("<command line>", "--amplitudes", "expected from <= to and at most 10000 steps");
    for (int k = 0;; ++k) {
      const double v = from + k * step;
      if (v > to + 1e-9) break;
      out.push_back(std::round(v * 1e9) / 1e9);
    }
  } else {
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t c = text.find(',', start);
      out.push_back(num(std::string_view(text).substr(start, c == std::string::npos ? std::string::npos : c - start)));
      if (c == std::string::npos) break;
      start = c + 1;
    }
  }
  return out;
}

ConicityCommand::ConicityCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("conicity", "equivalent conicity tan(gamma_e) versus amplitude (EN 15302, §1.3.1.1.3)");
  app_->footer(
      "From a dr(y) curve:  flange conicity --rrd pair.csv --csv conicity.csv\n"
      "From a pair:         flange conicity --wheel s1002 --rail 60e1 --inclination 1:40\n"
      "Fleet (one row per wheel): flange conicity --rail 60e1 --csv fleet.csv wheels/*.whl");
  geometry_.Add(app_);
  app_->add_option("--rrd", rrd_, "dr(y) curve: CSV with columns y_mm,dr_mm (e.g. from flange pair --csv)");
  app_->add_option("--method", method_, "en15302 (integration), harmonic (linearisation) or gauss (weighted fit)")
      ->capture_default_str();
  app_->add_option("--amplitudes", amplitudes_, "amplitudes in mm: from:step:to or a,b,c")->capture_default_str();
  app_->add_option("--sigma", sigma_mm_, "gauss method: standard deviation of the weight (mm)")
      ->capture_default_str()
      ->check(Within(0.001, 100.0));
  app_->add_option("--csv", csv_out_, "write amplitude_mm,tan_gamma_e (or the fleet summary) to this CSV file");
  app_->add_option("wheels", wheels_, "fleet mode: wheel profile files or folders, each against --rail");
  app_->add_flag("--json", json_, "print the result as JSON");
}

int ConicityCommand::Run() {
  if (!wheels_.empty()) return Fleet();
  contact::ConicityOptions opt;
  opt.method = contact::ParseConicityMethod(method_);
  opt.sigma_mm = sigma_mm_;
  contact::RrdCurve rrd;
  std::string source;
  if (!rrd_.empty()) {
    if (geometry_.HasProfiles()) throw std::invalid_argument("give either --rrd or wheel profiles, not both");
    const CsvTable t = ReadCsvTable(rrd_, {"y_mm", "dr_mm"});
    rrd.y_mm = t.Column("y_mm", rrd_);
    rrd.dr_mm = t.Column("dr_mm", rrd_);
    try {
      contact::ValidateRrd(rrd, "columns y_mm,dr_mm");
    } catch (const std::invalid_argument& e) {
      throw InputError(rrd_, "", e.what());
    }
    source = rrd_;
  } else {
    const contact::WheelsetSetup setup = geometry_.Setup();
    rrd = contact::AnalysePair(setup, geometry_.Criteria()).Rrd();
    source = geometry_.Describe(setup);
  }
  CsvTable table;
  table.names = {"amplitude_mm", "tan_gamma_e", "centre_mm"};
  table.columns.resize(3);
  std::vector<std::string> skipped;
  for (double a : ParseAmplitudes(amplitudes_)) {
    try {
      const contact::ConicityResult c = contact::EquivalentConicity(rrd, a, opt);
      table.columns[0].push_back(a);
      table.columns[1].push_back(c.tan_gamma_e);
      table.columns[2].push_back(c.centre_mm);
    } catch (const std::domain_error& e) {
      skipped.push_back(e.what());
    }
  }
  if (table.columns[0].empty())
    throw std::invalid_argument("no amplitude could be evaluated: " +
                                (skipped.empty() ? std::string() : skipped.front()));
  if (!csv_out_.empty()) WriteCsvTable(csv_out_, table);
  auto at = [&](double a) {
    const auto& amp = table.columns[0];
    for (std::size_t i = 0; i < amp.size(); ++i)
      if (std::abs(amp[i] - a) < 1e-9) return table.columns[1][i];
    return std::numeric_limits<double>::quiet_NaN();
  };
  if (json_) {
    nlohmann::json j;
    j["source"] = source;
    j["method"] = contact::ConicityMethodName(opt.method);
    j["amplitude_mm"] = table.columns[0];
    j["tan_gamma_e"] = table.columns[1];
    j["skipped"] = skipped;
    PrintJson(j);
    return kExitOk;
  }
  std::cout << source << "\n  method " << contact::ConicityMethodName(opt.method) << ", " << table.columns[0].size()
            << " amplitudes from " << Fmt(table.columns[0].front(), 2) << " to " << Fmt(table.columns[0].back(), 2)
            << " mm\n";
  for (double a : {2.0, 3.0, 4.0}) {
    const double v = at(a);
    std::cout << "  tan(gamma_e) at " << Fmt(a, 0) << " mm: " << (std::isnan(v) ? std::string("n/a") : Fmt(v, 4))
              << "\n";
  }
  if (!skipped.empty())
    std::cout << "  " << skipped.size() << " amplitude(s) not evaluable, first: " << skipped.front() << "\n";
  if (!csv_out_.empty()) std::cout << "  -> " << csv_out_ << "\n";
  return kExitOk;
}

int ConicityCommand::Fleet() {
  // expand folders into their profile files, sorted for reproducible output
  std::vector<std::filesystem::path> files;
  for (const std::string& w : wheels_) {
    const std::filesystem::path p(w);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> in_dir;
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        const std::string ext = ToLower(e.path().extension().string());
        if (e.is_regular_file() && (ext == ".whl" || ext == ".prf" || ext == ".prw" || ext == ".txt" || ext == ".dat"))
          in_dir.push_back(e.path());
      }
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (std::filesystem::exists(p)) {
      files.push_back(p);
    } else {
      throw InputError(w, "", "no such file or folder");
    }
  }
  if (files.empty()) throw std::invalid_argument("fleet mode: no wheel profile files found");
  std::string csv =
      "wheel,file,tan_gamma_e_2mm,tan_gamma_e_3mm,tan_gamma_e_4mm,sd_mm,sh_mm,qr_mm,contact_type,clearance_mm\n";
  nlohmann::json rows = nlohmann::json::array();
  std::size_t n = 0;
  for (const auto& f : files) {
    ++n;
    std::cerr << "[" << n << "/" << files.size() << "] " << f.filename().string() << "\n";
    const auto wheel = LoadProfileArg(f.string(), ProfileKind::kWheel);
    const contact::WheelsetSetup setup = geometry_.Setup(wheel);
    const contact::PairResult r = contact::AnalysePair(setup, geometry_.Criteria());
    const contact::RrdCurve rrd = r.Rrd();
    const FlangeDimensions fd = ComputeFlangeDimensions(*wheel);
    const double c2 = ConicityOrNaN(rrd, 2.0), c3 = ConicityOrNaN(rrd, 3.0), c4 = ConicityOrNaN(rrd, 4.0);
    double clearance = std::numeric_limits<double>::quiet_NaN();
    for (const auto& fc : r.flange)
      if (fc.found) clearance = std::isnan(clearance) ? fc.clearance_mm : std::min(clearance, fc.clearance_mm);
    // NaN (no conicity at that amplitude, no flange contact) is an empty field
    const auto field = [&](double v, int decimals, const char* column) {
      return CsvFixed(v, decimals, csv_out_, std::string("column ") + column + " row " + std::to_string(n)) + ",";
    };
    csv += wheel->name() + "," + f.filename().string() + "," + field(c2, 5, "tan_gamma_e_2mm") +
           field(c3, 5, "tan_gamma_e_3mm") + field(c4, 5, "tan_gamma_e_4mm") + field(fd.sd_mm, 3, "sd_mm") +
           field(fd.sh_mm, 3, "sh_mm") + field(fd.qr_mm, 3, "qr_mm") + ContactType(r) + "," +
           CsvFixed(clearance, 4, csv_out_, "column clearance_mm row " + std::to_string(n)) + "\n";
    auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    rows.push_back({{"wheel", wheel->name()},
                    {"file", f.string()},
                    {"tan_gamma_e_2mm", num(c2)},
                    {"tan_gamma_e_3mm", num(c3)},
                    {"tan_gamma_e_4mm", num(c4)},
                    {"sd_mm", fd.sd_mm},
                    {"sh_mm", fd.sh_mm},
                    {"qr_mm", fd.qr_mm},
                    {"contact_type", ContactType(r)},
                    {"clearance_mm", num(clearance)}});
    if (!json_)
      std::cout << wheel->name() << ": tan(gamma_e) " << Fmt(c2, 3) << " / " << Fmt(c3, 3) << " / " << Fmt(c4, 3)
                << " at 2/3/4 mm, Sd " << Fmt(fd.sd_mm, 2) << " Sh " << Fmt(fd.sh_mm, 2) << " qR " << Fmt(fd.qr_mm, 2)
                << " mm, " << ContactType(r) << "\n";
  }
  if (!csv_out_.empty()) WriteTextAtomically(csv_out_, csv);
  if (json_) PrintJson(rows);
  else if (!csv_out_.empty()) std::cout << "  -> " << csv_out_ << "\n";
  return kExitOk;
}

}  // namespace flange::cli
