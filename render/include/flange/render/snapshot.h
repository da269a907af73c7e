// Off-screen 3D snapshots of a run (§1.4.3.2) with OSMesa (no display
// needed): rails swept from their profile along the track near the vehicle
// (curvature and cant from the run), sleepers, wheelsets revolved from their
// wheel profile, bogie frames and the car body as shaded boxes, at the state
// of one output time, with a time and speed overlay. PNG output.
#pragma once
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace flange::render {

// One rigid body at the snapshot time: nominal position in the vehicle
// frame (x ahead, y left, z above rail top, m) and its motion relative to
// the track frame at its arc length (m, rad).
struct BodyState {
  std::string name;
  bool wheelset = false;
  std::array<double, 3> nominal{}, displacement{}, rotation{};  // x y z; roll pitch yaw
  double s = 0;                       // arc length of its frame (m)
};

// The track near the vehicle: curvature (1/m) and cant angle (rad) at
// increasing arc lengths, interpolated linearly and held beyond the ends.
struct TrackSamples {
  std::vector<double> s, curvature, cant;
  double rail_distance = 1.5;         // between the rail heads' centres (m)
};

struct SnapshotScene {
  std::vector<BodyState> bodies;
  TrackSamples track;
  std::vector<double> rail_y_mm, rail_z_mm;    // rail profile (left rail; mirrored for the right)
  std::vector<double> wheel_y_mm, wheel_z_mm;  // wheel profile (z down is a larger radius)
  double r0 = 0.46, running_circles = 1.5;     // m
  double time = 0, speed = 0;                  // for the overlay
};

enum class Camera { kSide, kFront, kBird, kFollow };
// "side", "front", "bird", "follow"; throws std::invalid_argument otherwise
Camera CameraFromName(const std::string& name);

struct SnapshotOptions {
  int width = 1920, height = 1080;
  Camera camera = Camera::kSide;
  bool overlay = true;
};

// Keeps the OSMesa context and the buffer: a sequence of frames reuses them.
class SnapshotRenderer {
 public:
  SnapshotRenderer(int width, int height);
  ~SnapshotRenderer();
  SnapshotRenderer(const SnapshotRenderer&) = delete;
  SnapshotRenderer& operator=(const SnapshotRenderer&) = delete;
  // Renders and writes a PNG (beside, then renamed).
  void Render(const SnapshotScene& scene, const SnapshotOptions& options, const std::filesystem::path& png);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flange::render
