// Tests for formats/creep_curves_file: a round trip keeps every dataset and
// attribute; a file with a wrong length, an unknown swept name or model, or
// a NaN is refused naming the dataset or attribute.
#include "flange/formats/creep_curves_file.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"

namespace flange {
namespace {

CreepCurvesData Sample() {
  CreepCurvesData d;
  d.swept = "xi_y";
  d.swept_values = {0.0, 1e-3, 2e-3};
  d.xi_x = {0, 0, 0};
  d.xi_y = d.swept_values;
  d.phi = {0, 0, 0};
  d.normal_force = {8e4, 8e4, 8e4};
  d.friction = {0.3, 0.3, 0.3};
  d.a = {6e-3, 6e-3, 6e-3};
  d.b = {4e-3, 4e-3, 4e-3};
  d.max_pressure = {1.5e9, 1.5e9, 1.5e9};
  d.approach = {9e-5, 9e-5, 9e-5};
  d.c11 = d.c22 = d.c23 = d.c33 = {1, 2, 3};
  d.curves.push_back({"kalker", {0, 0, 0}, {0, -1e4, -2e4}, {0, 10, 20}, {}});
  d.curves.push_back({"fastsim", {0, 0, 0}, {0, -9e3, -1.5e4}, {0, 8, 15}, {1, 0.8, 0.5}});
  d.curves.push_back({"polach", {0, 0, 0}, {0, -9.5e3, -1.6e4}, {}, {}});
  d.source = "semi-axes a 6 mm, b 4 mm";
  d.numbers = {{"young_pa", 2.1e11}, {"poisson", 0.28}};
  return d;
}

std::filesystem::path Temp(const char* name) { return std::filesystem::temp_directory_path() / name; }

TEST(CreepCurvesFile, RoundTrip) {
  const auto path = Temp("flange_creep_curves_roundtrip.h5");
  WriteCreepCurves(path, Sample());
  const CreepCurvesData d = ReadCreepCurves(path);
  EXPECT_EQ(d.swept, "xi_y");
  EXPECT_EQ(d.swept_values, Sample().swept_values);
  ASSERT_EQ(d.curves.size(), 3u);
  EXPECT_EQ(d.curves[1].model, "fastsim");
  EXPECT_EQ(d.curves[1].adhesion, Sample().curves[1].adhesion);
  EXPECT_EQ(d.curves[0].mz, Sample().curves[0].mz);
  EXPECT_TRUE(d.curves[2].mz.empty());
  EXPECT_EQ(d.source, Sample().source);
  EXPECT_EQ(d.numbers.at("poisson"), 0.28);
  // readable without flange: units on the datasets
  const h5::Reader r(path, kCreepCurvesKind, kCreepCurvesVersion);
  EXPECT_EQ(r.ReadDataset("/kalker/fy").units, "N");
  EXPECT_EQ(r.ReadDataset("/swept").units, "1");
  std::filesystem::remove(path);
}

TEST(CreepCurvesFile, BadFilesAreRefusedNamingWhere) {
  const auto path = Temp("flange_creep_curves_bad.h5");
  auto refused = [&](const CreepCurvesData& d, const std::string& where) {
    // a NaN or infinity is refused by the writer (no file is left), a wrong
    // shape or name by the reader
    std::filesystem::remove(path);
    try {
      WriteCreepCurves(path, d);
      EXPECT_TRUE(std::filesystem::exists(path));
      ReadCreepCurves(path);
      ADD_FAILURE() << "accepted, expected a refusal naming " << where;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
      if (std::string(e.what()).find("non-finite") != std::string::npos) {
        EXPECT_FALSE(std::filesystem::exists(path)) << "the writer left a file";
      }
    }
  };
  CreepCurvesData d = Sample();
  d.a.pop_back();
  refused(d, "/patch/a");
  d = Sample();
  d.curves[0].fy[1] = NAN;
  refused(d, "/kalker/fy");
  d = Sample();
  d.swept = "speed";
  refused(d, "swept");
  d = Sample();
  d.curves[2].model = "carter";
  refused(d, "models");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace flange
