#include "flange/tracks/realisation_spectra.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"

namespace flange::tracks {

RealisationSpectra EstimateSpectra(const IrregularityFileData& d, const std::string& file) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  RealisationSpectra out;
  const auto it = d.text.find("spectrum");
  if (it == d.text.end()) throw InputError(file, "", "no 'spectrum' attribute: the file was not made from a spectrum");
  out.spectrum = it->second;
  auto num = [&](const char* k) {
    const auto n = d.numbers.find(k);
    if (n == d.numbers.end()) throw InputError(file, "", std::string("missing attribute '") + k + "'");
    return n->second;
  };
  if (!d.spectrum_omega.empty())
    out.target = MakeTableSpectrum(
        it->second, {d.spectrum_omega, d.spectrum_psd_sum},
        {d.spectrum_psd_difference.empty() ? std::vector<double>{} : d.spectrum_omega, d.spectrum_psd_difference});
  else {
    const auto diff = d.text.find("difference");
    out.target = MakeSpectrum(it->second, diff == d.text.end() ? "" : diff->second, num("circular") > 0.5);
  }
  const double step = d.s[1] - d.s[0];
  out.omega_min = kTwoPi / num("lmax_m");
  out.omega_max = kTwoPi / num("lmin_m");
  out.deterministic = d.text.count("deterministic") > 0;
  const double sv = num("scale_vertical"), sl = num("scale_lateral");
  const std::size_t from = static_cast<std::size_t>(std::ceil((num("ramp_zero_m") + num("ramp_length_m")) / step));
  // segments long enough to resolve the longest wavelength four times over
  const double lmax = num("lmax_m"), lmin = num("lmin_m");
  if (!(lmin > 0.0 && lmax > lmin && std::isfinite(lmax)))
    throw InputError(file, "attribute lmax_m",
                     "expected 0 < lmin_m < lmax_m, got " + FormatNumber(lmin) + " and " + FormatNumber(lmax) + " m");
  const std::size_t n = d.s.size() - std::min(from, d.s.size());
  // (no longer than the record: an Lmax of 1e300 m doubled the segment
  // until it wrapped to 0 and never ended)
  out.segment = 16;
  while (static_cast<double>(out.segment) * step < 4.0 * lmax && out.segment <= n) out.segment <<= 1;
  if (out.segment > n / 3)
    throw InputError(file, "",
                     "record too short for a Welch estimate down to Lmax (need about 12 Lmax after the ramp)");
  for (int ci = 0; ci < kComponentCount; ++ci) {
    ComponentSpectra c;
    c.component = static_cast<Component>(ci);
    const bool vertical = c.component == kVerticalHalfSum || c.component == kVerticalHalfDifference;
    const bool sum = c.component == kVerticalHalfSum || c.component == kLateralHalfSum;
    const std::vector<double>& l = vertical ? d.vertical_left : d.lateral_left;
    const std::vector<double>& r = vertical ? d.vertical_right : d.lateral_right;
    const double scale = vertical ? sv : sl;
    for (std::size_t i = from; i < d.s.size(); ++i)
      c.signal.push_back((sum ? l[i] + r[i] : l[i] - r[i]) / (2.0 * scale));
    c.has_target = BandVariance(*out.target, c.component, out.omega_min, out.omega_max) > 0.0;
    if (c.has_target) {
      c.estimate = Welch(c.signal, step, out.segment);
      for (double w : c.estimate.omega) c.target.push_back(out.target->Psd(c.component, w));
    }
    out.components.push_back(std::move(c));
  }
  return out;
}

}  // namespace flange::tracks
