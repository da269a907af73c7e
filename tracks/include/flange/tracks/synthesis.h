// Random track irregularities from a spectrum (§1.4.1.2.1.5).
//
// Rice-Pearson harmonic sum: x(s) = sum_m sqrt(2 S(W_m) dW) cos(W_m s + phi_m),
// M harmonics at the midpoints W_m of [2 pi / Lmax, 2 pi / Lmin], phases
// uniform in [-pi, pi) from a seeded std::mt19937_64 (its output sequence
// is fixed by the C++ standard, so a seed reproduces a file bit for bit).
// FFT: the same sum on the FFT frequency grid W_k = 2 pi k / (N ds) inside
// the band, by one inverse real FFT (FFTW) per component, O(N log N); the
// realisation is periodic over N ds >= the length.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "flange/tracks/spectrum.h"

namespace flange::tracks {

enum class SynthesisMethod { kRice, kFft };
SynthesisMethod ParseSynthesisMethod(const std::string& name);  // rice | fft
const char* SynthesisMethodName(SynthesisMethod m);

struct SynthesisOptions {
  double length = 1000.0;  // m
  double step = 0.1;       // m
  double lmin = 1.0;       // shortest wavelength (m)
  double lmax = 100.0;     // longest wavelength (m)
  int harmonics = 3000;    // Rice-Pearson only
  std::uint64_t seed = 1;
  SynthesisMethod method = SynthesisMethod::kRice;
  bool IsValid(std::string* error) const;
};

struct Realisation {
  std::vector<double> s;                                   // m, from 0 by step
  std::array<std::vector<double>, kComponentCount> value;  // m, per component
};

Realisation Synthesise(const Spectrum& spectrum, const SynthesisOptions& options);

}  // namespace flange::tracks
