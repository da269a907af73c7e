// Track irregularity spectra (§1.4.1.2.1.5): one-sided power spectral
// densities S(Omega) in m^2/(rad/m) of Omega in rad/m, for the four
// components: vertical and lateral half-sum, vertical and lateral
// half-difference of the left and right rails. The variance of a component
// over a band is the integral of S over it.
//
// FRA classes 1-6 (Hamid et al., "Analytical descriptions of track geometry
// variations", FRA, 1983), with A in cm^2 rad/m and the scale factor
// k = 0.25 of the published definition (the manual prints them without k):
//   vertical half-sum      k A_v W_c^2 / (W^2 (W^2 + W_c^2))
//   lateral half-sum       k A_a W_c^2 / (W^2 (W^2 + W_c^2))
//   vertical half-diff.    4 k A_v W_c^2 / ((W^2 + W_c^2)(W^2 + W_s^2))
//   lateral half-diff.     4 k A_v W_c^2 / ((W^2 + W_c^2)(W^2 + W_s^2))
// with W_c, W_s in rad/m (the manual's table heads them as squares; the
// published values are the frequencies themselves).
// ERRI B176 (ORE/ERRI B176, low and high levels), A in m rad:
//   vertical half-sum      A_v W_c^2 / ((W^2 + W_r^2)(W^2 + W_c^2))
//   lateral half-sum       A_a W_c^2 / ((W^2 + W_r^2)(W^2 + W_c^2))
//   vertical half-diff.    W^2 / (W^2 + W_s^2) * vertical half-sum
//                          (the published cross-level angle PSD times b^2)
//   lateral half-diff.     0 (ERRI gives equal lateral irregularities)
// User spectra: a table of points (log-log interpolation) or a muparser
// expression in w, for the half-sums, with optional half-difference spectra.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace flange::tracks {

enum Component : int {
  kVerticalHalfSum = 0,
  kLateralHalfSum,
  kVerticalHalfDifference,
  kLateralHalfDifference,
  kComponentCount
};
const char* ComponentName(Component c);

class Spectrum {
 public:
  virtual ~Spectrum() = default;
  // One-sided PSD in m^2/(rad/m) at omega (rad/m) > 0.
  virtual double Psd(Component c, double omega) const = 0;
  // The exact formula, parameters and units, for the file's metadata.
  virtual std::string Describe() const = 0;
  // The spec it was made from, e.g. "fra-4", "erri-high".
  virtual std::string Spec() const = 0;
};

// Tabulated PSD: omega (rad/m) increasing, psd in m^2/(rad/m), > 0.
struct PsdTable {
  std::vector<double> omega, psd;
};

// Reads a CSV table with columns omega,psd (rad/m; m^2/(rad/m)) or n,psd
// (cycles/m; m^2/(cycles/m), converted). Throws InputError.
PsdTable ReadPsdTable(const std::string& file);

// "fra-1" .. "fra-6", "erri-low", "erri-high", "points:FILE", "expr:EXPR".
// User spectra (points/expr) set the half-sums; `difference` (same forms,
// may be empty) the half-differences. circular: the user spectrum's
// abscissa is rad/m (else cycles/m). Throws std::invalid_argument.
std::unique_ptr<Spectrum> MakeSpectrum(const std::string& spec, const std::string& difference = "",
                                       bool circular = true);
// A tabulated spectrum for both half-sums (and optional half-differences),
// as stored in an irregularity file.
std::unique_ptr<Spectrum> MakeTableSpectrum(const std::string& spec, PsdTable sum, PsdTable difference);

// Integral of S over [omega_min, omega_max] (adaptive Simpson in log omega).
double BandVariance(const Spectrum& s, Component c, double omega_min, double omega_max);

}  // namespace flange::tracks
