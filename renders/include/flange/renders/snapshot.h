// Off-screen 3D snapshots of a run (§1.4.3.2) with OSMesa (no display
// needed): rails swept from their profile along the track near the vehicle
// (curvature and cant from the run, irregularities optionally exaggerated),
// sleepers, wheelsets revolved from their wheel profile, bogie frames and
// the car body as shaded boxes, contact-force vectors, at the state of one
// output time, with a time and speed overlay. PNG output, optionally
// supersampled (anti-aliased).
#pragma once
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace flange::renders {

// One rigid body at the snapshot time: nominal position in the vehicle
// frame (x ahead, y left, z above rail top, m) and its motion relative to
// the track frame at its arc length (m, rad).
struct BodyState {
  std::string name;
  bool wheelset = false;
  std::array<double, 3> nominal{}, displacement{}, rotation{};  // x y z; roll pitch yaw
  double s = 0;                                                 // arc length of its frame (m)
  std::array<double, 3> size{};  // box length, width, height (m); 0: a default by its role
  std::string vehicle;           // a train's vehicle it belongs to ("": the run's one vehicle)
};

// A force of the rail on a wheel at its contact point: where (track frame at
// arc length s: y left, z up from the rail top plane, m) and the force's
// components along the track frame's x, y, z (N).
struct ContactForce {
  int rail = 0;  // 0 left, 1 right: the point moves with that rail's drawn irregularity
  double s = 0;
  std::array<double, 3> point{}, force_normal{}, force_creep{};
};

// Irregularities of one rail along the track (m, + left and + up), linear
// between samples at increasing s and zero outside them.
struct RailOffsets {
  std::vector<double> s, lateral, vertical;
};

// The track near the vehicle: curvature (1/m) and cant angle (rad) at
// increasing arc lengths, interpolated linearly and held beyond the ends.
struct TrackSamples {
  std::vector<double> s, curvature, cant;
  double rail_distance = 1.5;  // between the rail heads' centres (m)
};

struct SnapshotScene {
  std::vector<BodyState> bodies;
  TrackSamples track;
  std::vector<double> rail_y_mm, rail_z_mm;    // rail profile (left rail; mirrored for the right)
  std::vector<double> wheel_y_mm, wheel_z_mm;  // wheel profile (z down is a larger radius)
  double r0 = 0.46, running_circles = 1.5;     // m
  double time = 0, speed = 0;                  // for the overlay
  std::string caption;                         // the overlay's text instead of time and speed when not empty
  std::vector<ContactForce> contacts;          // drawn when SnapshotOptions::force_scale > 0
  std::array<RailOffsets, 2> irregularities;   // left, right rail; drawn times SnapshotOptions::exaggerate
};

// The presets look at the focus body; kExplicit from SnapshotOptions::eye to
// ::target.
enum class Camera { kSide, kFront, kBird, kFollow, kExplicit };
// "side", "front", "bird", "follow"; throws std::invalid_argument otherwise
Camera CameraFromName(const std::string& name);

struct SnapshotOptions {
  int width = 1920, height = 1080;
  Camera camera = Camera::kSide;
  bool overlay = true;
  // the body the camera looks at (name); empty: the car body (the non-wheelset
  // body nearest the vehicle's centre)
  std::string focus;
  // kExplicit: eye and target in the focus body's track frame (x ahead along
  // the track from the body, y left, z up from the rail top plane, m)
  std::array<double, 3> eye{-20.0, -12.0, 6.0}, target{0.0, 0.0, 1.0};
  double force_scale = 0;  // m per N of the contact-force arrows; 0 leaves them out
  double exaggerate = 1;   // factor on the rails' irregularities (0 draws them ideal)
};

// Keeps the OSMesa context and the buffer: a sequence of frames reuses them.
// antialias N renders N x N samples per pixel and averages them (1 .. 4).
class SnapshotRenderer {
 public:
  SnapshotRenderer(int width, int height, int antialias = 1);
  ~SnapshotRenderer();
  SnapshotRenderer(const SnapshotRenderer&) = delete;
  SnapshotRenderer& operator=(const SnapshotRenderer&) = delete;
  // Renders and writes a PNG (beside, then renamed).
  void Render(const SnapshotScene& scene, const SnapshotOptions& options, const std::filesystem::path& png);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flange::renders
