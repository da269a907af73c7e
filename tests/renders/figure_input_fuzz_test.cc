// Fuzz-style robustness of the figures layer's inputs: the figures (and the
// snapshots' scenes) read
// every kind of file flange writes (results, pair analyses, modes,
// critical-speed curves, creep curves, comfort series, scan summaries,
// tracks, irregularities). Real files made by the flange command, each
// dataset and attribute malformed every way tests/h5_mutations.h knows, must
// give a figure or one InputError line naming the file: never a crash, a
// read past a dataset's end or another exception.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../h5_mutations.h"
#include "../runtime/run_inputs.h"
#include "flange/formats/scan_summary_file.h"
#include "flange/renders/figures.h"
#include "flange/renders/mode_scenes.h"
#include "flange/renders/run_scenes.h"

namespace flange::renders {
namespace {

namespace fs = std::filesystem;

// the files, made once by the flange command
fs::path Dir() {
  static const fs::path d = [] {
    const fs::path dir = testing::RunInputs("figure_fuzz");
    const std::string src = FLANGE_SOURCE_DIR, table = " --set contact.table=" + (dir / "s1002_60e1.h5").string();
    const std::string bogie = src + "/runtime/scenarios/bogie_stability.toml" + table;
    testing::RestRunResults(dir);
    testing::Flange("pair --wheel s1002 --rail 60e1 --inclination 1:40 -o " + (dir / "pair.h5").string());
    testing::Flange("modes " + bogie + " --speeds 30:40:5 -o " + (dir / "modes.h5").string());
    testing::Flange("critical-speed " + bogie + " --speeds 50,52 --duration 1 --last 0.5 -o " +
                    (dir / "critical.h5").string());
    testing::Flange("creep --wheel-radius 0.46 --rail-radius 0.3 --load 8e4 --sweep xi_y=0:0.01:11 -o " +
                    (dir / "creep.h5").string());
    testing::Flange("track --tangent 50 --curve r=600,h=0.1,p1=20,s=40 -o " + (dir / "track.h5").string());
    // a 10 s record of floor accelerations at 200 Hz (sines in the comfort band)
    {
      std::ofstream csv(dir / "record.csv");
      csv << "time_s,ax_m_s2,ay_m_s2,az_m_s2,roll_rad_s\n";
      for (int i = 0; i <= 2000; ++i) {
        const double t = 0.005 * i;
        csv << t << "," << 0.1 * std::sin(7.0 * t) << "," << 0.2 * std::sin(9.0 * t) << "," << 0.3 * std::sin(25.0 * t)
            << "," << 0.01 * std::sin(3.0 * t) << "\n";
      }
    }
    testing::Flange("comfort " + (dir / "record.csv").string() +
                    " --x ax_m_s2 --y ay_m_s2 --z az_m_s2 --roll-rate roll_rad_s -o " + (dir / "comfort.h5").string());
    ScanSummaryData s;
    s.cases = {1, 2, 3};
    s.parameters = {{"run.speed_kmh", true, {120, 140, 160}, {"120", "140", "160"}}};
    s.status = {"completed", "completed", "stopped at t = 0.3 s: derailment"};
    s.ok = {1, 1, 0};
    s.notes = {"", "", ""};
    s.results = {"cases/case_0001.h5", "cases/case_0002.h5", "cases/case_0003.h5"};
    s.quantities = {{"Y_max", "N", false, {1e4, 2e4, std::nan("")}}};
    s.scan = "scenario = \"x.toml\"\n";
    s.scenario = "x.toml";
    WriteScanSummaryFile(dir / "summary.h5", s);
    return dir;
  }();
  return d;
}

FigureJob Job(const fs::path& file) {
  FigureJob j;
  j.file = file.string();
  j.out = (Dir() / "figure.svg").string();
  j.width = 320;
  j.height = 240;
  return j;
}

// the figure's file is made, or nothing is left behind
void ExpectNoLeftover() { EXPECT_FALSE(fs::exists(Dir() / "figure.svg.part")); }

TEST(FigureInputFuzz, PairAnalysis) {
  const testing::InputOutcomes o =
      testing::FuzzH5File(Dir() / "pair.h5", [](const fs::path& f) { (void)PairFigure(Job(f)); });
  EXPECT_GT(o.refused, 20);
}

TEST(FigureInputFuzz, Modes) {
  // the root-locus figure, and the scene of a mode as flange render mode takes it
  const testing::InputOutcomes o = testing::FuzzH5File(Dir() / "modes.h5", [](const fs::path& f) {
    (void)ModesFigure(Job(f));
    ModeScenes scenes(f.string(), (Dir() / "s1002_60e1.h5").string(), 1, 30.0, 0.01);
    (void)scenes.Describe();
    (void)scenes.At(1.0);
  });
  EXPECT_GT(o.refused, 20);
}

TEST(FigureInputFuzz, CriticalSpeed) {
  const testing::InputOutcomes o =
      testing::FuzzH5File(Dir() / "critical.h5", [](const fs::path& f) { (void)CriticalSpeedFigure(Job(f)); });
  EXPECT_GT(o.refused, 10);
}

TEST(FigureInputFuzz, CreepCurves) {
  const testing::InputOutcomes o =
      testing::FuzzH5File(Dir() / "creep.h5", [](const fs::path& f) { (void)CreepFigure(Job(f)); });
  EXPECT_GT(o.refused, 20);
}

TEST(FigureInputFuzz, Comfort) {
  const testing::InputOutcomes o =
      testing::FuzzH5File(Dir() / "comfort.h5", [](const fs::path& f) { (void)ComfortFigure(Job(f)); });
  EXPECT_GT(o.refused, 10);
}

TEST(FigureInputFuzz, ScanSummary) {
  const testing::InputOutcomes o = testing::FuzzH5File(Dir() / "summary.h5", [](const fs::path& f) {
    FigureJob j = Job(f);
    j.vars = {"Y_max"};
    (void)ScanFigure(j);
  });
  EXPECT_GT(o.refused, 10);
}

TEST(FigureInputFuzz, TrackAndIrregularities) {
  const testing::InputOutcomes t =
      testing::FuzzH5File(Dir() / "track.h5", [](const fs::path& f) { (void)TrackFigure(Job(f)); });
  EXPECT_GT(t.refused, 20);
  const testing::InputOutcomes i =
      testing::FuzzH5File(Dir() / "erri_high.h5", [](const fs::path& f) { (void)IrregularitiesFigure(Job(f)); });
  EXPECT_GT(i.refused, 10);
}

TEST(FigureInputFuzz, ResultsOfARun) {
  // the time-history figures on every 7th of the results' ~800 objects
  // (each stretch holds every kind), so that the test takes seconds
  const testing::InputOutcomes o = testing::FuzzH5File(
      Dir() / "results.h5",
      [](const fs::path& f) {
        FigureJob j = Job(f);
        j.vars = {"bodies/car body/y", "wheelset1/left/Q"};
        (void)ResultsFigure(j);
        (void)DerailmentFigure(Job(f));
        (void)GangwayFigure(Job(f));
      },
      7);
  EXPECT_GT(o.read + o.refused, 300);
  ExpectNoLeftover();
}

TEST(FigureInputFuzz, ResultsOfOneWheel) {
  // the contact and patch figures read one wheel's contacts at one output
  // step: the last, where a series cut to half has no value left, and the
  // middle one (of 11 at 5 ms), where the mutations put their NaN
  auto figures = [](const fs::path& f) {
    for (double t : {0.05, 0.025}) {
      FigureJob c = Job(f);
      c.time = t;
      c.table = (Dir() / "s1002_60e1.h5").string();
      (void)ContactFigure(c);
      (void)PatchFigure(c);
    }
  };
  const testing::InputOutcomes o = testing::FuzzH5File(Dir() / "results.h5", figures, 1,
                                                       {"/time", "/wheelset1/left/tread", "/wheelset1/left/flange"});
  EXPECT_GT(o.refused, 50);
  ExpectNoLeftover();
}

TEST(FigureInputFuzz, SceneOfASnapshot) {
  // the snapshots' scenes read every body's motion, the track under each
  // wheelset, the irregularities and the contacts: every 21st object (each
  // read takes the whole file and the contact table), and the scene at the
  // last output time (no drawing: the scene is the input)
  const testing::InputOutcomes o = testing::FuzzH5File(
      Dir() / "results.h5",
      [](const fs::path& f) {
        RunScenes scenes(f.string(), (Dir() / "s1002_60e1.h5").string());
        scenes.ReadContacts();
        (void)scenes.At(scenes.last());
      },
      21);
  EXPECT_GT(o.refused, 20);
}

}  // namespace
}  // namespace flange::renders
