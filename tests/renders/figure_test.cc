// Tests for render/figure: figures checked by content (size, ink, the
// curves' colours where the axes put them), byte-identical repeats, ticks,
// and refusals that leave no file behind.
#include "flange/renders/figure.h"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace flange::renders {
namespace {
namespace fs = std::filesystem;

fs::path Dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d =
      fs::temp_directory_path() / ("flange_fig_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string Bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// two horizontal lines: y = 1 (first palette colour) and y = -1 (second)
std::vector<Panel> TwoLines() {
  Panel p;
  p.x_label = "time (s)";
  p.y_label = "(m)";
  p.series.push_back({"upper", {0.0, 10.0}, {1.0, 1.0}});
  p.series.push_back({"lower", {0.0, 10.0}, {-1.0, -1.0}});
  return {p};
}

TEST(Figure, PngHasItsSizeInkAndTheCurvesWhereTheAxesPutThem) {
  const fs::path out = Dir() / "f.png";
  FigureOptions o;
  o.width = 800;
  o.height = 500;
  WriteFigure(out, o, TwoLines());
  cairo_surface_t* s = cairo_image_surface_create_from_png(out.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_image_surface_get_width(s), 800);
  ASSERT_EQ(cairo_image_surface_get_height(s), 500);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  auto rgb = [&](int x, int y, int c) { return data[y * stride + 4 * x + (2 - c)]; };  // BGRA in memory
  long ink = 0;
  for (int y = 0; y < 500; ++y)
    for (int x = 0; x < 800; ++x)
      if (rgb(x, y, 0) < 200 || rgb(x, y, 1) < 200 || rgb(x, y, 2) < 200) ++ink;
  const double fraction = static_cast<double>(ink) / (800.0 * 500.0);
  EXPECT_GT(fraction, 0.01);  // axes, labels, two curves
  EXPECT_LT(fraction, 0.2);   // mostly white
  // down the middle column: the blue curve (0, 114, 178) above the
  // vermilion one (213, 94, 0), the y range padded symmetrically about 0
  int blue = -1, vermilion = -1;
  for (int y = 0; y < 500; ++y) {
    if (blue < 0 && rgb(300, y, 2) > 150 && rgb(300, y, 0) < 60) blue = y;
    if (vermilion < 0 && rgb(300, y, 0) > 180 && rgb(300, y, 2) < 60) vermilion = y;
  }
  ASSERT_GE(blue, 0);
  ASSERT_GE(vermilion, 0);
  EXPECT_LT(blue, vermilion);
  cairo_surface_destroy(s);
}

TEST(Figure, MarkersFillSquaresWithoutJoiningThePoints) {
  // two marker points at x = 0 and x = 10 on y = 0: the blue fills a square
  // at each end and leaves the middle column white (a line would cross it)
  Panel p;
  p.x_label = "x (m)";
  p.y_label = "y (m)";
  Series dots{"points", {0.0, 10.0}, {0.0, 0.0}};
  dots.markers = 1.0;
  p.series = {dots, {"reference", {0.0, 10.0}, {1.0, 1.0}}};
  const fs::path out = Dir() / "m.png";
  FigureOptions o;
  o.width = 800;
  o.height = 500;
  WriteFigure(out, o, {p});
  cairo_surface_t* s = cairo_image_surface_create_from_png(out.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  auto blue = [&](int x, int y) { return data[y * stride + 4 * x] > 150 && data[y * stride + 4 * x + 2] < 60; };
  long left = 0, middle = 0;
  for (int y = 0; y < 500; ++y)
    for (int x = 0; x < 800; ++x) {
      if (!blue(x, y)) continue;
      if (x < 200) ++left;
      if (x > 350 && x < 450) ++middle;
    }
  EXPECT_GT(left, 40);  // a square of about 13 x 13 pixels, less what the axes clip
  EXPECT_EQ(middle, 0);
  cairo_surface_destroy(s);
}

TEST(Figure, SameInputSameBytes) {
  for (const char* ext : {".png", ".svg", ".pdf"}) {
    const fs::path a = Dir() / (std::string("a") + ext), b = Dir() / (std::string("b") + ext);
    WriteFigure(a, {}, TwoLines());
    WriteFigure(b, {}, TwoLines());
    EXPECT_TRUE(Bytes(a) == Bytes(b)) << ext;
    EXPECT_GT(fs::file_size(a), 1000u) << ext;
  }
}

TEST(Figure, RefusesBadInputAndLeavesNoFile) {
  const fs::path d = Dir();
  EXPECT_THROW(WriteFigure(d / "f.bmp", {}, TwoLines()), std::invalid_argument);
  Panel empty;
  EXPECT_THROW(WriteFigure(d / "f.png", {}, {empty}), std::invalid_argument);
  Panel nan;
  nan.series.push_back({"nan", {0.0, 1.0}, {std::nan(""), std::nan("")}});
  EXPECT_THROW(WriteFigure(d / "g.svg", {}, {nan}), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(NiceTicks, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  const std::vector<double> a = NiceTicks(0.0, 1.0, 5);
  ASSERT_EQ(a.size(), 6u);
  EXPECT_NEAR(a[1] - a[0], 0.2, 1e-15);
  const std::vector<double> b = NiceTicks(-3.7, 12.1, 6);
  EXPECT_NEAR(b[1] - b[0], 2.0, 1e-12);
  EXPECT_NEAR(b.front(), -2.0, 1e-12);
  EXPECT_NEAR(b.back(), 12.0, 1e-12);
  EXPECT_TRUE(NiceTicks(1.0, 1.0, 5).empty());
}

// tick labels divided by 10^e: the unit gets its SI prefix where one fits
TEST(ScaledLabel, PrefixesTheUnitOrNamesThePowerOfTen) {
  EXPECT_EQ(ScaledLabel("lateral displacement (m)", 0), "lateral displacement (m)");
  EXPECT_EQ(ScaledLabel("lateral displacement (m)", -3), "lateral displacement (mm)");
  EXPECT_EQ(ScaledLabel("vertical force Q (N)", 3), "vertical force Q (kN)");
  EXPECT_EQ(ScaledLabel("pressure (Pa)", 9), "pressure (GPa)");
  EXPECT_EQ(ScaledLabel("acceleration (m/s^2)", -3), "acceleration (mm/s^2)");
  EXPECT_EQ(ScaledLabel("moment (N m)", 3), "moment (kN m)");
  // a prefix on m^2 would square: the power of ten is named instead
  EXPECT_EQ(ScaledLabel("area (m^2)", -6), "area (×10⁻⁶ m^2)");
  EXPECT_EQ(ScaledLabel("spin (1/m)", -3), "spin (×10⁻³ 1/m)");
  EXPECT_EQ(ScaledLabel("Y/Q", -3), "Y/Q (×10⁻³)");
}

}  // namespace
}  // namespace flange::renders
