#include "flange/renders/mode_scenes.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>

#include "figure_common.h"
#include "flange/formats/contact_table_file.h"
#include "flange/formats/error.h"
#include "flange/formats/modes_file.h"

namespace flange::renders {

struct ModeScenes::Impl {
  ModesData d;
  std::size_t mode = 0;
  double amplitude = 0;
  SnapshotScene base;
};

ModeScenes::ModeScenes(const std::string& file, const std::string& table, int mode, double speed, double amplitude)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.d = ReadModesFile(file);
  m.amplitude = amplitude;
  const double v = std::isfinite(speed) ? speed : m.d.speeds.front();
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < m.d.modes(); ++i)
    if (std::abs(m.d.mode_speed[i] - v) <= 1e-9 * std::max(1.0, v)) at.push_back(i);
  if (at.empty()) throw InputError(file, "/modes/speed", "no modes at " + Line("%g", v) + " m/s (see /speed)");
  if (mode < 1 || static_cast<std::size_t>(mode) > at.size())
    throw InputError(file, "/modes", Line("--mode %d: expected 1 .. %zu at %g m/s", mode, at.size(), v));
  m.mode = at[static_cast<std::size_t>(mode - 1)];
  std::filesystem::path t = table.empty() ? std::filesystem::path(m.d.contact_table) : std::filesystem::path(table);
  if (!std::filesystem::exists(t))
    throw InputError(file, "contact_table", "the contact table " + t.string() + " is not there; give it with --table");
  const ContactTableData data = ReadContactTable(t);
  m.base.rail_y_mm = data.side[0].rail.y_mm;
  m.base.rail_z_mm = data.side[0].rail.z_mm;
  m.base.wheel_y_mm = data.side[0].wheel.y_mm;
  m.base.wheel_z_mm = data.side[0].wheel.z_mm;
  m.base.r0 = data.r0_m;
  m.base.running_circles = data.running_circles_m;
  m.base.track.rail_distance = data.running_circles_m;
  m.base.speed = v;
  // ideal tangent track under the wheelsets, rear to front
  std::vector<double> xs;
  for (std::size_t b = 0; b < m.d.bodies.size(); ++b)
    if (m.d.body_wheelset[b] > 0.5) xs.push_back(m.d.body_position[3 * b]);
  std::sort(xs.begin(), xs.end());
  for (double x : xs) {
    m.base.track.s.push_back(x);
    m.base.track.curvature.push_back(0.0);
    m.base.track.cant.push_back(0.0);
  }
}

ModeScenes::~ModeScenes() = default;

bool ModeScenes::HasBody(const std::string& name) const {
  return std::any_of(impl_->d.bodies.begin(), impl_->d.bodies.end(), [&](std::string b) {
    std::replace(b.begin(), b.end(), ' ', '_');
    return b == name;
  });
}

std::string ModeScenes::Describe() const {
  const Impl& m = *impl_;
  return Line("%.3f Hz, damping %.2f %%: %s", m.d.damped_hz[m.mode], 100.0 * m.d.damping[m.mode],
              m.d.descriptions[m.mode].c_str());
}

SnapshotScene ModeScenes::At(double phase) const {
  const Impl& m = *impl_;
  SnapshotScene s = m.base;
  s.time = phase;
  s.caption = Line("%.2f Hz at %.1f km/h, phase %3.0f deg: ", m.d.damped_hz[m.mode], 3.6 * m.base.speed,
                   phase * 180.0 / 3.14159265358979323846) +
              m.d.descriptions[m.mode];
  const std::complex<double> turn = std::polar(1.0, phase);
  const std::size_t nb = m.d.bodies.size();
  for (std::size_t b = 0; b < nb; ++b) {
    BodyState st;
    st.name = m.d.bodies[b];
    std::replace(st.name.begin(), st.name.end(), ' ', '_');
    st.wheelset = m.d.body_wheelset[b] > 0.5;
    for (std::size_t k = 0; k < 3; ++k) {
      st.nominal[k] = m.d.body_position[3 * b + k];
      st.size[k] = m.d.body_size[3 * b + k];
    }
    for (std::size_t k = 0; k < 6; ++k) {
      const std::size_t i = (m.mode * nb + b) * 6 + k;
      const double q = m.amplitude * (std::complex<double>(m.d.shape_real[i], m.d.shape_imag[i]) * turn).real();
      (k < 3 ? st.displacement[k] : st.rotation[k - 3]) = q;
    }
    st.s = st.nominal[0] + st.displacement[0];
    s.bodies.push_back(st);
  }
  return s;
}

}  // namespace flange::renders
