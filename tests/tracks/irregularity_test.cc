// Tests for tracks/spectrum, synthesis, irregularity and welch: spectrum
// formulas against their definitions, variance and Welch PSD of the
// realisations against the target, reproducibility, channel combination,
// the start ramp, deterministic shapes, and the .way / text formats.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include "../h5_mutations.h"
#include "flange/formats/error.h"
#include "flange/formats/irregularity_file.h"
#include "flange/tracks/irregularity.h"
#include "flange/tracks/realisation_spectra.h"
#include "flange/tracks/spectrum.h"
#include "flange/tracks/welch.h"

namespace flange::tracks {
namespace {

constexpr double kPi = std::numbers::pi;

std::filesystem::path Temp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("flange_irr_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(Spectrum, FraClass4MatchesItsDefinition) {
  // Hamid et al. class 4: Av 0.5376, Aa 0.3027 cm^2 rad/m, Ws 1.1312, Wc 0.8245 rad/m, k 0.25
  const auto s = MakeSpectrum("fra-4");
  const double av = 0.5376e-4, aa = 0.3027e-4, ws = 1.1312, wc = 0.8245, k = 0.25;
  for (double w : {0.05, 0.3, 1.0, 3.0}) {
    EXPECT_DOUBLE_EQ(s->Psd(kVerticalHalfSum, w), k * av * wc * wc / (w * w * (w * w + wc * wc))) << w;
    EXPECT_DOUBLE_EQ(s->Psd(kLateralHalfSum, w), k * aa * wc * wc / (w * w * (w * w + wc * wc))) << w;
    EXPECT_DOUBLE_EQ(s->Psd(kVerticalHalfDifference, w),
                     4 * k * av * wc * wc / ((w * w + wc * wc) * (w * w + ws * ws)));
    EXPECT_DOUBLE_EQ(s->Psd(kLateralHalfDifference, w), s->Psd(kVerticalHalfDifference, w));
  }
  EXPECT_NE(s->Describe().find("k = 0.25"), std::string::npos);
}

TEST(Spectrum, ErriLevelsMatchTheirDefinition) {
  // ERRI B176: Av 4.032e-7 / 1.080e-6, Aa 2.119e-7 / 6.125e-7 m rad, Wc 0.8246, Wr 0.0206, Ws 0.438 rad/m
  for (bool high : {false, true}) {
    const auto s = MakeSpectrum(high ? "erri-high" : "erri-low");
    const double av = high ? 1.080e-6 : 4.032e-7, aa = high ? 6.125e-7 : 2.119e-7;
    for (double w : {0.02, 0.2, 2.0}) {
      const double base = 0.8246 * 0.8246 / ((w * w + 0.0206 * 0.0206) * (w * w + 0.8246 * 0.8246));
      EXPECT_DOUBLE_EQ(s->Psd(kVerticalHalfSum, w), av * base);
      EXPECT_DOUBLE_EQ(s->Psd(kLateralHalfSum, w), aa * base);
      EXPECT_DOUBLE_EQ(s->Psd(kVerticalHalfDifference, w), w * w / (w * w + 0.438 * 0.438) * av * base);
      EXPECT_EQ(s->Psd(kLateralHalfDifference, w), 0.0);
    }
  }
}

TEST(Spectrum, ExpressionsTablesAndErrors) {
  const auto e = MakeSpectrum("expr:1e-7/(w^2+0.01)");
  EXPECT_DOUBLE_EQ(e->Psd(kLateralHalfSum, 0.3), 1e-7 / (0.09 + 0.01));
  EXPECT_EQ(e->Psd(kVerticalHalfDifference, 0.3), 0.0);
  // in cycles/m: S_omega(omega) = S_n(omega / 2 pi) / 2 pi
  const auto c = MakeSpectrum("expr:2e-6", "", /*circular=*/false);
  EXPECT_DOUBLE_EQ(c->Psd(kVerticalHalfSum, 1.0), 2e-6 / (2 * kPi));
  const auto p = Temp("psd.csv");
  std::ofstream(p) << "n,psd\n0.01,1e-4\n1,1e-8\n";
  const auto t = MakeSpectrum("points:" + p.string());
  // log-log line through (2 pi 0.01, 1e-4 / 2 pi) and (2 pi, 1e-8 / 2 pi): slope -2
  EXPECT_NEAR(t->Psd(kVerticalHalfSum, 2 * kPi * 0.1), 1e-6 / (2 * kPi), 1e-18);
  EXPECT_THROW(t->Psd(kVerticalHalfSum, 20.0), std::invalid_argument);  // outside the table
  EXPECT_THROW(MakeSpectrum("fra-9"), std::invalid_argument);
  EXPECT_THROW(MakeSpectrum("erri-medium"), std::invalid_argument);
  EXPECT_THROW(MakeSpectrum("expr:1/(w"), std::invalid_argument);
  // issue "the last crashes and hangs": a table of inf, 1e300 or a zero
  // frequency is refused naming the row (it wrote NaN irregularities)
  for (const auto& [rows, says] :
       {std::pair<std::string, std::string>{"omega,psd\n0.01,1e-5\n1,inf\n10,1e-8\n", "row 2: psd inf is not"},
        {"omega,psd\n0.01,1e-5\n1,1e300\n10,1e-8\n", "row 2: psd 1e+300 is not a positive number up to 1000"},
        {"omega,psd\n0,1e-5\n1,1e-6\n", "row 1: omega 0 is not within"},
        {"n,psd\n0.01,1e-5\n1e300,1e-6\n", "row 2: n 1e+300 is not within"}}) {
    std::ofstream(p, std::ios::trunc) << rows;
    try {
      MakeSpectrum("points:" + p.string());
      ADD_FAILURE() << rows;
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(p.string() + ":" + says), std::string::npos) << err.what();
    }
  }
}

SynthesisOptions Options(SynthesisMethod m) {
  SynthesisOptions o;
  o.length = 10000.0;
  o.step = 0.1;
  o.lmin = 1.0;
  o.lmax = 100.0;
  o.harmonics = 1000;
  o.seed = 11;
  o.method = m;
  return o;
}

double Variance(const std::vector<double>& x) {
  double mean = 0.0, s = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (double v : x) s += (v - mean) * (v - mean);
  return s / static_cast<double>(x.size());
}

TEST(Synthesis, VarianceAndWelchSpectrumMatchTheTarget) {
  // The variance of a realisation is the integral of the PSD over the band
  // up to sampling error: with random phases the finite record leaves
  // cross terms of order 1 / (L dW) harmonics. Measured over 10 km on
  // ERRI high, seed 11: within 0.4% (Rice) and 1.9% (FFT) for every
  // component; the Welch estimate within 0.21 dB in every inner octave
  // band. The tolerances (6%, 0.75 dB) leave room for other seeds.
  const auto s = MakeSpectrum("erri-high");
  for (SynthesisMethod m : {SynthesisMethod::kRice, SynthesisMethod::kFft}) {
    const SynthesisOptions o = Options(m);
    const Realisation r = Synthesise(*s, o);
    const double wmin = 2 * kPi / o.lmax, wmax = 2 * kPi / o.lmin;
    for (int c = 0; c < kComponentCount; ++c) {
      const auto comp = static_cast<Component>(c);
      const double target = BandVariance(*s, comp, wmin, wmax);
      if (target == 0.0) {
        for (double v : r.value[static_cast<std::size_t>(c)]) ASSERT_EQ(v, 0.0);
        continue;
      }
      EXPECT_NEAR(Variance(r.value[static_cast<std::size_t>(c)]) / target, 1.0, 0.06)
          << SynthesisMethodName(m) << " " << ComponentName(comp);
      const PsdEstimate e = Welch(r.value[static_cast<std::size_t>(c)], o.step, 8192);
      for (double lo = 2 * wmin; lo * 4 <= wmax * 1.000001; lo *= 2) {
        const double db = 10 * std::log10(BandIntegral(e, lo, 2 * lo) / BandVariance(*s, comp, lo, 2 * lo));
        EXPECT_LT(std::abs(db), 0.75) << SynthesisMethodName(m) << " " << ComponentName(comp) << " band " << lo;
      }
    }
  }
}

TEST(Synthesis, SameSeedSameRealisation) {
  const auto s = MakeSpectrum("fra-5");
  SynthesisOptions o = Options(SynthesisMethod::kRice);
  o.length = 500.0;
  o.harmonics = 200;
  const Realisation a = Synthesise(*s, o), b = Synthesise(*s, o);
  EXPECT_EQ(a.value[0], b.value[0]);
  EXPECT_EQ(a.value[3], b.value[3]);
  o.seed = 12;
  EXPECT_NE(Synthesise(*s, o).value[0], a.value[0]);
  o.method = SynthesisMethod::kFft;
  EXPECT_EQ(Synthesise(*s, o).value[1], Synthesise(*s, o).value[1]);
}

TEST(Synthesis, BadOptionsAreRejected) {
  const auto s = MakeSpectrum("erri-low");
  SynthesisOptions o;
  o.lmin = 100.0;
  o.lmax = 50.0;
  EXPECT_THROW(Synthesise(*s, o), std::invalid_argument);
  o = SynthesisOptions{};
  o.lmin = 0.1;  // below two steps of 0.1 m
  EXPECT_THROW(Synthesise(*s, o), std::invalid_argument);
  EXPECT_THROW(ParseSynthesisMethod("wavelet"), std::invalid_argument);
}

TEST(Irregularity, ChannelsFromHalfSumsAndDifferences) {
  Realisation r;
  r.s = {0.0, 0.1};
  r.value[kVerticalHalfSum] = {1.0, 2.0};
  r.value[kVerticalHalfDifference] = {0.25, 0.5};
  r.value[kLateralHalfSum] = {3.0, 4.0};
  r.value[kLateralHalfDifference] = {0.5, 1.0};
  const IrregularityChannels c = Combine(r, 2.0, 0.5);
  EXPECT_EQ(c.vertical_left, (std::vector<double>{2.5, 5.0}));
  EXPECT_EQ(c.vertical_right, (std::vector<double>{1.5, 3.0}));
  EXPECT_EQ(c.lateral_left, (std::vector<double>{1.75, 2.5}));
  EXPECT_EQ(c.lateral_right, (std::vector<double>{1.25, 1.5}));
}

TEST(Irregularity, StartRampIsZeroThenLinear) {
  IrregularityChannels c = ZeroChannels(100.0, 0.5);
  for (auto* v : {&c.vertical_left, &c.vertical_right, &c.lateral_left, &c.lateral_right}) v->assign(c.s.size(), 1e-3);
  ApplyStartRamp(c, {10.0, 20.0});
  EXPECT_EQ(c.vertical_left[20], 0.0);              // 10 m
  EXPECT_NEAR(c.lateral_right[40], 0.5e-3, 1e-15);  // 20 m: halfway
  EXPECT_NEAR(c.vertical_right[60], 1e-3, 1e-15);   // 30 m: full
}

TEST(Irregularity, DeterministicShapes) {
  IrregularityChannels c = ZeroChannels(300.0, 0.1);
  AddDeterministic(c, ParseDeterministic("hump:L=20,H=0.015,x0=50,dx=5,n=2"));
  EXPECT_NEAR(c.vertical_left[600], 0.015, 1e-12);   // 60 m: crest of the first wave
  EXPECT_NEAR(c.vertical_left[700], 0.0, 1e-12);     // 70 m: between the waves
  EXPECT_NEAR(c.vertical_left[800], 0.015, 1e-12);   // 80 m: second crest
  EXPECT_NEAR(c.vertical_right[650], 0.015, 1e-12);  // shifted by 5 m
  EXPECT_EQ(c.vertical_left[950], 0.0);              // after N waves
  IrregularityChannels a = ZeroChannels(300.0, 0.1);
  AddDeterministic(a, ParseDeterministic("abs-sin:L=20,H=0.01,x0=50,n=1"));
  EXPECT_NEAR(a.vertical_left[600], 0.01, 1e-12);
  EXPECT_NEAR(a.vertical_left[550], 0.01 * std::sin(kPi / 4), 1e-12);
  IrregularityChannels l = ZeroChannels(300.0, 0.1);
  AddDeterministic(l, ParseDeterministic("lateral:L=10,H=0.004,x0=100"));
  EXPECT_NEAR(l.lateral_left[1050], 0.004, 1e-12);
  EXPECT_EQ(l.lateral_left, l.lateral_right);
  IrregularityChannels s = ZeroChannels(300.0, 0.1);
  AddDeterministic(s, ParseDeterministic("slump:L=10,H=0.02,x0=100,dx=2"));
  EXPECT_NEAR(s.vertical_left[1100], -0.02, 1e-12);  // the manual's formula reaches -H at x0 + L
  EXPECT_NEAR(s.vertical_left[1200], 0.0, 1e-12);    // and returns to 0 at x0 + 2L
  EXPECT_NEAR(s.vertical_right[1120], -0.02, 1e-12);
  EXPECT_THROW(ParseDeterministic("wave:L=1"), std::invalid_argument);
  EXPECT_THROW(ParseDeterministic("hump:L=-1"), std::invalid_argument);
  EXPECT_THROW(ParseDeterministic("hump:Q=1"), std::invalid_argument);
}

TEST(IrregularityFiles, WayAndTextRoundTrips) {
  const auto w = Temp("a.way");
  WriteWayFile(w, {0.001, -0.002, 0.0035});
  const std::vector<double> back = ReadWayFile(w);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_NEAR(back[2], 0.0035, 1e-9);  // float32
  EXPECT_EQ(std::filesystem::file_size(w), 12u);
  std::ofstream(Temp("bad.way"), std::ios::binary) << "12345";
  try {
    ReadWayFile(Temp("bad.way"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a multiple of 4"), std::string::npos);
  }
  const auto t = Temp("a.txt");
  WriteTwoColumnText(t, {0.0, 0.05, 0.1}, {0.0, 0.011, 0.021});
  std::vector<double> s, v;
  ReadTwoColumnText(t, &s, &v);
  EXPECT_NEAR(v[1], 0.011, 1e-9);
  std::ofstream(t) << "0 0\n0.05 11\n0.05 21\n";
  EXPECT_THROW(ReadTwoColumnText(t, &s, &v), InputError);
  // non-finite and absurd values (found by the fuzzing: they went into the
  // file): refused on their line, with the largest irregularity named
  for (const char* bad : {"nan", "inf", "-inf", "1e300"}) {
    std::ofstream(t) << "0 0\n0.05 " << bad << "\n0.1 0\n";
    try {
      ReadTwoColumnText(t, &s, &v);
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
  }
  std::ofstream(t) << "0 0\n0.05 150\n0.1 0\n";  // 150 mm
  try {
    ReadTwoColumnText(t, &s, &v);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("150 mm is beyond the largest irregularity, 100 mm"), std::string::npos)
        << e.what();
  }
  // the writers refuse what the readers refuse; the readers are then given
  // such files made by hand
  EXPECT_THROW(WriteWayFile(w, {0.001, 0.5}), InputError);
  {
    const float raw[2] = {0.001f, 0.5f};  // little-endian float32, as .way holds
    std::ofstream(w, std::ios::binary).write(reinterpret_cast<const char*>(raw), sizeof raw);
  }
  EXPECT_THROW(ReadWayFile(w), InputError);
  IrregularityFileData d;
  d.s = {0.0, 0.1};
  d.vertical_left = d.vertical_right = d.lateral_right = {0.0, 0.0};
  d.lateral_left = {0.0, 2.0};
  const auto h = Temp("absurd.h5");
  EXPECT_THROW(WriteIrregularityFile(h, d), InputError);
  EXPECT_FALSE(std::filesystem::exists(h));
  d.lateral_left = {0.0, 0.0};
  WriteIrregularityFile(h, d);
  testing::OverwriteDataset(h, "/lateral_left", {0.0, 2.0});
  try {
    ReadIrregularityFile(h);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dataset /lateral_left"), std::string::npos) << e.what();
  }
}

TEST(IrregularityFiles, Hdf5RoundTripKeepsHowItWasMade) {
  IrregularityFileData d;
  d.s = {0.0, 0.1, 0.2};
  d.vertical_left = d.vertical_right = d.lateral_left = d.lateral_right = {0.0, 1e-3, 2e-3};
  d.text["spectrum"] = "erri-high";
  d.numbers["seed"] = 7;
  const auto p = Temp("i.h5");
  WriteIrregularityFile(p, d);
  const IrregularityFileData back = ReadIrregularityFile(p);
  EXPECT_EQ(back.text.at("spectrum"), "erri-high");
  EXPECT_EQ(back.numbers.at("seed"), 7.0);
  d.s = {0.0, 0.1, 0.3};  // not uniform
  WriteIrregularityFile(p, d);
  EXPECT_THROW(ReadIrregularityFile(p), InputError);
}

// the check of a file whose Lmax is absurd ends in one line: with 1e300 m
// the Welch segment was doubled until it wrapped to 0 and the check never
// ended (issue 35)
TEST(IrregularityCheck, AbsurdBandIsRefusedNotLooped) {
  IrregularityFileData d;
  for (int i = 0; i < 4000; ++i) d.s.push_back(0.25 * i);
  d.vertical_left = d.vertical_right = d.lateral_left = d.lateral_right = std::vector<double>(d.s.size(), 0.0);
  for (std::size_t i = 0; i < d.s.size(); ++i) d.vertical_left[i] = 1e-3 * std::sin(0.3 * d.s[i]);
  d.text["spectrum"] = "erri-high";
  d.numbers = {{"lmin_m", 3.0},        {"lmax_m", 1e300},    {"circular", 0.0},     {"scale_vertical", 1.0},
               {"scale_lateral", 1.0}, {"ramp_zero_m", 0.0}, {"ramp_length_m", 0.0}};
  // a band that fits a record this short (250 m long for Lmax 1e300 m): refused
  EXPECT_THROW((void)EstimateSpectra(d, "irr.h5"), InputError);
  d.numbers["lmax_m"] = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)EstimateSpectra(d, "irr.h5"), InputError);
  d.numbers["lmax_m"] = 2.0;  // below Lmin
  EXPECT_THROW((void)EstimateSpectra(d, "irr.h5"), InputError);
}

}  // namespace
}  // namespace flange::tracks
