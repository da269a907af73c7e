// The speed benchmark's case (runtime/scenarios/vehicle1_erri_high.toml:
// Vehicle 1, ERRI high, 50 m/s) for its first 2 s, with FASTSIM and with
// linear Kalker, every wheelset flanging at least once: the peaks and RMS
// values an engineer reads from it, against the same runs before the
// production path was made faster (commit d02e71c; the first of those
// commits left the dynamics bit for bit alone).
//
// Why these tolerances: the answer files (shipped_scenarios_test.cc) pin a
// run to 1e-6, which a change at the round-off level already breaks on this
// case: the BDF's step and order choices amplify a 1e-15 change in the Hertz
// coefficients to 1e-3 in the body motions within 0.5 s. Three such
// perturbations (the Hertz coefficients solved by Newton instead of
// bisection, 1e-15 at tread curvature ratios; the rail's vertical balance
// stopped at a 1e-12 m instead of 1e-15 m Newton step; both) moved the
// peaks of Y by up to 4.4 % (a flange contact's impact), of Q by 0.15 %, of
// |y| by 0.09 mm and of Y/Q by 0.0036, and the RMS values by at most 0.7 %
// (Y), 0.3 % (y) and 0.02 % (Q). The tolerances are twice those: a changed
// model (a force element, the contact law, a default) moves the RMS values
// by several per cent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "flange/formats/h5file.h"
#include "flange/runtime/run/run_scenario.h"
#include "flange/runtime/run/scenario_file.h"
#include "runtime/run_inputs.h"

namespace flange::runtime {
namespace {

namespace fs = std::filesystem;

struct Wheelset {
  double y_peak, q_peak, lateral_peak;  // max |y| (mm), max Q and max |Y| over both wheels (kN)
  double y_rms, q_rms, lateral_rms;     // RMS of y (mm), of Q and Y over both wheels (kN)
};
struct Figures {
  Wheelset w[4];
  double nadal;  // max |Y/Q| of the run
};

// max |v| and sum of v^2 and count over one or two series
struct Stats {
  double peak = 0.0, squares = 0.0;
  double n = 0.0;
  void Add(const h5::Reader& r, const std::string& path, double scale) {
    for (const double v : r.ReadDataset(path).values) {
      peak = std::max(peak, std::abs(v) * scale);
      squares += v * v * scale * scale;
      n += 1.0;
    }
  }
  double rms() const { return std::sqrt(squares / n); }
};

Figures Run2s(const std::string& model) {
  const fs::path in = testing::RunInputs("benchmark_peaks");
  const fs::path file = fs::path(FLANGE_SOURCE_DIR) / "runtime" / "scenarios" / "vehicle1_erri_high.toml";
  const fs::path results = in / ("peaks_" + model + ".h5");
  const RunSummary sum =
      RunScenario(ReadScenario(file, {"contact.table=" + (in / "s1002_60e1.h5").string(),
                                      "irregularities.file=" + (in / "erri_high.h5").string(), "run.duration=2",
                                      "contact.creep_model=" + model, "output.digits=0"}),
                  results);
  EXPECT_TRUE(sum.ok) << sum.status;
  const h5::Reader r(results, "results", 99);
  Figures f{};
  for (int k = 0; k < 4; ++k) {
    const std::string w = "/wheelset" + std::to_string(k + 1);
    Stats y, q, lateral;
    y.Add(r, "/bodies/wheelset_" + std::to_string(k + 1) + "/y", 1e3);
    for (const char* side : {"/left", "/right"}) {
      q.Add(r, w + side + "/Q", 1e-3);
      lateral.Add(r, w + side + "/Y", 1e-3);
    }
    f.w[k] = {y.peak, q.peak, lateral.peak, y.rms(), q.rms(), lateral.rms()};
  }
  f.nadal = sum.max_l_over_v;
  return f;
}

void Expect(const Figures& got, const Figures& before) {
  for (int k = 0; k < 4; ++k) {
    const Wheelset &g = got.w[k], &b = before.w[k];
    const std::string at = "wheelset " + std::to_string(k + 1);
    EXPECT_NEAR(g.y_peak, b.y_peak, 0.2) << at << ": max |y| (mm)";
    EXPECT_NEAR(g.q_peak, b.q_peak, 0.003 * b.q_peak) << at << ": max Q (kN)";
    EXPECT_NEAR(g.lateral_peak, b.lateral_peak, 0.09 * b.lateral_peak) << at << ": max |Y| (kN)";
    EXPECT_NEAR(g.y_rms, b.y_rms, 0.006 * b.y_rms) << at << ": RMS y (mm)";
    EXPECT_NEAR(g.q_rms, b.q_rms, 0.0005 * b.q_rms) << at << ": RMS Q (kN)";
    EXPECT_NEAR(g.lateral_rms, b.lateral_rms, 0.015 * b.lateral_rms) << at << ": RMS Y (kN)";
  }
  EXPECT_NEAR(got.nadal, before.nadal, 0.0075) << "max |Y/Q|";
}

TEST(BenchmarkPeaks, FastsimAsBeforeTheSpeedWork) {
  const Figures before{{{10.17, 68.426, 9.7816, 3.627, 54.673, 2.6311},
                        {9.723, 70.673, 17.099, 3.368, 54.817, 5.632},
                        {9.654, 66.897, 10.272, 3.153, 54.566, 2.2212},
                        {9.481, 69.671, 19.239, 2.879, 54.575, 4.6925}},
                       0.3154};
  Expect(Run2s("fastsim"), before);
}

TEST(BenchmarkPeaks, KalkerAsBeforeTheSpeedWork) {
  const Figures before{{{9.812, 67.738, 6.347, 3.685, 54.664, 2.432},
                        {9.108, 69.893, 24.634, 3.343, 54.861, 6.3279},
                        {9.790, 66.595, 6.4889, 3.201, 54.562, 2.0216},
                        {8.890, 69.231, 25.212, 2.799, 54.604, 5.2039}},
                       0.5033};
  Expect(Run2s("kalker"), before);
}

}  // namespace
}  // namespace flange::runtime
