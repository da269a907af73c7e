// Tests for tracks/layout_file: TOML layouts, measured track import (§1.4.1.3.3)
// and the quick command-line forms, with their error messages.
#include "flange/tracks/layout_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "flange/formats/error.h"
#include "flange/formats/track_file.h"
#include "flange/tracks/file_data.h"
#include "flange/tracks/geometry.h"

namespace flange::tracks {
namespace {

std::filesystem::path Temp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("flange_tracks_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(LayoutFile, ReadsEverySectionType) {
  const auto p = Temp("layout.toml");
  std::ofstream(p) << R"(name = "demo"
step = 0.5
[[horizontal]]
type = "tangent"
length = 50
friction = 0.3
[[horizontal]]
type = "curve"
side = "left"
radius = 280
entry = 40
steady = 60
cant = 0.08
transition = "cubic"
friction = { outer = 0.3, inner = 0.25, flange = 0.1 }
[[horizontal]]
type = "switch"
preset = "r65-1/11"
facing = false
[[horizontal]]
type = "points"
xy = [[0, 0], [10, 0.1], [20, 0.4], [30, 0.9]]
cant = [[0, 0, 0], [20, 0.01, 0]]
[[vertical]]
type = "slope"
length = 100
grade_ppt = 4
)";
  const TrackLayout l = ReadLayoutFile(p);
  ASSERT_EQ(l.horizontal.size(), 4u);
  const auto& c = std::get<CurveSection>(l.horizontal[1]);
  EXPECT_FALSE(c.right);
  EXPECT_EQ(c.exit, 40.0);  // defaults to the entry length
  EXPECT_EQ(c.transition, Transition::kCubicParabola);
  EXPECT_EQ(c.friction.flange, 0.1);
  EXPECT_FALSE(std::get<SwitchSection>(l.horizontal[2]).facing);
  const TrackGeometry g = BuildTrack(l);
  EXPECT_EQ(g.widening[static_cast<std::size_t>(std::lround((50 + 40 + 30) / 0.5))], 0.015);  // R < 300
  // a left curve's outer rail is the right one: its running friction is "outer"
  const std::size_t mid = static_cast<std::size_t>(std::lround((50 + 70) / 0.5));
  EXPECT_EQ(g.friction_right_running[mid], 0.3);
  EXPECT_EQ(g.friction_left_running[mid], 0.25);
  EXPECT_EQ(g.friction_left_running[0], 0.3);
}

TEST(LayoutFile, ErrorsNameTheLine) {
  const auto p = Temp("bad.toml");
  std::ofstream(p) << "[[horizontal]]\ntype = \"curve\"\nside = \"left\"\n\n[[horizontal]]\ntype = \"spiral\"\n";
  try {
    ReadLayoutFile(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing 'radius'"), std::string::npos) << e.what();
  }
  std::ofstream(p) << "[[horizontal]]\ntype = \"spiral\"\n";
  try {
    ReadLayoutFile(p);
    FAIL();
  } catch (const InputError& e) {
    // the key's own line, its full name and the words it may be
    EXPECT_NE(std::string(e.what()).find("line 2: horizontal.type: expected one of tangent, curve, switch, points"),
              std::string::npos)
        << e.what();
  }
}

// Points on a circle of radius R, in the measured format.
void WriteMeasured(const std::filesystem::path& p, double R, int n, bool reverse_one) {
  std::ofstream f(p);
  f << "Track description\nN0\tX\tY\tZ\tMark\tTW\tDZ\tSide\n";
  for (int i = 0; i < n; ++i) {
    double a = i * 5.0 / R;
    if (reverse_one && i == n / 2) a -= 12.0 / R;
    f << 10000 + i << "\t" << 1000.0 + R * std::sin(a) << "\t" << 2000.0 + R * (1.0 - std::cos(a)) << "\t"
      << 470.0 + 0.001 * i << "\tmark\t1530\t" << (i > 2 ? 100 : 0) << "\tRight\n";
  }
}

TEST(MeasuredTrack, CircleComesBackWithItsCurvatureCantAndWidening) {
  const auto p = Temp("measured.txt");
  WriteMeasured(p, 400.0, 60, false);
  const MeasuredTrack m = ReadMeasuredTrack(p, 1.52);
  TrackLayout l;
  l.horizontal = {m.horizontal};
  l.vertical = {m.vertical};
  const TrackGeometry g = BuildTrack(l);
  // interior curvature of the spline through points every 5 m on R 400
  // (its natural ends have zero curvature, so stay away from them)
  const std::size_t mid = g.s.size() / 2;
  EXPECT_NEAR(g.curvature[mid], 1.0 / 400.0, 1e-6);
  EXPECT_NEAR(g.widening[mid], 0.010, 1e-12);
  EXPECT_NEAR(g.cant_right[mid], 0.1, 1e-12);
  EXPECT_NEAR(g.cant_left[mid], 0.0, 1e-12);
  EXPECT_NEAR(g.z[mid], 0.001 * g.s[mid] / 5.0, 1e-4);
}

TEST(MeasuredTrack, NonMonotonicPointsAreRejected) {
  const auto p = Temp("backwards.txt");
  WriteMeasured(p, 400.0, 20, true);
  try {
    ReadMeasuredTrack(p, 1.52);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 13: points are not monotonic"), std::string::npos) << e.what();
  }
}

// Values the fuzzing found going into the track file: each refused on its
// line with the field and the range named
TEST(MeasuredTrack, AbsurdFieldsAreRefusedOnTheirLine) {
  const auto p = Temp("absurd.txt");
  auto error = [&](const std::string& z, const std::string& tw, const std::string& dz) {
    std::ofstream f(p);
    f << "N0\tX\tY\tZ\tMark\tTW\tDZ\tSide\n";
    for (int i = 0; i < 4; ++i)
      f << i << "\t" << 5.0 * i << "\t0\t" << (i == 2 ? z : "0") << "\tm\t" << (i == 2 ? tw : "1435") << "\t"
        << (i == 2 ? dz : "0") << "\tLeft\n";
    f.close();
    try {
      ReadMeasuredTrack(p, 1.435);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("0", "1435", "0"), "");
  for (const char* bad : {"nan", "inf"})
    EXPECT_NE(error(bad, "1435", "0").find("line 4: field 4 is not finite"), std::string::npos) << bad;
  EXPECT_NE(error("1e300", "1435", "0").find("line 4: Z = 1e+300 m is beyond 1e+07 m"), std::string::npos);
  EXPECT_NE(error("0", "-1435", "0").find("line 4: TW (track width) = -1435 mm is not within -20 .. +50 mm"),
            std::string::npos);
  EXPECT_NE(error("0", "1435", "5000").find("line 4: DZ (cant) = 5000 mm is beyond 300 mm"), std::string::npos);
}

TEST(LayoutFile, PointsBeyondAnyTrackAreRefused) {
  TrackLayout l;
  PointSection far;
  far.x = {0.0, 1e300};
  far.y = {0.0, 1e300};
  l.horizontal = {far};
  EXPECT_THROW(BuildTrack(l), std::invalid_argument);
  TangentSection tangent;
  tangent.length = 100.0;
  l.horizontal = {tangent};
  VerticalPointSection v;
  v.s = {0.0, 1e300};
  v.z = {0.0, 1e300};
  l.vertical = {v};
  try {
    BuildTrack(l);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vertical section 1"), std::string::npos) << e.what();
  }
}

TEST(QuickForms, CurveSCurveAndSwitch) {
  const auto c = ParseQuickCurve("r=600,h=0.1,p1=80,s=200,side=left,dy=0.005");
  ASSERT_EQ(c.size(), 3u);
  const auto& cs = std::get<CurveSection>(c[1]);
  EXPECT_FALSE(cs.right);
  EXPECT_EQ(*cs.widening, 0.005);
  EXPECT_EQ(cs.exit, 80.0);
  EXPECT_EQ(ParseQuickSCurve("p11=70,s1=150,r1=300,p21=50,s2=140,r2=330").size(), 5u);
  EXPECT_TRUE(std::get<SwitchSection>(ParseQuickSwitch("preset=r65-1/11,trailing,left")[1]).left);
  EXPECT_THROW(ParseQuickCurve("h=0.1"), InputError);  // no radius
  EXPECT_THROW(ParseQuickCurve("r=600,colour=red"), InputError);
  EXPECT_THROW(ParseQuickSwitch("preset=r99"), InputError);
}

TEST(TrackFile, RoundTripAndChecks) {
  TrackLayout l;
  l.horizontal = ParseQuickCurve("r=500,h=0.08,p1=40,s=50");
  const TrackGeometry g = BuildTrack(l);
  TrackFileData f = ToTrackFile(g);
  const auto p = Temp("track.h5");
  WriteTrackFile(p, f);
  const TrackFileData back = ReadTrackFile(p);
  EXPECT_EQ(back.cant_left, g.cant_left);
  // the curves' table: the one curve, 500 m right with 80 mm of cant
  ASSERT_EQ(back.curve_radius.size(), 1u);
  EXPECT_NEAR(back.curve_radius[0], 500.0, 1e-9);
  EXPECT_NEAR(back.curve_cant[0], 0.08, 1e-12);
  EXPECT_EQ(back.curve_right[0], 1.0);
  EXPECT_NE(back.sections.find("curve at "), std::string::npos) << back.sections;
  EXPECT_TRUE(back.kink_s.empty());
  f.y.pop_back();  // wrong length
  WriteTrackFile(p, f);
  try {
    ReadTrackFile(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dataset /y"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flange::tracks
