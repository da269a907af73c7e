#include "flange/tracks/synthesis.h"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <stdexcept>

namespace flange::tracks {
namespace {

constexpr double kPi = std::numbers::pi;

// uniform in [-pi, pi) from 53 random bits (independent of the library's
// distribution implementations)
double Phase(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) * 0x1.0p-53) * 2.0 * kPi - kPi; }

std::size_t FftSize(std::size_t n) {
  std::size_t m = 1;
  while (m < n) m <<= 1;
  return m;
}

}  // namespace

SynthesisMethod ParseSynthesisMethod(const std::string& name) {
  if (name == "rice") return SynthesisMethod::kRice;
  if (name == "fft") return SynthesisMethod::kFft;
  throw std::invalid_argument("unknown synthesis method '" + name + "' (expected rice or fft)");
}

const char* SynthesisMethodName(SynthesisMethod m) { return m == SynthesisMethod::kRice ? "rice" : "fft"; }

bool SynthesisOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(step > 0.0 && step <= 10.0)) return fail("step must be in (0, 10] m");
  if (!(length >= 2.0 * step && length <= 1e6)) return fail("length must be between 2 steps and 1000 km");
  if (!(lmin > 0.0 && lmax > 0.0)) return fail("Lmin and Lmax must be positive");
  if (!(lmin < lmax)) return fail("Lmin must be smaller than Lmax");
  if (lmin < 2.0 * step) return fail("Lmin must be at least two steps (Nyquist): " + std::to_string(2.0 * step) + " m");
  if (harmonics < 1 || harmonics > 1000000) return fail("number of harmonics must be 1 to 1000000");
  return true;
}

Realisation Synthesise(const Spectrum& spectrum, const SynthesisOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument(why);
  Realisation r;
  const std::size_t n = static_cast<std::size_t>(std::floor(o.length / o.step + 1e-9)) + 1;
  r.s.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.s[i] = static_cast<double>(i) * o.step;
  const double wmin = 2.0 * kPi / o.lmax, wmax = 2.0 * kPi / o.lmin;
  std::mt19937_64 rng(o.seed);
  for (int c = 0; c < kComponentCount; ++c) {
    std::vector<double>& x = r.value[static_cast<std::size_t>(c)];
    x.assign(n, 0.0);
    const Component comp = static_cast<Component>(c);
    if (o.method == SynthesisMethod::kRice) {
      const double dw = (wmax - wmin) / o.harmonics;
      // cos(w s_i + phi) by complex rotation, one multiply per sample; four
      // harmonics at a time so that the rotations run side by side
      constexpr int kBlock = 4;
      for (int m0 = 0; m0 < o.harmonics; m0 += kBlock) {
        std::complex<double> z[kBlock], rot[kBlock];
        for (int b = 0; b < kBlock; ++b) {
          const int m = m0 + b;
          z[b] = 0.0;
          rot[b] = 1.0;
          if (m >= o.harmonics) continue;
          const double w = wmin + (m + 0.5) * dw;
          const double a = std::sqrt(2.0 * spectrum.Psd(comp, w) * dw);
          z[b] = std::polar(a, Phase(rng));
          rot[b] = std::polar(1.0, w * o.step);
        }
        for (std::size_t i = 0; i < n; ++i) {
          x[i] += (z[0].real() + z[1].real()) + (z[2].real() + z[3].real());
          for (int b = 0; b < kBlock; ++b) z[b] *= rot[b];
        }
      }
    } else {
      const std::size_t nfft = FftSize(n);
      const double dw = 2.0 * kPi / (static_cast<double>(nfft) * o.step);
      std::vector<std::complex<double>> spec(nfft / 2 + 1, 0.0);
      for (std::size_t k = 1; k < nfft / 2; ++k) {
        const double w = static_cast<double>(k) * dw;
        const double phi = Phase(rng);
        if (w < wmin || w > wmax) continue;
        spec[k] = std::polar(0.5 * std::sqrt(2.0 * spectrum.Psd(comp, w) * dw), phi);
      }
      std::vector<double> out(nfft);
      fftw_plan plan = fftw_plan_dft_c2r_1d(static_cast<int>(nfft), reinterpret_cast<fftw_complex*>(spec.data()),
                                            out.data(), FFTW_ESTIMATE);
      fftw_execute(plan);
      fftw_destroy_plan(plan);
      // c2r computes sum_k X_k e^{2 pi i k j / N} over the full Hermitian
      // spectrum, i.e. sum_k 2 Re(X_k e^{...}) = sum_k a_k cos(...)
      for (std::size_t i = 0; i < n; ++i) x[i] = out[i];
    }
  }
  return r;
}

}  // namespace flange::tracks
