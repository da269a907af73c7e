#include "flange/renders/snapshot.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace flange::renders {
namespace {

struct V3 {
  double x = 0, y = 0, z = 0;
  V3 operator+(const V3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  V3 operator-(const V3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  V3 operator*(double k) const { return {k * x, k * y, k * z}; }
  double dot(const V3& o) const { return x * o.x + y * o.y + z * o.z; }
  V3 cross(const V3& o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
  V3 unit() const {
    const double n = std::sqrt(dot(*this));
    return n > 0 ? *this * (1.0 / n) : *this;
  }
};

// A frame: origin and the images of x, y, z.
struct Frame {
  V3 o, ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
  V3 At(const V3& p) const { return o + ex * p.x + ey * p.y + ez * p.z; }
  V3 Dir(const V3& d) const { return ex * d.x + ey * d.y + ez * d.z; }
};

double Interp(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (x.empty()) return 0.0;
  if (v <= x.front()) return y.front();
  if (v >= x.back()) return y.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin()) - 1;
  return y[i] + (y[i + 1] - y[i]) * (v - x[i]) / (x[i + 1] - x[i]);
}

// The track near s0 in a world frame with X along the track at s0: heading
// from the curvature, positions by the midpoint rule, cant about the
// centre line at rail level.
class LocalTrack {
 public:
  LocalTrack(const TrackSamples& t, double s0, double half) : t_(t), s0_(s0), step_(0.1) {
    const int n = static_cast<int>(std::ceil(half / step_));
    // integrate both ways from s0
    heading_.assign(static_cast<std::size_t>(2 * n + 1), 0.0);
    xy_.assign(static_cast<std::size_t>(2 * n + 1), V3{});
    for (int dir : {1, -1})
      for (int k = 1; k <= n; ++k) {
        const std::size_t i = static_cast<std::size_t>(n + dir * k), j = static_cast<std::size_t>(n + dir * (k - 1));
        const double sm = s0 + dir * (k - 0.5) * step_;
        heading_[i] = heading_[j] + dir * step_ * Interp(t.s, t.curvature, sm);
        const double hm = 0.5 * (heading_[i] + heading_[j]);
        xy_[i] = xy_[j] + V3{std::cos(hm), std::sin(hm), 0.0} * (dir * step_);
      }
    n_ = n;
  }
  Frame At(double s) const {
    const double u = std::clamp((s - s0_) / step_ + n_, 0.0, 2.0 * n_ - 1e-9);
    const std::size_t i = static_cast<std::size_t>(u);
    const double a = u - static_cast<double>(i);
    const double h = (1 - a) * heading_[i] + a * heading_[i + 1];
    const double phi = Interp(t_.s, t_.cant, s);
    Frame f;
    f.o = xy_[i] * (1 - a) + xy_[i + 1] * a;
    const V3 tan{std::cos(h), std::sin(h), 0.0}, lat{-std::sin(h), std::cos(h), 0.0}, up{0, 0, 1};
    f.ex = tan;
    f.ey = lat * std::cos(phi) + up * std::sin(phi);
    f.ez = up * std::cos(phi) - lat * std::sin(phi);
    return f;
  }

 private:
  const TrackSamples& t_;
  double s0_, step_;
  int n_ = 0;
  std::vector<double> heading_;
  std::vector<V3> xy_;
};

// rotation of a body by roll, pitch, yaw (x, y, z) in its track frame
Frame BodyFrame(const Frame& track, const BodyState& b) {
  const double cr = std::cos(b.rotation[0]), sr = std::sin(b.rotation[0]), cp = std::cos(b.rotation[1]),
               sp = std::sin(b.rotation[1]), cy = std::cos(b.rotation[2]), sy = std::sin(b.rotation[2]);
  // R = Rz(yaw) Ry(pitch) Rx(roll), columns
  const V3 c0{cy * cp, sy * cp, -sp}, c1{cy * sp * sr - sy * cr, sy * sp * sr + cy * cr, cp * sr},
      c2{cy * sp * cr + sy * sr, sy * sp * cr - cy * sr, cp * cr};
  Frame f;
  f.o = track.At({0.0, b.nominal[1] + b.displacement[1], b.nominal[2] + b.displacement[2]});
  f.ex = track.Dir(c0);
  f.ey = track.Dir(c1);
  f.ez = track.Dir(c2);
  return f;
}

void Colour(double r, double g, double b) { glColor3d(r, g, b); }
void Vertex(const V3& p) { glVertex3d(p.x, p.y, p.z); }
void Normal(const V3& n) { glNormal3d(n.x, n.y, n.z); }

void Box(const Frame& f, const V3& centre, const V3& half) {
  const V3 c = centre;
  const V3 ax[3] = {{half.x, 0, 0}, {0, half.y, 0}, {0, 0, half.z}};
  glBegin(GL_QUADS);
  for (int a = 0; a < 3; ++a)
    for (int sgn : {1, -1}) {
      const V3 n = ax[a] * sgn, u = ax[(a + 1) % 3], v = ax[(a + 2) % 3];
      Normal(f.Dir(n).unit());
      Vertex(f.At(c + n - u - v));
      Vertex(f.At(c + n + u * sgn - v * sgn));
      Vertex(f.At(c + n + u + v));
      Vertex(f.At(c + n - u * sgn + v * sgn));
    }
  glEnd();
}

// A profile revolved about the wheelset axle (its y axis): radius r0 - z
void Wheel(const Frame& ws, const std::vector<double>& y_mm, const std::vector<double>& z_mm, double r0, double y0,
           double mirror) {
  constexpr int kSegments = 48;
  for (std::size_t i = 0; i + 1 < y_mm.size(); ++i) {
    const double ya = y0 + mirror * y_mm[i] * 1e-3, yb = y0 + mirror * y_mm[i + 1] * 1e-3;
    const double ra = r0 - z_mm[i] * 1e-3, rb = r0 - z_mm[i + 1] * 1e-3;
    glBegin(GL_QUAD_STRIP);
    for (int k = 0; k <= kSegments; ++k) {
      const double a = 2.0 * M_PI * k / kSegments, s = std::sin(a), c = std::cos(a);
      // normal of the conical strip, in the (radial, axial) plane
      const double dr = rb - ra, dyy = yb - ya;
      const V3 radial{s, 0, c};
      const V3 n = (radial * dyy + V3{0, 1, 0} * (-dr)).unit() * (mirror * (dyy >= 0 ? 1.0 : -1.0) * mirror);
      Normal(ws.Dir(n));
      Vertex(ws.At({ra * s, ya, ra * c}));
      Vertex(ws.At({rb * s, yb, rb * c}));
    }
    glEnd();
  }
}

// the wheel's disc at one lateral station, as a fan about the axle
void Disc(const Frame& ws, double y, double radius, double inner, double normal_y) {
  constexpr int kSegments = 48;
  glBegin(GL_QUAD_STRIP);
  Normal(ws.Dir({0, normal_y, 0}));
  for (int k = 0; k <= kSegments; ++k) {
    const double a = 2.0 * M_PI * k / kSegments, s = std::sin(a), c = std::cos(a);
    Vertex(ws.At({inner * s, y, inner * c}));
    Vertex(ws.At({radius * s, y, radius * c}));
  }
  glEnd();
}

// a rail's irregularity at s: linear between samples, zero outside them
std::array<double, 2> Offset(const RailOffsets& r, double s) {
  if (r.s.size() < 2 || s < r.s.front() || s > r.s.back()) return {0.0, 0.0};
  return {Interp(r.s, r.lateral, s), Interp(r.s, r.vertical, s)};
}

// an arrow drawn as lines, its head in the plane facing the camera
void Arrow(const V3& from, const V3& vector, const V3& eye) {
  const double len = std::sqrt(vector.dot(vector));
  if (len < 1e-6) return;
  const V3 tip = from + vector, u = vector * (1.0 / len);
  V3 side = u.cross(tip - eye).unit();
  const double head = std::min(0.25, 0.3 * len);
  glBegin(GL_LINES);
  Vertex(from);
  Vertex(tip);
  Vertex(tip);
  Vertex(tip - u * head + side * (0.5 * head));
  Vertex(tip);
  Vertex(tip - u * head - side * (0.5 * head));
  glEnd();
}

void LookAt(const V3& eye, const V3& target, double fov_deg, double aspect) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double near = 0.5, far = 400.0, top = near * std::tan(fov_deg * M_PI / 360.0);
  glFrustum(-top * aspect, top * aspect, -top, top, near, far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const V3 f = (target - eye).unit(), up{0, 0, 1};
  const V3 s = f.cross(up).unit(), u = s.cross(f);
  const GLdouble m[16] = {s.x, u.x, -f.x, 0, s.y, u.y, -f.y, 0, s.z, u.z, -f.z, 0, 0, 0, 0, 1};
  glMultMatrixd(m);
  glTranslated(-eye.x, -eye.y, -eye.z);
}

}  // namespace

Camera CameraFromName(const std::string& name) {
  if (name == "side") return Camera::kSide;
  if (name == "front") return Camera::kFront;
  if (name == "bird") return Camera::kBird;
  if (name == "follow") return Camera::kFollow;
  throw std::invalid_argument("camera: expected side, front, bird or follow, got '" + name + "'");
}

struct SnapshotRenderer::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
  int width = 0, height = 0, antialias = 1;
};

SnapshotRenderer::SnapshotRenderer(int width, int height, int antialias) : impl_(std::make_unique<Impl>()) {
  if (width < 64 || height < 64 || width > 8192 || height > 8192)
    throw std::invalid_argument("snapshot: size must be within 64 .. 8192 pixels");
  if (antialias < 1 || antialias > 4)
    throw std::invalid_argument("snapshot: antialias must be 1 .. 4 samples per pixel side");
  impl_->width = width;
  impl_->height = height;
  impl_->antialias = antialias;
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("snapshot: no OSMesa context");
  GLint max_w = 0, max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  if (width * antialias > max_w || height * antialias > max_h)
    throw std::invalid_argument("snapshot: " + std::to_string(width * antialias) + " x " +
                                std::to_string(height * antialias) + " samples exceed OSMesa's " +
                                std::to_string(max_w) + " x " + std::to_string(max_h) +
                                "; lower the size or the antialias");
  impl_->buffer.assign(static_cast<std::size_t>(width * antialias) * static_cast<std::size_t>(height * antialias) * 4,
                       0);
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width * antialias, height * antialias))
    throw std::runtime_error("snapshot: OSMesa could not bind its buffer");
}

SnapshotRenderer::~SnapshotRenderer() {
  if (impl_ && impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

namespace {

// What a snapshot frames: the car body (the non-wheelset body nearest the
// vehicle's centre, else the first body), the body the camera looks at,
// the vehicle's length and how much of the scene the presets show.
struct Framing {
  const BodyState* car = nullptr;
  // each vehicle's car body and its length (m): the run's one vehicle, or a train's each
  std::vector<std::pair<const BodyState*, double>> cars;
  const BodyState* focus = nullptr;
  double length = 0;  // m
  double framed = 0;  // m: the vehicle about the car body, else the body and a margin
  double centre = 0;  // m along the track from the focus to what the camera looks at (a train's middle)
};

Framing FrameScene(const SnapshotScene& scene, const SnapshotOptions& o) {
  Framing f;
  const BodyState* car = &scene.bodies.front();
  double xmin = 1e300, xmax = -1e300;
  for (const BodyState& b : scene.bodies) {
    xmin = std::min(xmin, b.nominal[0]);
    xmax = std::max(xmax, b.nominal[0]);
  }
  for (const BodyState& b : scene.bodies)
    if (!b.wheelset && (car->wheelset || std::abs(b.nominal[0]) < std::abs(car->nominal[0]) + 1e-9)) car = &b;
  const double length = std::max(4.0, xmax - xmin + 5.0);
  const BodyState* focus = car;
  if (!o.focus.empty()) {
    focus = nullptr;
    for (const BodyState& b : scene.bodies)
      if (b.name == o.focus) focus = &b;
    if (!focus) throw std::invalid_argument("snapshot: no body named '" + o.focus + "' in the scene");
  }
  // how much of the scene the presets frame: the vehicle about the car body, else the body and a margin
  const double framed = focus == car ? length : std::max(focus->size[0], focus->wheelset ? 1.0 : 3.5) + 3.0;
  f.car = car;
  f.focus = focus;
  f.length = length;
  f.framed = framed;
  // framing the vehicle: its middle, a train's too (0 for a symmetric vehicle)
  if (focus == car) f.centre = 0.5 * (xmin + xmax) - car->nominal[0];
  f.cars = {{car, length}};
  if (!car->vehicle.empty()) {
    // a train: each vehicle's car body (its non-wheelset body nearest its middle) and length
    f.cars.clear();
    std::vector<std::string> vehicles;
    for (const BodyState& b : scene.bodies)
      if (std::find(vehicles.begin(), vehicles.end(), b.vehicle) == vehicles.end()) vehicles.push_back(b.vehicle);
    for (const std::string& v : vehicles) {
      double lo = 1e300, hi = -1e300;
      for (const BodyState& b : scene.bodies)
        if (b.vehicle == v) lo = std::min(lo, b.nominal[0]), hi = std::max(hi, b.nominal[0]);
      const BodyState* own = nullptr;
      for (const BodyState& b : scene.bodies)
        if (b.vehicle == v && !b.wheelset &&
            (!own || std::abs(b.nominal[0] - 0.5 * (lo + hi)) < std::abs(own->nominal[0] - 0.5 * (lo + hi)) - 1e-9))
          own = &b;
      if (own) f.cars.push_back({own, std::max(4.0, hi - lo + 5.0)});
    }
  }
  return f;
}

// depth test, one light, two-sided lighting, the sky
void SetUpScene(int W, int H) {
  glViewport(0, 0, W, H);
  glClearColor(0.80f, 0.87f, 0.95f, 1.0f);  // sky
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glShadeModel(GL_SMOOTH);
  const GLfloat ambient[4] = {0.35f, 0.35f, 0.35f, 1.0f}, diffuse[4] = {0.75f, 0.75f, 0.72f, 1.0f};
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
}

// the camera's eye and target for the options' preset or explicit place
void PlaceCamera(const SnapshotOptions& o, const LocalTrack& track, const BodyState& focus, double framed, V3* eye_out,
                 V3* target_out) {
  const Frame focus_track = track.At(focus.s);
  const V3 c = BodyFrame(focus_track, focus).o;
  V3 eye, target = c;
  switch (o.camera) {
    case Camera::kSide:
      eye = c + V3{0.0, -0.9 * framed - 6.0, 1.0};
      break;
    case Camera::kFront:
      eye = track.At(focus.s + 0.5 * framed + 14.0).At({0.0, 0.0, 2.2});
      break;
    case Camera::kBird:
      eye = c + V3{-0.6 * framed, -0.7 * framed, 0.8 * framed};
      break;
    case Camera::kFollow:
      eye = track.At(focus.s - 0.5 * framed - 16.0).At({0.0, 0.0, 4.5});
      target = track.At(focus.s + 0.25 * framed).At({0.0, 0.0, 1.0});
      break;
    case Camera::kExplicit:
      eye = focus_track.At({o.eye[0], o.eye[1], o.eye[2]});
      target = focus_track.At({o.target[0], o.target[1], o.target[2]});
      if ((target - eye).dot(target - eye) < 1e-6)
        throw std::invalid_argument("snapshot: the eye and the target coincide");
      break;
  }
  *eye_out = eye;
  *target_out = target;
}

void DrawGround(const V3& c) {
  // the ground
  Colour(0.55, 0.60, 0.45);
  glBegin(GL_QUADS);
  Normal({0, 0, 1});
  for (const V3& p : {V3{-300, -300, -0.6}, V3{300, -300, -0.6}, V3{300, 300, -0.6}, V3{-300, 300, -0.6}})
    Vertex(c + p - V3{0, 0, c.z});
  glEnd();
}

// ballast bed and sleepers over s_from .. s_to (m)
void DrawTrackBed(const LocalTrack& track, double s_from, double s_to) {
  Colour(0.52, 0.49, 0.44);
  for (double s = s_from; s < s_to; s += 1.0) {
    const Frame a = track.At(s), b = track.At(s + 1.0);
    glBegin(GL_QUADS);
    Normal(a.ez);
    Vertex(a.At({0, -2.2, -0.32}));
    Vertex(b.At({0, -2.2, -0.32}));
    Vertex(b.At({0, 2.2, -0.32}));
    Vertex(a.At({0, 2.2, -0.32}));
    glEnd();
  }
  Colour(0.66, 0.63, 0.58);
  for (double s = std::ceil(s_from / 0.6) * 0.6; s < s_to; s += 0.6) Box(track.At(s), {0, 0, -0.25}, {0.13, 1.3, 0.08});
}

// rails swept from the profile, displaced by their (exaggerated) irregularities
void DrawRails(const SnapshotScene& scene, const SnapshotOptions& o, const LocalTrack& track, double s_from,
               double s_to) {
  Colour(0.58, 0.58, 0.62);
  for (int side = 0; side < 2; ++side) {
    const double mirror = side == 0 ? -1.0 : 1.0, y0 = (side == 0 ? 1.0 : -1.0) * 0.5 * scene.track.rail_distance;
    const std::vector<double>& ry = scene.rail_y_mm;
    const std::vector<double>& rz = scene.rail_z_mm;
    const RailOffsets& irr = scene.irregularities[static_cast<std::size_t>(side)];
    for (double s = s_from; s < s_to; s += 0.5) {
      const Frame a = track.At(s), b = track.At(s + 0.5);
      const std::array<double, 2> da = Offset(irr, s), db = Offset(irr, s + 0.5);
      const V3 oa{0, o.exaggerate * da[0], o.exaggerate * da[1]}, ob{0, o.exaggerate * db[0], o.exaggerate * db[1]};
      glBegin(GL_QUAD_STRIP);
      for (std::size_t i = 0; i < ry.size(); ++i) {
        const std::size_t j = i + 1 < ry.size() ? i + 1 : i, h = i > 0 ? i - 1 : i;
        const V3 tangent{0, mirror * (ry[j] - ry[h]), rz[j] - rz[h]};
        Normal(a.Dir(V3{0, -tangent.z, tangent.y} * mirror).unit());
        const V3 p{0, y0 + mirror * ry[i] * 1e-3, rz[i] * 1e-3};
        // the mirrored rail keeps the winding of the other, so two-sided lighting does not flip its normals
        Vertex(side == 1 ? a.At(p + oa) : b.At(p + ob));
        Vertex(side == 1 ? b.At(p + ob) : a.At(p + oa));
      }
      glEnd();
    }
  }
}

void DrawBodies(const SnapshotScene& scene, const LocalTrack& track, const Framing& f) {
  for (const BodyState& b : scene.bodies) {
    const auto car = std::find_if(f.cars.begin(), f.cars.end(), [&](const auto& c) { return c.first == &b; });
    const Frame bf = BodyFrame(track.At(b.s), b);
    const bool sized = b.size[0] > 0 && b.size[1] > 0 && b.size[2] > 0;
    const V3 half{0.5 * b.size[0], 0.5 * b.size[1], 0.5 * b.size[2]};
    if (b.wheelset) {
      Colour(0.36, 0.36, 0.40);
      for (double side : {1.0, -1.0}) {
        const double y0 = side * 0.5 * scene.running_circles, mirror = -side;
        Wheel(bf, scene.wheel_y_mm, scene.wheel_z_mm, scene.r0, y0, mirror);
        // discs closing the wheel at both ends of its profile
        const std::vector<double>& wy = scene.wheel_y_mm;
        const std::vector<double>& wz = scene.wheel_z_mm;
        Disc(bf, y0 + mirror * wy.front() * 1e-3, scene.r0 - wz.front() * 1e-3, 0.09, side);
        Disc(bf, y0 + mirror * wy.back() * 1e-3, scene.r0 - wz.back() * 1e-3, 0.09, -side);
      }
      Colour(0.30, 0.30, 0.33);
      Box(bf, {0, 0, 0}, {0.08, 0.5 * scene.running_circles - 0.05, 0.08});
    } else if (car != f.cars.end()) {
      Colour(0.78, 0.22, 0.16);
      if (sized) Box(bf, {0, 0, 0}, half);
      else Box(bf, {0, 0, 0.65}, {0.5 * (car->second - 3.0), 1.4, 1.3});
    } else {
      Colour(0.22, 0.26, 0.30);
      Box(bf, {0, 0, 0}, sized ? half : V3{1.7, 1.1, 0.18});
    }
  }
}

// contact forces on the wheels: normal and creep, seen through everything
void DrawContactForces(const SnapshotScene& scene, const SnapshotOptions& o, const LocalTrack& track, const V3& eye,
                       int aa) {
  if (o.force_scale > 0 && !scene.contacts.empty()) {
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glLineWidth(static_cast<GLfloat>(3 * aa));
    for (const ContactForce& f : scene.contacts) {
      const Frame t = track.At(f.s);
      const std::array<double, 2> d = Offset(scene.irregularities[f.rail == 0 ? 0 : 1], f.s);
      const V3 p = t.At({f.point[0], f.point[1] + o.exaggerate * d[0], f.point[2] + o.exaggerate * d[1]});
      Colour(0.95, 0.62, 0.0);
      Arrow(p, t.Dir({f.force_normal[0], f.force_normal[1], f.force_normal[2]}) * o.force_scale, eye);
      Colour(0.0, 0.45, 0.70);
      Arrow(p, t.Dir({f.force_creep[0], f.force_creep[1], f.force_creep[2]}) * o.force_scale, eye);
    }
    glLineWidth(1.0f);
  }
}

// the time and speed (or the scene's caption) in a band at the top
void DrawOverlay(cairo_surface_t* surf, const SnapshotScene& scene, const SnapshotOptions& o) {
  cairo_t* cr = cairo_create(surf);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, std::max(14.0, o.height / 36.0));
  char text[256];
  if (scene.caption.empty())
    std::snprintf(text, sizeof text, "t = %.3f s    v = %.1f km/h", scene.time, 3.6 * scene.speed);
  else std::snprintf(text, sizeof text, "%s", scene.caption.c_str());
  cairo_set_source_rgba(cr, 1, 1, 1, 0.75);
  cairo_rectangle(cr, 0, 0, o.width, o.height / 14.0);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
  cairo_move_to(cr, o.height / 40.0, o.height / 20.0);
  cairo_show_text(cr, text);
  cairo_destroy(cr);
}

// the PNG written beside and renamed into place
void WritePng(cairo_surface_t* surf, const std::filesystem::path& png) {
  const std::filesystem::path tmp = png.string() + ".part";
  const cairo_status_t st = cairo_surface_write_to_png(surf, tmp.c_str());
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(png.string() + ": could not write the snapshot (" + cairo_status_to_string(st) + ")");
  }
  std::filesystem::rename(tmp, png);
}

}  // namespace

void SnapshotRenderer::Render(const SnapshotScene& scene, const SnapshotOptions& o, const std::filesystem::path& png) {
  if (o.width != impl_->width || o.height != impl_->height)
    throw std::invalid_argument("snapshot: size differs from the renderer's");
  if (scene.bodies.empty()) throw std::invalid_argument("snapshot: no bodies");
  const int aa = impl_->antialias, W = o.width * aa, H = o.height * aa;
  OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, W, H);
  const Framing f = FrameScene(scene, o);
  const LocalTrack track(scene.track, f.car->s, 0.5 * f.length + 60.0);
  SetUpScene(W, H);
  // camera about the focus body (moved to the vehicle's middle)
  BodyState framed_focus = *f.focus;
  framed_focus.s += f.centre;
  const V3 c = BodyFrame(track.At(framed_focus.s), framed_focus).o;
  V3 eye, target;
  PlaceCamera(o, track, framed_focus, f.framed, &eye, &target);
  LookAt(eye, target, 35.0, static_cast<double>(o.width) / o.height);
  // light from above, slightly from the viewer's left, fixed in the world
  const GLfloat light[4] = {-0.3f, -0.5f, 1.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  DrawGround(c);
  const double s_from = f.car->s - 0.5 * f.length - 50.0, s_to = f.car->s + 0.5 * f.length + 50.0;
  DrawTrackBed(track, s_from, s_to);
  DrawRails(scene, o, track, s_from, s_to);
  DrawBodies(scene, track, f);
  DrawContactForces(scene, o, track, eye, aa);
  glFinish();
  // to a Cairo surface (rows flipped, aa x aa samples averaged), the overlay, PNG
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, o.width, o.height);
  unsigned char* dst = cairo_image_surface_get_data(surf);
  const int stride = cairo_image_surface_get_stride(surf);
  const int samples = aa * aa;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int j = 0; j < aa; ++j) {
        const unsigned char* row = impl_->buffer.data() + static_cast<std::size_t>(H - 1 - (y * aa + j)) * W * 4;
        for (int i = 0; i < aa; ++i)
          for (int ch = 0; ch < 3; ++ch) sum[ch] += row[4 * (x * aa + i) + ch];
      }
      unsigned char* d = dst + y * stride + 4 * x;
      d[0] = static_cast<unsigned char>((sum[2] + samples / 2) / samples);
      d[1] = static_cast<unsigned char>((sum[1] + samples / 2) / samples);
      d[2] = static_cast<unsigned char>((sum[0] + samples / 2) / samples);
      d[3] = 255;
    }
  cairo_surface_mark_dirty(surf);
  if (o.overlay) DrawOverlay(surf, scene, o);
  WritePng(surf, png);
}

}  // namespace flange::renders
