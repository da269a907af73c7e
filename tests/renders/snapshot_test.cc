// Tests for render/snapshot: off-screen OSMesa snapshots checked by
// content (size, ink, the car body's colour where the side camera must see
// it, the sky above), byte-identical repeats with a reused context, and a
// golden image of the standard scene within a tolerance.
#include "flange/renders/snapshot.h"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

namespace flange::renders {
namespace {
namespace fs = std::filesystem;

fs::path Out(const std::string& name) {
  return fs::temp_directory_path() / ("flange_snap_" + std::to_string(::getpid()) + "_" + name);
}

// A standard scene: a car body, two bogies and four wheelsets at rest in
// their nominal places on a left curve of R 600 m with 100 mm cant, a
// trapezoid rail head and a coned wheel with a flange (simple shapes, so the
// golden image does not depend on the profile generators)
SnapshotScene Standard() {
  SnapshotScene s;
  auto add = [&](const std::string& name, bool ws, double x, double z) {
    BodyState b;
    b.name = name;
    b.wheelset = ws;
    b.nominal = {x, 0.0, z};
    b.s = 100.0 + x;
    s.bodies.push_back(b);
  };
  add("car body", false, 0.0, 1.8);
  for (double xb : {9.5, -9.5}) {
    add("bogie", false, xb, 0.6);
    add("wheelset", true, xb + 1.28, 0.46);
    add("wheelset", true, xb - 1.28, 0.46);
  }
  s.track.s = {80.0, 120.0};
  s.track.curvature = {1.0 / 600.0, 1.0 / 600.0};
  s.track.cant = {0.1 / 1.5, 0.1 / 1.5};
  s.rail_y_mm = {-36.0, -35.0, -30.0, 30.0, 35.0, 36.0};
  s.rail_z_mm = {-172.0, -14.0, 0.0, 0.0, -14.0, -172.0};
  s.wheel_y_mm = {-60.0, 0.0, 30.0, 35.0, 40.0};
  s.wheel_z_mm = {3.0, 0.0, -2.0, -28.0, -20.0};
  s.time = 1.5;
  s.speed = 30.0;
  return s;
}

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* At(int x, int y) const { return &rgb[3 * (static_cast<std::size_t>(y) * w + x)]; }
};

Image Read(const fs::path& p) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(p.c_str());
  Image im;
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) return im;
  im.w = cairo_image_surface_get_width(s);
  im.h = cairo_image_surface_get_height(s);
  const unsigned char* d = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x)
      for (int c = 2; c >= 0; --c) im.rgb.push_back(d[y * stride + 4 * x + c]);  // BGRA in memory
  cairo_surface_destroy(s);
  return im;
}

std::string Bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(Snapshot, SideViewShowsTheCarBodyOverTheTrackUnderTheSky) {
  SnapshotRenderer r(640, 360);
  SnapshotOptions o;
  o.width = 640;
  o.height = 360;
  o.overlay = false;
  const fs::path p = Out("side.png");
  r.Render(Standard(), o, p);
  const Image im = Read(p);
  ASSERT_EQ(im.w, 640);
  ASSERT_EQ(im.h, 360);
  // the side camera looks at the car body's centre: red there
  const unsigned char* c = im.At(320, 180);
  EXPECT_GT(c[0], 150);
  EXPECT_LT(c[1], 110);
  EXPECT_LT(c[2], 110);
  // sky (light blue) near the top
  const unsigned char* sky = im.At(320, 10);
  EXPECT_GT(sky[2], 200);
  EXPECT_GT(sky[2], sky[0]);
  // the scene covers a good part of the frame and is not just one colour
  long other = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      const unsigned char* q = im.At(x, y);
      if (std::abs(q[0] - sky[0]) + std::abs(q[1] - sky[1]) + std::abs(q[2] - sky[2]) > 30) ++other;
    }
  const double fraction = static_cast<double>(other) / (640.0 * 360.0);
  EXPECT_GT(fraction, 0.2);
  EXPECT_LT(fraction, 0.95);
  fs::remove(p);
}

TEST(Snapshot, SameSceneSameImageWithTheContextReused) {
  SnapshotRenderer r(320, 180);
  SnapshotOptions o;
  o.width = 320;
  o.height = 180;
  o.camera = Camera::kBird;
  const fs::path a = Out("a.png"), b = Out("b.png");
  r.Render(Standard(), o, a);
  SnapshotScene moved = Standard();
  moved.bodies[0].displacement[1] = 0.05;  // another frame in between
  r.Render(moved, o, b);
  r.Render(Standard(), o, b);
  EXPECT_TRUE(Bytes(a) == Bytes(b));
  fs::remove(a);
  fs::remove(b);
}

TEST(Snapshot, StandardSceneMatchesItsGoldenImage) {
  // tests/renders/data/standard_side.png was rendered by this code (llvmpipe);
  // a mean difference of 2 levels per channel allows for rasteriser details
  SnapshotRenderer r(320, 180);
  SnapshotOptions o;
  o.width = 320;
  o.height = 180;
  const fs::path p = Out("golden.png");
  r.Render(Standard(), o, p);
  const fs::path golden_file = fs::path(FLANGE_SOURCE_DIR) / "tests/renders/data/standard_side.png";
  // FLANGE_WRITE_GOLDEN=1 renews the golden image after a deliberate change
  if (std::getenv("FLANGE_WRITE_GOLDEN")) fs::copy_file(p, golden_file, fs::copy_options::overwrite_existing);
  const Image got = Read(p), golden = Read(golden_file);
  ASSERT_EQ(golden.w, 320) << "golden image missing";
  ASSERT_EQ(got.rgb.size(), golden.rgb.size());
  double diff = 0.0;
  for (std::size_t i = 0; i < got.rgb.size(); ++i) diff += std::abs(static_cast<int>(got.rgb[i]) - golden.rgb[i]);
  EXPECT_LT(diff / static_cast<double>(got.rgb.size()), 2.0);
  fs::remove(p);
}

// pixels whose colour is within `tolerance` (sum over channels) of rgb
long CountColour(const Image& im, int r, int g, int b, int tolerance) {
  long n = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      const unsigned char* q = im.At(x, y);
      if (std::abs(q[0] - r) + std::abs(q[1] - g) + std::abs(q[2] - b) <= tolerance) ++n;
    }
  return n;
}

Image RenderToImage(const SnapshotScene& scene, SnapshotOptions o, int antialias = 1) {
  SnapshotRenderer r(o.width, o.height, antialias);
  o.overlay = false;
  const fs::path p = Out("case.png");
  r.Render(scene, o, p);
  Image im = Read(p);
  fs::remove(p);
  return im;
}

SnapshotOptions Small(Camera camera) {
  SnapshotOptions o;
  o.width = 320;
  o.height = 180;
  o.camera = camera;
  return o;
}

TEST(Snapshot, AntialiasingAveragesSamplesOfTheSameScene) {
  // 3 x 3 samples: the same picture (mean difference a few levels, only at
  // edges) with blended edge pixels, so many more distinct colours
  const Image one = RenderToImage(Standard(), Small(Camera::kSide), 1);
  const Image three = RenderToImage(Standard(), Small(Camera::kSide), 3);
  ASSERT_EQ(three.w, 320);
  ASSERT_EQ(three.h, 180);
  double diff = 0.0;
  for (std::size_t i = 0; i < one.rgb.size(); ++i) diff += std::abs(static_cast<int>(one.rgb[i]) - three.rgb[i]);
  EXPECT_LT(diff / static_cast<double>(one.rgb.size()), 6.0);
  auto distinct = [](const Image& im) {
    std::set<int> colours;
    for (std::size_t i = 0; i + 2 < im.rgb.size(); i += 3)
      colours.insert((im.rgb[i] << 16) | (im.rgb[i + 1] << 8) | im.rgb[i + 2]);
    return colours.size();
  };
  EXPECT_GT(distinct(three), 2 * distinct(one));
  EXPECT_THROW(SnapshotRenderer(320, 180, 5), std::invalid_argument);
}

TEST(Snapshot, ContactForceArrowsAppearOnlyWhenAsked) {
  // a 60 kN wheel load on the front left wheel, 0.6 m long at 1e-5 m/N, in
  // the arrows' orange (242, 158, 0); none of it in the scene without them
  SnapshotScene scene = Standard();
  ContactForce f;
  f.rail = 0;
  f.s = scene.bodies[2].s;  // the front wheelset
  f.point = {0.0, 0.75, 0.0};
  f.force_normal = {0.0, 0.0, 6e4};
  f.force_creep = {0.0, 8e3, 0.0};
  scene.contacts = {f};
  SnapshotOptions o = Small(Camera::kFront);
  const long without = CountColour(RenderToImage(scene, o), 242, 158, 0, 30);
  o.force_scale = 1e-5;
  const Image with = RenderToImage(scene, o);
  EXPECT_EQ(without, 0);
  EXPECT_GT(CountColour(with, 242, 158, 0, 30), 20);
  EXPECT_GT(CountColour(with, 0, 115, 178, 30), 3);  // the creep force in blue
}

TEST(Snapshot, ExaggeratedIrregularitiesMoveOnlyTheirRail) {
  // the left rail 10 mm to the left everywhere: drawn 30 times, the front
  // camera (looking back, so left is on the image's right) sees changes
  // on the image's right half only; factor 0 draws the ideal rails
  SnapshotScene scene = Standard();
  scene.irregularities[0].s = {0.0, 300.0};
  scene.irregularities[0].lateral = {0.01, 0.01};
  scene.irregularities[0].vertical = {0.0, 0.0};
  SnapshotOptions o = Small(Camera::kFront);
  o.exaggerate = 0.0;
  const Image ideal = RenderToImage(scene, o), plain = RenderToImage(Standard(), o);
  EXPECT_TRUE(ideal.rgb == plain.rgb);
  o.exaggerate = 30.0;
  const Image moved = RenderToImage(scene, o);
  long left_half = 0, right_half = 0;
  for (int y = 0; y < moved.h; ++y)
    for (int x = 0; x < moved.w; ++x) {
      const unsigned char *a = moved.At(x, y), *b = ideal.At(x, y);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 30)
        ++(x < moved.w / 2 ? left_half : right_half);
    }
  EXPECT_GT(right_half, 200);
  EXPECT_LT(left_half, right_half / 20);
}

TEST(Snapshot, ExplicitCameraAndFocusBody) {
  // an eye 15 m to the right of the car body at its height, looking at it:
  // red in the middle; focused on the front bogie, the side preset sees the
  // bogie's grey-blue (56, 66, 77 lit) instead of the car body's red
  SnapshotOptions o = Small(Camera::kExplicit);
  o.eye = {0.0, -15.0, 1.8};
  o.target = {0.0, 0.0, 1.8};
  const Image at_car = RenderToImage(Standard(), o);
  const unsigned char* c = at_car.At(160, 90);
  EXPECT_GT(c[0], 150);
  EXPECT_LT(c[1], 110);
  SnapshotScene scene = Standard();
  scene.bodies[1].name = "front bogie";
  SnapshotOptions f = Small(Camera::kSide);
  f.focus = "front bogie";
  const Image at_bogie = RenderToImage(scene, f);
  const unsigned char* b = at_bogie.At(160, 90);
  EXPECT_LT(b[0], 120);
  EXPECT_GT(b[2], b[0]);
  f.focus = "no such body";
  EXPECT_THROW(RenderToImage(scene, f), std::invalid_argument);
  o.eye = o.target;
  EXPECT_THROW(RenderToImage(Standard(), o), std::invalid_argument);
}

TEST(Snapshot, BodySizesFromTheVehicleReplaceTheDefaults) {
  // a 10 m car body covers well under half the red of the default one
  // (19 m bogie centres + 5 m - 3 m = 21 m long)
  SnapshotScene scene = Standard();
  const long full = CountColour(RenderToImage(scene, Small(Camera::kSide)), 200, 56, 41, 90);
  scene.bodies[0].size = {10.0, 2.8, 2.6};
  const long short_body = CountColour(RenderToImage(scene, Small(Camera::kSide)), 200, 56, 41, 90);
  EXPECT_GT(full, 1000);
  EXPECT_LT(static_cast<double>(short_body), 0.6 * static_cast<double>(full));
  EXPECT_GT(static_cast<double>(short_body), 0.3 * static_cast<double>(full));
}

TEST(Snapshot, RefusesBadSizesAndCameras) {
  EXPECT_THROW(SnapshotRenderer(10, 10), std::invalid_argument);
  EXPECT_THROW(CameraFromName("drone"), std::invalid_argument);
  SnapshotRenderer r(100, 100);
  SnapshotOptions o;  // 1920 x 1080: not this renderer's size
  EXPECT_THROW(r.Render(Standard(), o, Out("x.png")), std::invalid_argument);
  EXPECT_FALSE(fs::exists(Out("x.png")));
}

}  // namespace
}  // namespace flange::renders
