#include "flange/renders/run_scenes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "flange/formats/contact_table_file.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"

namespace flange::renders {
namespace {

// samples (s, a, b) from every wheel, sorted along s and averaged in 0.25 m bins
RailOffsets Binned(std::vector<std::array<double, 3>> samples) {
  std::sort(samples.begin(), samples.end());
  RailOffsets r;
  constexpr double kBin = 0.25;
  std::size_t i = 0;
  while (i < samples.size()) {
    const double bin = std::floor(samples[i][0] / kBin);
    double s = 0, a = 0, b = 0;
    std::size_t n = 0;
    for (; i < samples.size() && std::floor(samples[i][0] / kBin) == bin; ++i, ++n) {
      s += samples[i][0];
      a += samples[i][1];
      b += samples[i][2];
    }
    const double count = static_cast<double>(n);
    r.s.push_back(s / count);
    r.lateral.push_back(a / count);
    r.vertical.push_back(b / count);
  }
  return r;
}

}  // namespace

// The results read once; the scene at any output step.
struct RunScenes::Impl {
  Impl(const std::string& file, const std::string& table_option)
      : in_(file, h5::kResultsKind, h5::kResultsVersion), file_(file) {
    time_ = in_.ReadVector("/time", 1);
    const std::size_t n = time_.size();  // every series has one value per output time
    speed_ = in_.ReadSeries("/speed", n);
    for (const std::string& p : in_.DatasetPaths()) {
      const std::string prefix = "/bodies/";
      if (p.rfind(prefix, 0) != 0 || p.size() < 3 || p.substr(p.size() - 2) != "/x") continue;
      const std::string group = p.substr(0, p.size() - 2);
      if (!in_.HasAttribute(group, "position_x_m"))
        throw InputError(file, group, "no nominal position (results written before renders were supported; run again)");
      Body b;
      b.group = group;
      b.state.name = group.substr(prefix.size());
      b.state.wheelset = in_.ReadNumberAttribute(group, "wheelset") > 0.5;
      b.state.nominal = {in_.ReadNumberAttribute(group, "position_x_m"), in_.ReadNumberAttribute(group, "position_y_m"),
                         in_.ReadNumberAttribute(group, "position_z_m")};
      if (in_.HasAttribute(group, "size_x_m"))
        b.state.size = {in_.ReadNumberAttribute(group, "size_x_m"), in_.ReadNumberAttribute(group, "size_y_m"),
                        in_.ReadNumberAttribute(group, "size_z_m")};
      if (in_.HasAttribute(group, "vehicle")) b.state.vehicle = in_.ReadStringAttribute(group, "vehicle");
      const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
      for (int k = 0; k < 6; ++k) b.series[static_cast<std::size_t>(k)] = in_.ReadSeries(group + "/" + names[k], n);
      bodies_.push_back(std::move(b));
    }
    if (bodies_.empty())
      throw InputError(file, "/bodies",
                       in_.selection().empty()
                           ? "no bodies: renders need a vehicle run"
                           : "no body motions recorded (the file keeps only its selection: " + in_.selection() + ")");
    // wheelsets front to rear are /wheelset1, /wheelset2, ...
    for (const Body& b : bodies_)
      if (b.state.wheelset) wheelsets_.push_back(&b);
    std::sort(wheelsets_.begin(), wheelsets_.end(),
              [](const Body* a, const Body* b) { return a->state.nominal[0] > b->state.nominal[0]; });
    for (std::size_t k = 0; k < wheelsets_.size(); ++k) {
      const std::string w = h5::WheelsetGroup(static_cast<int>(k) + 1);
      track_s_.push_back(in_.ReadSeries(w + "/s", n));
      track_k_.push_back(in_.ReadSeries(w + "/curvature", n));
      track_c_.push_back(in_.ReadSeries(w + "/cant_angle", n));
    }
    // the irregularities as the wheels ran over them, per rail
    for (std::size_t side = 0; side < 2; ++side) {
      std::vector<std::array<double, 3>> samples;
      for (std::size_t k = 0; k < wheelsets_.size(); ++k) {
        const std::string w = h5::WheelGroup(static_cast<int>(k) + 1, static_cast<int>(side));
        const std::vector<double> lat = in_.ReadSeries(w + "irregularity_lateral", n);
        const std::vector<double> vert = in_.ReadSeries(w + "irregularity_vertical", n);
        for (std::size_t i = 0; i < n; ++i) samples.push_back({track_s_[k][i], lat[i], vert[i]});
      }
      base_.irregularities[side] = Binned(std::move(samples));
    }
    if (wheelsets_.empty()) throw InputError(file, "/bodies", "no wheelset among the bodies");
    std::filesystem::path table = table_option.empty()
                                      ? std::filesystem::path(in_.ReadStringAttribute("/", "contact_table"))
                                      : std::filesystem::path(table_option);
    if (table_option.empty() && !std::filesystem::exists(table) && table.is_relative())
      table = std::filesystem::path(file).parent_path() / table;
    if (!std::filesystem::exists(table))
      throw InputError(file, "contact_table",
                       "the run's contact table " + table.string() + " is not there; give it with --table");
    const ContactTableData data = ReadContactTable(table);
    base_.rail_y_mm = data.side[0].rail.y_mm;
    base_.rail_z_mm = data.side[0].rail.z_mm;
    base_.wheel_y_mm = data.side[0].wheel.y_mm;
    base_.wheel_z_mm = data.side[0].wheel.z_mm;
    base_.r0 = data.r0_m;
    base_.running_circles = data.running_circles_m;
    base_.track.rail_distance = data.running_circles_m;
  }
  // the contact points' datasets, read once when forces are drawn
  void ReadContacts() {
    const char* names[kChannels] = {"active",        "normal_force", "contact_angle", "creep_force_x",
                                    "creep_force_y", "y_rail",       "z_rail"};
    for (std::size_t k = 0; k < wheelsets_.size(); ++k)
      for (const char* side : {"/left/", "/right/"})
        for (const char* slot : {"tread/", "flange/"}) {
          Contact c;
          c.wheelset = k;
          c.rail = side[1] == 'l' ? 0 : 1;
          for (int j = 0; j < kChannels; ++j)
            c.series[static_cast<std::size_t>(j)] =
                in_.ReadSeries("/wheelset" + std::to_string(k + 1) + side + slot + names[j], time_.size());
          contacts_.push_back(std::move(c));
        }
  }
  bool HasBody(const std::string& name) const {
    return std::any_of(bodies_.begin(), bodies_.end(), [&](const Body& b) { return b.state.name == name; });
  }
  double first() const { return time_.front(); }
  double last() const { return time_.back(); }
  SnapshotScene At(double t) const {
    const double step = time_.size() > 1 ? time_[1] - time_[0] : 0.0;
    if (t < time_.front() - 0.5 * step || t > time_.back() + 0.5 * step)
      throw InputError(file_, "/time",
                       "t = " + std::to_string(t) + " s is outside the run (" + std::to_string(time_.front()) + " .. " +
                           std::to_string(time_.back()) + " s)");
    std::size_t k = static_cast<std::size_t>(std::lround((t - time_.front()) / std::max(step, 1e-12)));
    k = std::min(k, time_.size() - 1);
    SnapshotScene s = base_;
    s.time = time_[k];
    s.speed = speed_[k];
    // the moving frame's arc length from the front wheelset
    const Body& front = *wheelsets_.front();
    const double frame = track_s_[0][k] - front.state.nominal[0] - front.series[0][k];
    for (const Body& b : bodies_) {
      BodyState st = b.state;
      for (std::size_t j = 0; j < 3; ++j) {
        st.displacement[j] = b.series[j][k];
        st.rotation[j] = b.series[j + 3][k];
      }
      st.s = frame + st.nominal[0] + st.displacement[0];
      s.bodies.push_back(st);
    }
    // curvature and cant under the wheelsets, rear to front
    for (std::size_t w = wheelsets_.size(); w-- > 0;) {
      s.track.s.push_back(track_s_[w][k]);
      s.track.curvature.push_back(track_k_[w][k]);
      s.track.cant.push_back(track_c_[w][k]);
    }
    // forces of the rails on the wheels in the track frame: normal N (-sign sin, cos),
    // creep fy (cos, sign sin) in (y, z) with sign +1 left, -1 right, and fx along x
    for (const Contact& c : contacts_) {
      if (c.series[0][k] < 0.5) continue;
      const double sign = c.rail == 0 ? 1.0 : -1.0, half = 0.5 * base_.track.rail_distance;
      const double n = c.series[1][k], cb = std::cos(c.series[2][k]), sb = std::sin(c.series[2][k]);
      const double fx = c.series[3][k], fy = c.series[4][k];
      ContactForce f;
      f.rail = c.rail;
      f.s = track_s_[c.wheelset][k];
      f.point = {0.0, sign * (half - c.series[5][k]), c.series[6][k]};
      f.force_normal = {0.0, -sign * n * sb, n * cb};
      f.force_creep = {fx, fy * cb, sign * fy * sb};
      s.contacts.push_back(f);
    }
    return s;
  }

  static constexpr int kChannels = 7;
  struct Contact {
    std::size_t wheelset = 0;
    int rail = 0;
    std::array<std::vector<double>, kChannels> series;
  };
  std::vector<Contact> contacts_;
  struct Body {
    std::string group;
    BodyState state;
    std::array<std::vector<double>, 6> series;
  };
  h5::Reader in_;
  std::string file_;
  std::vector<double> time_, speed_;
  std::vector<Body> bodies_;
  std::vector<const Body*> wheelsets_;
  std::vector<std::vector<double>> track_s_, track_k_, track_c_;
  SnapshotScene base_;
};

RunScenes::RunScenes(const std::string& results, const std::string& table)
    : impl_(std::make_unique<Impl>(results, table)) {}
RunScenes::~RunScenes() = default;
bool RunScenes::HasBody(const std::string& name) const { return impl_->HasBody(name); }
double RunScenes::first() const { return impl_->first(); }
double RunScenes::last() const { return impl_->last(); }
void RunScenes::ReadContacts() { impl_->ReadContacts(); }
SnapshotScene RunScenes::At(double t) const { return impl_->At(t); }

}  // namespace flange::renders
