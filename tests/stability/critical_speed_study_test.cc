// Tests for stability/critical_speed_study: the whole study as
// `flange critical-speed` runs it, on the shipped Manchester bogie. The
// study is wiring (the case's length, the excitation ahead of the leading
// wheelset, the method, the result's fields), so it is held against the
// methods called by hand with the same case and excitation: the same runs
// give the same numbers, bit for bit.
#include "flange/stability/critical_speed_study.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "flange/formats/error.h"
#include "flange/formats/irregularity_file.h"
#include "flange/runtime/run/scenario_file.h"
#include "runtime/run_inputs.h"

namespace flange::stability {
namespace {

runtime::Scenario Bogie() {
  const std::filesystem::path dir = testing::RunInputs("stability_study");
  return runtime::ReadScenario(FLANGE_SOURCE_DIR "/runtime/scenarios/bogie_tangent.toml",
                               {"contact.table=" + (dir / "s1002_60e1.h5").string()});
}

TEST(CriticalSpeedStudy, RunLengthIsTheDwellAndTheBraking) {
  // slow decrease: v0 t_dwell + (v0^2 - v1^2) / (2 a) = 60 * 10 + (3600 - 1600) / 0.4 m
  CriticalSpeedStudy s;
  s.method = CriticalSpeedStudy::kSlowDecrease;
  s.slow.start_speed = 60.0;
  s.slow.end_speed = 40.0;
  s.slow.deceleration = 0.2;
  s.slow.dwell = 10.0;
  EXPECT_DOUBLE_EQ(StudyRunLength(s), 5600.0);
  // multivariant: the highest speed over one run's duration
  s.method = CriticalSpeedStudy::kMultivariant;
  s.multivariant.speeds = {40.0, 70.0};
  s.multivariant.duration = 4.0;
  EXPECT_DOUBLE_EQ(StudyRunLength(s), 280.0);
}

TEST(CriticalSpeedStudy, MultivariantStudyIsTheMethodOnTheManualsExcitation) {
  const runtime::Scenario scenario = Bogie();
  CriticalSpeedStudy s;
  s.multivariant.speeds = {50.0, 64.0};
  s.multivariant.duration = 3.0;
  s.multivariant.last = 1.0;
  s.multivariant.jobs = 2;
  const CriticalSpeedData d = RunCriticalSpeedStudy(scenario, s);
  // by hand: the case 100 m longer than the runs, the excitation to 100 m beyond
  const double run = 64.0 * 3.0;
  const StabilityCase c(scenario, run + 100.0);
  const double lead = LeadingStation(c);
  const MultivariantResult r =
      Multivariant(c, MakeExcitation(Excitation{}, lead, lead + run + 100.0), s.multivariant, s.nonlinear);
  ASSERT_EQ(d.speed.size(), 2u);
  ASSERT_EQ(d.statuses.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(d.speed[i], r.variants[i].speed);
    EXPECT_EQ(d.amplitude[i], r.variants[i].amplitude);
    EXPECT_EQ(d.rms[i], r.variants[i].rms);
    EXPECT_EQ(d.stable[i], r.variants[i].stable ? 1.0 : 0.0);
  }
  EXPECT_EQ(d.found, r.found);
  EXPECT_EQ(d.method, "multivariant");
  EXPECT_EQ(d.numbers.at("duration_s"), 3.0);
  EXPECT_EQ(d.numbers.at("threshold_m"), s.nonlinear.threshold);
  EXPECT_FALSE(d.linear.has_value());
}

TEST(CriticalSpeedStudy, AnIrregularityFileTooShortIsRefusedByName) {
  const std::filesystem::path file = std::filesystem::path(testing::RunInputs("stability_study")) / "short.h5";
  IrregularityFileData irr;
  for (int i = 0; i <= 40; ++i) irr.s.push_back(0.25 * i);  // 10 m of track
  irr.vertical_left = irr.vertical_right = irr.lateral_left = irr.lateral_right =
      std::vector<double>(irr.s.size(), 0.0);
  WriteIrregularityFile(file, irr);
  CriticalSpeedStudy s;
  s.multivariant.speeds = {50.0};
  s.multivariant.duration = 2.0;
  s.multivariant.last = 1.0;
  s.irregularities = file;
  try {
    RunCriticalSpeedStudy(Bogie(), s);
    FAIL() << "a 10 m irregularity file for 100 m of runs was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("short.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("covers up to s = 10 m"), std::string::npos) << e.what();
  }
  s.irregularities.clear();
  s.multivariant.speeds.clear();
  EXPECT_THROW(RunCriticalSpeedStudy(Bogie(), s), std::invalid_argument);
}

}  // namespace
}  // namespace flange::stability
