// Tests for formats/modes_file and formats/critical_speed_file: a round
// trip keeps every dataset and attribute (the descriptions and statuses as
// string datasets, past the 64 KiB an attribute may hold); a wrong shape, a
// NaN or a missing string dataset is refused naming where.
#include "flange/formats/modes_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "flange/formats/critical_speed_file.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"

namespace flange {
namespace {

// two speeds, one body, `per` modes at each
ModesData Sample(std::size_t per = 2) {
  ModesData d;
  d.vehicle = "wheelset";
  d.hold = "longitudinal,spin";
  d.contact_table = "table.h5";
  d.bodies = {"wheelset"};
  d.body_position = {0.0, 0.0, 0.46};
  d.body_size = {0.0, 0.0, 0.0};
  d.body_wheelset = {1.0};
  d.speeds = {10.0, 20.0};
  d.states = 2;
  d.eigen_real = {-1.0, -1.0, -2.0, -2.0};
  d.eigen_imag = {3.0, -3.0, 4.0, -4.0};
  for (double v : d.speeds)
    for (std::size_t m = 0; m < per; ++m) {
      d.mode_speed.push_back(v);
      d.real.push_back(-1.0);
      d.imag.push_back(3.0);
      d.damped_hz.push_back(3.0 / (2.0 * std::numbers::pi));
      d.natural_hz.push_back(std::sqrt(10.0) / (2.0 * std::numbers::pi));
      d.damping.push_back(1.0 / std::sqrt(10.0));
      d.rigid.push_back(0.0);
      d.descriptions.push_back("wheelset hunting, mode " + std::to_string(m) + std::string(60, '.'));
      for (int k = 0; k < 6; ++k) {
        d.shape_real.push_back(k == 1 ? 1.0 : 0.0);
        d.shape_imag.push_back(0.0);
        d.share.push_back(k == 1 ? 1.0 : 0.0);
      }
    }
  d.critical_found = true;
  d.critical = 15.0;
  d.critical_low = 14.9;
  d.critical_high = 15.1;
  d.critical_mode = "wheelset hunting";
  return d;
}

std::filesystem::path Temp(const char* name) { return std::filesystem::temp_directory_path() / name; }

TEST(ModesFile, RoundTripKeepsManyDescriptions) {
  // 2 x 1000 modes of 80 characters: 160 kB of words, more than one HDF5
  // attribute holds
  const auto path = Temp("flange_modes_roundtrip.h5");
  const ModesData want = Sample(1000);
  WriteModesFile(path, want);
  const ModesData d = ReadModesFile(path);
  EXPECT_EQ(d.descriptions, want.descriptions);
  EXPECT_EQ(d.speeds, want.speeds);
  EXPECT_EQ(d.states, 2u);
  EXPECT_EQ(d.eigen_imag, want.eigen_imag);
  EXPECT_EQ(d.shape_real, want.shape_real);
  EXPECT_EQ(d.body_position, want.body_position);
  EXPECT_EQ(d.contact_table, "table.h5");
  EXPECT_TRUE(d.critical_found);
  EXPECT_EQ(d.critical_mode, "wheelset hunting");
  const h5::Reader r(path, kModesKind, kModesVersion);
  EXPECT_EQ(r.ReadDataset("/modes/natural_frequency").units, "Hz");
  EXPECT_EQ(r.ReadDataset("/modes/shape_real").shape, (std::vector<std::size_t>{2000, 1, 6}));
  std::filesystem::remove(path);
}

TEST(ModesFile, BadFilesAreRefusedNamingWhere) {
  const auto path = Temp("flange_modes_bad.h5");
  auto refused = [&](const ModesData& d, const std::string& where) {
    // a NaN or infinity is refused by the writer (no file is left), a wrong
    // shape or name by the reader
    std::filesystem::remove(path);
    try {
      WriteModesFile(path, d);
      EXPECT_TRUE(std::filesystem::exists(path));
      ReadModesFile(path);
      ADD_FAILURE() << "accepted, expected a refusal naming " << where;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
      if (std::string(e.what()).find("non-finite") != std::string::npos) {
        EXPECT_FALSE(std::filesystem::exists(path)) << "the writer left a file";
      }
    }
  };
  ModesData d = Sample();
  d.damping[1] = NAN;
  refused(d, "/modes/damping_ratio");
  d = Sample();
  d.descriptions.pop_back();
  refused(d, "/modes/description");
  d = Sample();
  d.shape_imag[3] = INFINITY;
  refused(d, "/modes/shape_imag");
  d = Sample();
  d.eigen_real[0] = NAN;
  refused(d, "/eigenvalues");
  std::filesystem::remove(path);
}

TEST(CriticalSpeedFile, RoundTripOfBothMethods) {
  const auto path = Temp("flange_critical_speed_roundtrip.h5");
  CriticalSpeedData m;
  m.method = "multivariant";
  m.vehicle = "bogie";
  m.speed = {50, 52, 54};
  m.amplitude = {0.0, 0.0, 1e-3};
  m.rms = {0.0, 0.0, 7e-4};
  m.stable = {1, 1, 0};
  m.statuses = {"completed", "completed", "hunting: amplitude 1 mm at or above the threshold"};
  m.found = true;
  m.critical = 53;
  m.low = 52;
  m.high = 54;
  m.linear = 95.0;
  m.numbers = {{"threshold_m", 5e-4}, {"duration_s", 10.0}, {"last_s", 3.0}};
  WriteCriticalSpeedFile(path, m);
  CriticalSpeedData r = ReadCriticalSpeedFile(path);
  EXPECT_EQ(r.statuses, m.statuses);
  EXPECT_EQ(r.stable, m.stable);
  EXPECT_EQ(r.low, 52);
  ASSERT_TRUE(r.linear);
  EXPECT_EQ(*r.linear, 95.0);
  EXPECT_EQ(r.numbers.at("last_s"), 3.0);
  CriticalSpeedData s;
  s.method = "slow-decrease";
  s.vehicle = "bogie";
  s.time = {0, 1, 2};
  s.speed = {60, 59.8, 59.6};
  s.lateral = {0, 1e-3, -1e-3};
  s.amplitude = {0, 5e-4, 1e-3};
  WriteCriticalSpeedFile(path, s);
  r = ReadCriticalSpeedFile(path);
  EXPECT_EQ(r.lateral, s.lateral);
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.linear);
  // a NaN speed is refused by the writer, which leaves the old file as it
  // was; an unknown method by the reader
  s.speed[1] = NAN;
  EXPECT_THROW(WriteCriticalSpeedFile(path, s), InputError);
  EXPECT_EQ(ReadCriticalSpeedFile(path).lateral, s.lateral);
  s.speed[1] = 59.8;
  s.method = "guess";
  WriteCriticalSpeedFile(path, s);
  try {
    ReadCriticalSpeedFile(path);
    ADD_FAILURE() << "an unknown method was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("method"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace flange
