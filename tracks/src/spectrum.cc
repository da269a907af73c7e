#include "flange/tracks/spectrum.h"
#include "flange/formats/text_fields.h"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flange/formats/csv_table.h"
#include "flange/formats/error.h"

namespace flange::tracks {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

class Fra : public Spectrum {
 public:
  explicit Fra(int cls) : cls_(cls) {
    // Hamid et al. (FRA), classes 1 (worst) to 6: A_v, A_a (cm^2 rad/m), W_s, W_c (rad/m)
    static const double kTable[6][4] = {{1.2107, 3.3634, 0.6046, 0.8245}, {1.0181, 1.2107, 0.9308, 0.8245},
                                        {0.6816, 0.4128, 0.8520, 0.8245}, {0.5376, 0.3027, 1.1312, 0.8245},
                                        {0.2095, 0.0762, 0.8209, 0.8245}, {0.0339, 0.0339, 0.4380, 0.8245}};
    av_ = kTable[cls - 1][0] * 1e-4;  // cm^2 -> m^2
    aa_ = kTable[cls - 1][1] * 1e-4;
    ws_ = kTable[cls - 1][2];
    wc_ = kTable[cls - 1][3];
  }
  static constexpr double kK = 0.25;
  double Psd(Component c, double w) const override {
    const double w2 = w * w, wc2 = wc_ * wc_, ws2 = ws_ * ws_;
    switch (c) {
      case kVerticalHalfSum:
        return kK * av_ * wc2 / (w2 * (w2 + wc2));
      case kLateralHalfSum:
        return kK * aa_ * wc2 / (w2 * (w2 + wc2));
      case kVerticalHalfDifference:
      case kLateralHalfDifference:
        return 4.0 * kK * av_ * wc2 / ((w2 + wc2) * (w2 + ws2));
      default:
        return 0.0;
    }
  }
  std::string Describe() const override {
    return "FRA class " + std::to_string(cls_) +
           " (Hamid et al., FRA 1983), k = 0.25, W in rad/m, S in m^2/(rad/m): "
           "vertical half-sum k*Av*Wc^2/(W^2*(W^2+Wc^2)); lateral half-sum k*Aa*Wc^2/(W^2*(W^2+Wc^2)); "
           "vertical and lateral half-difference 4*k*Av*Wc^2/((W^2+Wc^2)*(W^2+Ws^2)); Av = " +
           FormatNumber(av_) + " m^2 rad/m, Aa = " + FormatNumber(aa_) + " m^2 rad/m, Ws = " + FormatNumber(ws_) +
           " rad/m, Wc = " + FormatNumber(wc_) + " rad/m";
  }
  std::string Spec() const override { return "fra-" + std::to_string(cls_); }

 private:
  int cls_;
  double av_, aa_, ws_, wc_;
};

class Erri : public Spectrum {
 public:
  explicit Erri(bool high) : high_(high), av_(high ? 1.080e-6 : 4.032e-7), aa_(high ? 6.125e-7 : 2.119e-7) {}
  static constexpr double kWc = 0.8246, kWr = 0.0206, kWs = 0.4380;
  double Psd(Component c, double w) const override {
    const double w2 = w * w;
    const double base = kWc * kWc / ((w2 + kWr * kWr) * (w2 + kWc * kWc));
    switch (c) {
      case kVerticalHalfSum:
        return av_ * base;
      case kLateralHalfSum:
        return aa_ * base;
      case kVerticalHalfDifference:
        return w2 / (w2 + kWs * kWs) * av_ * base;
      default:
        return 0.0;
    }
  }
  std::string Describe() const override {
    return std::string("ERRI B176 ") + (high_ ? "high" : "low") +
           " level, W in rad/m, S in m^2/(rad/m): vertical half-sum Av*Wc^2/((W^2+Wr^2)*(W^2+Wc^2)); lateral "
           "half-sum Aa*Wc^2/((W^2+Wr^2)*(W^2+Wc^2)); vertical half-difference W^2/(W^2+Ws^2) times the vertical "
           "half-sum (cross-level angle PSD times b^2); lateral half-difference 0; Av = " +
           FormatNumber(av_) + " m rad, Aa = " + FormatNumber(aa_) +
           " m rad, Wc = 0.8246, Wr = 0.0206, Ws = 0.438 rad/m";
  }
  std::string Spec() const override { return high_ ? "erri-high" : "erri-low"; }

 private:
  bool high_;
  double av_, aa_;
};

// one user-defined PSD: table or expression
class UserPsd {
 public:
  virtual ~UserPsd() = default;
  virtual double At(double omega) const = 0;
  virtual std::string Describe() const = 0;
};

class TablePsd : public UserPsd {
 public:
  explicit TablePsd(PsdTable t) : t_(std::move(t)) {}
  double At(double w) const override {
    const auto& x = t_.omega;
    if (w < x.front() * (1 - 1e-12) || w > x.back() * (1 + 1e-12))
      throw std::invalid_argument("spectrum table covers " + FormatNumber(x.front()) + " to " + FormatNumber(x.back()) +
                                  " rad/m, asked at " + FormatNumber(w) + " rad/m (narrow Lmin/Lmax)");
    std::size_t i = 0;
    while (i + 2 < x.size() && w > x[i + 1]) ++i;
    const double t = (std::log(w) - std::log(x[i])) / (std::log(x[i + 1]) - std::log(x[i]));
    return std::exp(std::log(t_.psd[i]) + t * (std::log(t_.psd[i + 1]) - std::log(t_.psd[i])));
  }
  std::string Describe() const override {
    return "table of " + std::to_string(t_.omega.size()) + " points, log-log interpolation, omega " +
           FormatNumber(t_.omega.front()) + " to " + FormatNumber(t_.omega.back()) + " rad/m, S in m^2/(rad/m)";
  }
  const PsdTable& table() const { return t_; }

 private:
  PsdTable t_;
};

class ExprPsd : public UserPsd {
 public:
  ExprPsd(const std::string& expr, bool circular) : expr_(expr), circular_(circular) {
    try {
      parser_.DefineVar("w", &w_);
      parser_.SetExpr(expr);
      w_ = 1.0;
      parser_.Eval();
    } catch (const mu::Parser::exception_type& e) {
      throw std::invalid_argument("spectrum expression '" + expr + "': " + e.GetMsg());
    }
  }
  double At(double omega) const override {
    // the expression is in w = omega (rad/m) or n = omega / 2 pi (cycles/m,
    // with S_omega = S_n / 2 pi)
    w_ = circular_ ? omega : omega / kTwoPi;
    double v;
    try {
      v = parser_.Eval();
    } catch (const mu::Parser::exception_type& e) {
      throw std::invalid_argument("spectrum expression '" + expr_ + "': " + e.GetMsg());
    }
    if (!circular_) v /= kTwoPi;
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument("spectrum expression '" + expr_ + "' gives " + FormatNumber(v) +
                                  " at w = " + FormatNumber(w_));
    return v;
  }
  std::string Describe() const override {
    return "expression S(w) = " + expr_ +
           (circular_ ? " with w in rad/m, S in m^2/(rad/m)" : " with w in cycles/m, S in m^2/(cycles/m)");
  }

 private:
  std::string expr_;
  bool circular_;
  mutable double w_ = 0.0;
  mutable mu::Parser parser_;
};

std::unique_ptr<UserPsd> MakeUser(const std::string& spec, bool circular) {
  // tables say their own abscissa (omega or n column); `circular` is for expressions
  if (spec.rfind("points:", 0) == 0) return std::make_unique<TablePsd>(ReadPsdTable(spec.substr(7)));
  if (spec.rfind("expr:", 0) == 0) return std::make_unique<ExprPsd>(spec.substr(5), circular);
  throw std::invalid_argument("unknown spectrum '" + spec +
                              "' (expected fra-1..fra-6, erri-low, erri-high, points:FILE or expr:EXPRESSION)");
}

class User : public Spectrum {
 public:
  User(std::string spec, std::unique_ptr<UserPsd> sum, std::unique_ptr<UserPsd> diff)
      : spec_(std::move(spec)), sum_(std::move(sum)), diff_(std::move(diff)) {}
  double Psd(Component c, double w) const override {
    if (c == kVerticalHalfSum || c == kLateralHalfSum) return sum_->At(w);
    return diff_ ? diff_->At(w) : 0.0;
  }
  std::string Describe() const override {
    return "user spectrum for the vertical and lateral half-sums: " + sum_->Describe() +
           (diff_ ? "; half-differences: " + diff_->Describe() : "; half-differences 0 (left = right)");
  }
  std::string Spec() const override { return spec_; }

 private:
  std::string spec_;
  std::unique_ptr<UserPsd> sum_, diff_;
};

}  // namespace

const char* ComponentName(Component c) {
  switch (c) {
    case kVerticalHalfSum:
      return "vertical half-sum";
    case kLateralHalfSum:
      return "lateral half-sum";
    case kVerticalHalfDifference:
      return "vertical half-difference";
    case kLateralHalfDifference:
      return "lateral half-difference";
    default:
      return "?";
  }
}

PsdTable ReadPsdTable(const std::string& file) {
  const CsvTable t = ReadCsvTable(file);
  PsdTable out;
  const bool circular = std::find(t.names.begin(), t.names.end(), "omega") != t.names.end();
  const std::vector<double>& x = t.Column(circular ? "omega" : "n", file);
  const std::vector<double>& s = t.Column("psd", file);
  // wavelengths from 1 mm to 6000 km; a PSD up to 1e3 m²/(rad/m), a
  // thousand times FRA class 1's at a 1 km wavelength
  constexpr double kMinOmega = 1e-6, kMaxOmega = 6.3e3, kMaxPsd = 1e3;
  const double max_x = circular ? kMaxOmega : kMaxOmega / kTwoPi, min_x = circular ? kMinOmega : kMinOmega / kTwoPi;
  const double max_s = circular ? kMaxPsd : kMaxPsd * kTwoPi;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::string row = "row " + std::to_string(i + 1);
    if (!(x[i] >= min_x && x[i] <= max_x)) {
      throw InputError(file, row,
                       std::string(circular ? "omega " : "n ") + FormatNumber(x[i]) + " is not within " +
                           FormatNumber(min_x) + " .. " + FormatNumber(max_x) + (circular ? " rad/m" : " 1/m"));
    }
    if (!(s[i] > 0.0 && s[i] <= max_s)) {
      throw InputError(file, row,
                       "psd " + FormatNumber(s[i]) + " is not a positive number up to " + FormatNumber(max_s) +
                           (circular ? " m^2/(rad/m)" : " m^2/(1/m)"));
    }
    if (i > 0 && !(x[i] > x[i - 1]))
      throw InputError(file, "row " + std::to_string(i + 1), "frequencies must increase");
    out.omega.push_back(circular ? x[i] : x[i] * kTwoPi);
    out.psd.push_back(circular ? s[i] : s[i] / kTwoPi);
  }
  if (out.omega.size() < 2) throw InputError(file, "", "need at least 2 (frequency, psd) rows");
  return out;
}

std::unique_ptr<Spectrum> MakeSpectrum(const std::string& spec, const std::string& difference, bool circular) {
  if (spec.rfind("fra-", 0) == 0 && spec.size() == 5 && spec[4] >= '1' && spec[4] <= '6') {
    if (!difference.empty()) throw std::invalid_argument("a half-difference spectrum goes with user spectra only");
    return std::make_unique<Fra>(spec[4] - '0');
  }
  if (spec == "erri-low" || spec == "erri-high") {
    if (!difference.empty()) throw std::invalid_argument("a half-difference spectrum goes with user spectra only");
    return std::make_unique<Erri>(spec == "erri-high");
  }
  auto sum = MakeUser(spec, circular);
  auto diff = difference.empty() ? nullptr : MakeUser(difference, circular);
  return std::make_unique<User>(spec, std::move(sum), std::move(diff));
}

std::unique_ptr<Spectrum> MakeTableSpectrum(const std::string& spec, PsdTable sum, PsdTable difference) {
  auto s = std::make_unique<TablePsd>(std::move(sum));
  std::unique_ptr<UserPsd> d;
  if (!difference.omega.empty()) d = std::make_unique<TablePsd>(std::move(difference));
  return std::make_unique<User>(spec, std::move(s), std::move(d));
}

double BandVariance(const Spectrum& s, Component c, double lo, double hi) {
  // integral of S(w) dw = integral of S(e^u) e^u du, composite Simpson in u
  const int n = 4000;
  const double a = std::log(lo), b = std::log(hi), h = (b - a) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double u = a + i * h, w = std::exp(u);
    const double f = s.Psd(c, w) * w;
    sum += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return sum * h / 3.0;
}

}  // namespace flange::tracks
