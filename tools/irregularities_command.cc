#include "irregularities_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "cli_common.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/irregularity_file.h"
#include "flange/tracks/file_data.h"
#include "flange/tracks/irregularity.h"
#include "flange/tracks/realisation_spectra.h"
#include "flange/tracks/welch.h"

namespace flange::cli {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double Rms(const std::vector<double>& v, std::size_t from = 0) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = from; i < v.size(); ++i, ++n) s += v[i] * v[i];
  return n ? std::sqrt(s / static_cast<double>(n)) : 0.0;
}

// linear resampling of (s, v) onto 0, step, ... <= s.back()
std::vector<double> Resample(const std::vector<double>& s, const std::vector<double>& v, double step, std::size_t n) {
  std::vector<double> out(n);
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double q = s.front() + static_cast<double>(i) * step;
    while (j + 2 < s.size() && s[j + 1] < q) ++j;
    const double t = std::clamp((q - s[j]) / (s[j + 1] - s[j]), 0.0, 1.0);
    out[i] = v[j] + t * (v[j + 1] - v[j]);
  }
  return out;
}

}  // namespace

IrregularitiesCommand::IrregularitiesCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "irregularities",
      "track irregularities: spectra (FRA, ERRI, points, expression), deterministic shapes, check, .way");
  app_->require_subcommand(0, 1);
  app_->footer(
      "Examples:\n"
      "  flange irregularities --spectrum erri-high --length 5000 --step 0.1 --seed 7 -o irr.h5\n"
      "  flange irregularities --spectrum fra-4 --method fft --lmin 2 --lmax 150 -o fra4.h5\n"
      "  flange irregularities --deterministic hump:L=20,H=0.015,x0=50,dx=5,n=2 --length 300 -o hump.h5\n"
      "  flange irregularities check irr.h5\n"
      "  flange irregularities export irr.h5 --way erri_high\n"
      "  flange irregularities import --way zl.way zr.way yl.way yr.way -o irr.h5");
  app_->add_option("--spectrum", spectrum_,
                   "fra-1..fra-6, erri-low, erri-high, points:FILE.csv (omega,psd or n,psd) or expr:EXPRESSION in w");
  app_->add_option("--difference", difference_,
                   "user spectra: spectrum of the half-differences (points: or expr:); default none");
  app_->add_flag("--cycles", cycles_, "expr: spectra take w in cycles/m and give m^2/(cycles/m) (default rad/m)");
  app_->add_option("--deterministic", deterministic_,
                   "hump|abs-sin|lateral|slump:L=,H=,x0=,dx=,n= (m); repeatable, added to any spectrum");
  app_->add_option("--length", length_, "length (m)")->capture_default_str()->check(Within(0.001, 1000000.0));
  app_->add_option("--step", step_, "step (m)")->capture_default_str()->check(Within(0.001, 10.0));
  app_->add_option("--seed", seed_, "random seed (same seed, same file)")->capture_default_str();
  app_->add_option("--method", method_, "rice (harmonic sum) or fft")->capture_default_str();
  app_->add_option("--harmonics", harmonics_, "Rice-Pearson: number of harmonics")
      ->capture_default_str()
      ->check(Within(1.0, 1000000.0));
  app_->add_option("--lmin", lmin_, "shortest wavelength (m)")->capture_default_str()->check(Within(0.001, 100000.0));
  app_->add_option("--lmax", lmax_, "longest wavelength (m)")->capture_default_str()->check(Within(0.001, 100000.0));
  app_->add_option("--scale-vertical", scale_vertical_, "factor on the vertical channels")
      ->capture_default_str()
      ->check(Within(0.0, 100.0));
  app_->add_option("--scale-lateral", scale_lateral_, "factor on the lateral channels")
      ->capture_default_str()
      ->check(Within(0.0, 100.0));
  app_->add_option("--ramp-zero", ramp_zero_, "zero irregularity over the first metres (§1.2.1.5)")
      ->capture_default_str()
      ->check(Within(0.0, 1000000.0));
  app_->add_option("--ramp-length", ramp_length_, "then ramp from 0 to 1 over this length (m)")
      ->capture_default_str()
      ->check(Within(0.0, 1000000.0));
  app_->add_option("-o,--output,--out", out_, "output HDF5 file");
  app_->add_flag("--json", json_, "print the summary as JSON");

  check_ = app_->add_subcommand("check", "Welch PSD of a realisation against its target spectrum, per octave band");
  check_->add_option("file", input_, "irregularity HDF5 file")->required()->check(CLI::ExistingFile);
  check_->add_option("--tolerance-db", tolerance_db_, "allowed band deviation (dB)")
      ->capture_default_str()
      ->check(Within(0.001, 100.0));
  check_->add_flag("--json", json_, "print the bands as JSON");

  import_ = app_->add_subcommand("import", "legacy .way files or two-column text (m, mm) into an irregularity file");
  import_->add_option("--way", way_, "four .way files: vertical left, vertical right, lateral left, lateral right")
      ->expected(4);
  import_->add_option("--text", text_, "four two-column text files in the same order")->expected(4);
  import_->add_option("--step", step_, "step for text input (m)")->capture_default_str()->check(Within(0.001, 10.0));
  import_->add_option("-o,--output,--out", out_, "output HDF5 file")->required();
  import_->add_flag("--json", json_, "print the summary as JSON");

  export_ = app_->add_subcommand("export", "an irregularity file to .way files (+ .tig group) or two-column text");
  export_->add_option("file", input_, "irregularity HDF5 file")->required()->check(CLI::ExistingFile);
  export_->add_option("--way", way_prefix_, "write PREFIX_Z_Left.way, _Z_Right, _Y_Left, _Y_Right and PREFIX.tig");
  export_->add_option("--text", text_prefix_, "write PREFIX_Z_Left.txt ... (m, mm)");
  export_->add_flag("--json", json_, "print the files written as JSON");
}

int IrregularitiesCommand::Run() {
  if (check_->parsed()) return Check();
  if (import_->parsed()) return Import();
  if (export_->parsed()) return Export();
  return Generate();
}

int IrregularitiesCommand::Generate() {
  if (out_.empty()) throw std::invalid_argument("give the output file with -o");
  if (spectrum_.empty() && deterministic_.empty())
    throw std::invalid_argument("nothing to make: give --spectrum and/or --deterministic");
  if (seed_ >= (std::uint64_t{1} << 53)) throw std::invalid_argument("--seed must be below 2^53");
  tracks::IrregularityChannels c;
  IrregularityFileData meta;
  std::unique_ptr<tracks::Spectrum> spectrum;
  tracks::SynthesisOptions o;
  if (!spectrum_.empty()) {
    spectrum = tracks::MakeSpectrum(spectrum_, difference_, !cycles_);
    o.length = length_;
    o.step = step_;
    o.lmin = lmin_;
    o.lmax = lmax_;
    o.harmonics = harmonics_;
    o.seed = seed_;
    o.method = tracks::ParseSynthesisMethod(method_);
    c = tracks::Combine(tracks::Synthesise(*spectrum, o), scale_vertical_, scale_lateral_);
    tracks::ApplyStartRamp(c, {ramp_zero_, ramp_length_});
  } else {
    c = tracks::ZeroChannels(length_, step_);
  }
  std::string det;
  for (const std::string& d : deterministic_) {
    const tracks::Deterministic x = tracks::ParseDeterministic(d);
    tracks::AddDeterministic(c, x);
    det += (det.empty() ? "" : "; ") + x.Describe();
  }
  IrregularityFileData f = tracks::ToIrregularityFile(c);
  f.text["created_by"] = std::string("flange ") + FLANGE_VERSION + " irregularities";
  f.numbers["step_m"] = step_;
  f.numbers["length_m"] = c.s.back();
  if (spectrum) {
    f.text["spectrum"] = spectrum->Spec();
    f.text["spectrum_formula"] = spectrum->Describe();
    if (!difference_.empty()) f.text["difference"] = difference_;
    f.text["method"] = tracks::SynthesisMethodName(o.method);
    f.numbers["seed"] = static_cast<double>(seed_);
    f.numbers["harmonics"] = harmonics_;
    f.numbers["lmin_m"] = lmin_;
    f.numbers["lmax_m"] = lmax_;
    f.numbers["scale_vertical"] = scale_vertical_;
    f.numbers["scale_lateral"] = scale_lateral_;
    f.numbers["ramp_zero_m"] = ramp_zero_;
    f.numbers["ramp_length_m"] = ramp_length_;
    f.numbers["circular"] = cycles_ ? 0.0 : 1.0;
    if (spectrum_.rfind("fra-", 0) == 0) {
      f.numbers["fra_k"] = 0.25;
      f.text["class"] = spectrum_.substr(4);
    } else if (spectrum_.rfind("erri-", 0) == 0) {
      f.text["class"] = spectrum_.substr(5);
    }
    // tabulated user spectra travel with the file so that it can be checked alone
    if (spectrum_.rfind("points:", 0) == 0) {
      const double wmin = kTwoPi / lmax_, wmax = kTwoPi / lmin_;
      for (int k = 0; k <= 200; ++k) {
        const double w = wmin * std::pow(wmax / wmin, k / 200.0);
        f.spectrum_omega.push_back(w);
        f.spectrum_psd_sum.push_back(spectrum->Psd(tracks::kVerticalHalfSum, w));
        if (!difference_.empty())
          f.spectrum_psd_difference.push_back(spectrum->Psd(tracks::kVerticalHalfDifference, w));
      }
    }
  }
  if (!det.empty()) f.text["deterministic"] = det;
  WriteIrregularityFile(out_, f);
  if (json_) {
    nlohmann::json j;
    j["length_m"] = c.s.back();
    j["samples"] = c.s.size();
    j["rms_m"] = {{"vertical_left", Rms(c.vertical_left)},
                  {"vertical_right", Rms(c.vertical_right)},
                  {"lateral_left", Rms(c.lateral_left)},
                  {"lateral_right", Rms(c.lateral_right)}};
    if (spectrum) j["spectrum"] = spectrum->Spec();
    PrintJson(j);
    return kExitOk;
  }
  std::cout << (spectrum ? spectrum->Spec() + " (" + method_ + ", seed " + std::to_string(seed_) + ")"
                         : std::string("deterministic"))
            << ": " << Fmt(c.s.back(), 1) << " m, " << c.s.size() << " samples every " << Fmt(step_, 3) << " m\n";
  if (spectrum) {
    std::cout << "  band " << Fmt(lmin_, 2) << " to " << Fmt(lmax_, 1) << " m";
    if (o.method == tracks::SynthesisMethod::kRice) std::cout << ", " << harmonics_ << " harmonics";
    std::cout << "\n";
  }
  std::cout << "  rms vertical left/right " << Fmt(Rms(c.vertical_left) * 1e3, 2) << " / "
            << Fmt(Rms(c.vertical_right) * 1e3, 2) << " mm, lateral left/right " << Fmt(Rms(c.lateral_left) * 1e3, 2)
            << " / " << Fmt(Rms(c.lateral_right) * 1e3, 2) << " mm\n";
  if (!det.empty()) std::cout << "  deterministic: " << det << "\n";
  std::cout << "  -> " << out_ << "\n";
  return kExitOk;
}

int IrregularitiesCommand::Check() {
  const IrregularityFileData d = ReadIrregularityFile(input_);
  const tracks::RealisationSpectra r = tracks::EstimateSpectra(d, input_);
  if (json_) {
    bool ok = true;
    nlohmann::json j;
    j["file"] = input_;
    j["spectrum"] = r.spectrum;
    j["deterministic"] = r.deterministic;
    j["tolerance_db"] = tolerance_db_;
    j["components"] = nlohmann::json::array();
    for (const tracks::ComponentSpectra& c : r.components) {
      nlohmann::json comp{{"component", tracks::ComponentName(c.component)}, {"rms_m", Rms(c.signal)}};
      comp["bands"] = nlohmann::json::array();
      if (c.has_target)
        for (double lo = 2.0 * r.omega_min; lo * 2.0 <= r.omega_max / 2.0 * (1 + 1e-9); lo *= 2.0) {
          const double db = 10.0 * std::log10(tracks::BandIntegral(c.estimate, lo, 2.0 * lo) /
                                              tracks::BandVariance(*r.target, c.component, lo, 2.0 * lo));
          ok = ok && std::abs(db) <= tolerance_db_;
          comp["bands"].push_back(
              {{"wavelength_from_m", kTwoPi / (2.0 * lo)}, {"wavelength_to_m", kTwoPi / lo}, {"deviation_db", db}});
        }
      j["components"].push_back(comp);
    }
    j["within_tolerance"] = ok;
    PrintJson(j);
    return ok ? kExitOk : 1;
  }
  if (r.deterministic)
    std::cout << "note: the file also holds deterministic irregularities; they add to the estimate\n";
  bool ok = true;
  std::cout << input_ << ": " << r.spectrum << ", Welch (Hann, " << r.segment
            << " samples, 50% overlap) against the target, octave bands\n";
  for (const tracks::ComponentSpectra& c : r.components) {
    if (!c.has_target) {
      std::cout << "  " << tracks::ComponentName(c.component) << ": target 0, rms " << Fmt(Rms(c.signal) * 1e3, 3)
                << " mm\n";
      continue;
    }
    std::cout << "  " << tracks::ComponentName(c.component) << ":";
    // octave bands inside the band, one octave in from each end (window leakage)
    for (double lo = 2.0 * r.omega_min; lo * 2.0 <= r.omega_max / 2.0 * (1 + 1e-9); lo *= 2.0) {
      const double target = tracks::BandVariance(*r.target, c.component, lo, 2.0 * lo);
      const double got = tracks::BandIntegral(c.estimate, lo, 2.0 * lo);
      const double db = 10.0 * std::log10(got / target);
      const bool pass = std::abs(db) <= tolerance_db_;
      ok = ok && pass;
      std::cout << " [" << Fmt(kTwoPi / (2.0 * lo), 1) << "-" << Fmt(kTwoPi / lo, 1) << " m " << (db >= 0 ? "+" : "")
                << Fmt(db, 2) << " dB" << (pass ? "" : " !") << "]";
    }
    std::cout << "\n";
  }
  std::cout << (ok ? "within" : "OUTSIDE") << " +-" << Fmt(tolerance_db_, 1) << " dB in every band\n";
  return ok ? kExitOk : 1;
}

int IrregularitiesCommand::Import() {
  if (way_.empty() == text_.empty()) throw std::invalid_argument("give either --way or --text with four files");
  IrregularityFileData f;
  std::vector<std::vector<double>> ch(4);
  if (!way_.empty()) {
    for (int k = 0; k < 4; ++k) ch[static_cast<std::size_t>(k)] = ReadWayFile(way_[static_cast<std::size_t>(k)]);
    // the four channels of one track, sample by sample: the same length
    const std::size_t n = ch[0].size();
    for (std::size_t k = 1; k < 4; ++k)
      if (ch[k].size() != n)
        throw InputError(way_[k], "",
                         std::to_string(ch[k].size()) + " values, but " + way_[0] + " holds " + std::to_string(n) +
                             " (the four .way files of a track are sampled alike, every " + Fmt(kWayStep, 1) + " m)");
    for (std::size_t i = 0; i < n; ++i) f.s.push_back(static_cast<double>(i) * kWayStep);
    f.numbers["step_m"] = kWayStep;
    f.text["source"] = ".way: " + way_[0] + ", " + way_[1] + ", " + way_[2] + ", " + way_[3];
  } else {
    std::vector<std::vector<double>> ss(4);
    double end = 1e300, begin = -1e300;
    for (int k = 0; k < 4; ++k) {
      ReadTwoColumnText(text_[static_cast<std::size_t>(k)], &ss[static_cast<std::size_t>(k)],
                        &ch[static_cast<std::size_t>(k)]);
      end = std::min(end, ss[static_cast<std::size_t>(k)].back());
      begin = std::max(begin, ss[static_cast<std::size_t>(k)].front());
    }
    if (!(step_ > 0.0) || end - begin < step_) throw std::invalid_argument("text files overlap by less than one step");
    const std::size_t n = static_cast<std::size_t>(std::floor((end - begin) / step_ + 1e-9)) + 1;
    for (int k = 0; k < 4; ++k)
      ch[static_cast<std::size_t>(k)] =
          Resample(ss[static_cast<std::size_t>(k)], ch[static_cast<std::size_t>(k)], step_, n);
    for (std::size_t i = 0; i < n; ++i) f.s.push_back(begin + static_cast<double>(i) * step_);
    f.numbers["step_m"] = step_;
    f.text["source"] = "text: " + text_[0] + ", " + text_[1] + ", " + text_[2] + ", " + text_[3];
  }
  f.vertical_left = ch[0];
  f.vertical_right = ch[1];
  f.lateral_left = ch[2];
  f.lateral_right = ch[3];
  f.numbers["length_m"] = f.s.back() - f.s.front();
  f.text["created_by"] = std::string("flange ") + FLANGE_VERSION + " irregularities import";
  WriteIrregularityFile(out_, f);
  if (json_) {
    PrintJson({{"samples", f.s.size()}, {"length_m", f.numbers["length_m"]}, {"output", out_}});
    return kExitOk;
  }
  std::cout << "imported " << f.s.size() << " samples (" << Fmt(f.numbers["length_m"], 1) << " m) -> " << out_ << "\n";
  return kExitOk;
}

int IrregularitiesCommand::Export() {
  if (way_prefix_.empty() && text_prefix_.empty())
    throw std::invalid_argument("give --way PREFIX and/or --text PREFIX");
  const IrregularityFileData d = ReadIrregularityFile(input_);
  const std::vector<double>* ch[4] = {&d.vertical_left, &d.vertical_right, &d.lateral_left, &d.lateral_right};
  const char* names[4] = {"_Z_Left", "_Z_Right", "_Y_Left", "_Y_Right"};
  nlohmann::json written = nlohmann::json::array();
  if (!way_prefix_.empty()) {
    // .way holds 0.1 m steps; resample when the file has another step
    const std::size_t n = static_cast<std::size_t>(std::floor((d.s.back() - d.s.front()) / kWayStep + 1e-9)) + 1;
    std::string tig;
    for (int k = 0; k < 4; ++k) {
      const std::string path = way_prefix_ + names[k] + ".way";
      WriteWayFile(path, Resample(d.s, *ch[k], kWayStep, n));
      tig += std::filesystem::path(path).filename().string() + "\n";
      written.push_back(path);
    }
    WriteTextAtomically(way_prefix_ + ".tig", tig);
    written.push_back(way_prefix_ + ".tig");
    if (!json_) std::cout << "4 .way files of " << n << " values and " << way_prefix_ << ".tig\n";
  }
  if (!text_prefix_.empty()) {
    for (int k = 0; k < 4; ++k) {
      WriteTwoColumnText(text_prefix_ + names[k] + ".txt", d.s, *ch[k]);
      written.push_back(text_prefix_ + names[k] + ".txt");
    }
    if (!json_) std::cout << "4 text files " << text_prefix_ << "_Z_Left.txt ...\n";
  }
  if (json_) PrintJson({{"written", written}});
  return kExitOk;
}

}  // namespace flange::cli
