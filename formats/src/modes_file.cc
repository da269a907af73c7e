#include "flange/formats/modes_file.h"

#include <cmath>
#include <tuple>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/text_fields.h"

namespace flange {
namespace {

std::string JoinLines(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i > 0 ? "\n" : "") + v[i];
  return s;
}

struct Column {
  const char* path;
  const char* units;
  const char* description;
  std::vector<double> ModesData::*member;
};
const Column kModeColumns[] = {
    {"/modes/speed", "m/s", "the speed of the linear model the mode belongs to", &ModesData::mode_speed},
    {"/modes/real", "1/s", "real part of the eigenvalue", &ModesData::real},
    {"/modes/imag", "1/s", "imaginary part of the eigenvalue (>= 0)", &ModesData::imag},
    {"/modes/damped_frequency", "Hz", "damped frequency |Im| / 2 pi", &ModesData::damped_hz},
    {"/modes/natural_frequency", "Hz", "natural frequency |lambda| / 2 pi", &ModesData::natural_hz},
    {"/modes/damping_ratio", "1", "damping ratio -Re / |lambda|", &ModesData::damping},
    {"/modes/rigid", "1", "1 for a rigid-body (cyclic) mode, |lambda| < 1e-3 1/s", &ModesData::rigid},
};

}  // namespace

void WriteModesFile(const std::filesystem::path& path, const ModesData& d) {
  h5::Writer w(path, kModesKind, kModesVersion);
  const std::size_t s = d.speeds.size(), m = d.modes(), nb = d.bodies.size();
  w.WriteDataset("/speed", d.speeds, "m/s", "the speeds of the linear models");
  w.WriteDataset("/eigenvalues/real", d.eigen_real, {s, d.states}, "1/s", "real parts of all eigenvalues per speed");
  w.WriteDataset("/eigenvalues/imag", d.eigen_imag, {s, d.states}, "1/s",
                 "imaginary parts of all eigenvalues per speed");
  for (const Column& c : kModeColumns) w.WriteDataset(c.path, d.*c.member, c.units, c.description);
  const char* coords = " over each body's dx, dy, dz (m), roll, pitch, yaw (rad); the largest share's amplitude is 1";
  w.WriteDataset("/modes/shape_real", d.shape_real, {m, nb, 6}, "m or rad",
                 std::string("mode shape, real part") + coords);
  w.WriteDataset("/modes/shape_imag", d.shape_imag, {m, nb, 6}, "m or rad",
                 std::string("mode shape, imaginary part") + coords);
  w.WriteDataset("/modes/share", d.share, {m, nb, 6}, "1",
                 "each body's coordinate's share of the mode's kinetic energy (m |q|^2 or I |q|^2 over the sum)");
  w.WriteDataset("/bodies/position", d.body_position, {nb, 3}, "m", "each body's nominal centre, vehicle frame");
  w.WriteDataset("/bodies/size", d.body_size, {nb, 3}, "m", "each body's box for renders (0: a default)");
  w.WriteDataset("/bodies/wheelset", d.body_wheelset, "1", "1 for a wheelset");
  w.SetAttribute("/", "contact_table", d.contact_table);
  w.SetAttribute("/", "vehicle", d.vehicle);
  w.SetAttribute("/", "scenario", d.scenario);
  w.SetAttribute("/", "hold", d.hold);
  w.SetAttribute("/", "bodies", JoinLines(d.bodies));
  w.WriteStrings("/modes/description", d.descriptions,
                 "each mode in words, from the bodies and directions that carry it");
  if (d.critical_found) {
    w.SetAttribute("/", "critical_speed_m_s", d.critical);
    w.SetAttribute("/", "critical_low_m_s", d.critical_low);
    w.SetAttribute("/", "critical_high_m_s", d.critical_high);
    w.SetAttribute("/", "critical_mode", d.critical_mode);
  }
  w.Commit();
}

ModesData ReadModesFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  h5::Reader r(path, kModesKind, kModesVersion);
  ModesData d;
  d.vehicle = r.ReadStringAttribute("/", "vehicle");
  d.scenario = r.HasAttribute("/", "scenario") ? r.ReadStringAttribute("/", "scenario") : std::string();
  d.hold = r.ReadStringAttribute("/", "hold");
  const std::string bodies = r.ReadStringAttribute("/", "bodies");  // outlives the views
  for (std::string_view line : SplitLines(bodies)) d.bodies.emplace_back(line);
  if (d.bodies.empty()) throw InputError(file, "attribute bodies", "expected at least one body name");
  d.speeds = r.ReadVector("/speed", 1);
  const std::size_t s = d.speeds.size();
  const h5::Dataset re = r.ReadDataset("/eigenvalues/real"), im = r.ReadDataset("/eigenvalues/imag");
  if (re.shape.size() != 2 || re.shape[0] != s || im.shape != re.shape)
    throw InputError(file, "/eigenvalues", "expected real and imag of shape [speeds x states]");
  for (const h5::Dataset* ds : {&re, &im})
    for (double v : ds->values)
      if (!std::isfinite(v)) throw InputError(file, "/eigenvalues", "expected finite values");
  d.states = re.shape[1];
  d.eigen_real = re.values;
  d.eigen_imag = im.values;
  d.mode_speed = r.ReadVector("/modes/speed", 1);
  const std::size_t m = d.mode_speed.size(), nb = d.bodies.size();
  for (const Column& c : kModeColumns) d.*c.member = r.ReadVector(c.path, m, m);
  for (auto [ds_path, member] :
       {std::pair{"/modes/shape_real", &ModesData::shape_real}, std::pair{"/modes/shape_imag", &ModesData::shape_imag},
        std::pair{"/modes/share", &ModesData::share}}) {
    const h5::Dataset ds = r.ReadDataset(ds_path);
    if (ds.shape != std::vector<std::size_t>{m, nb, 6})
      throw InputError(file, ds_path, "expected shape [" + std::to_string(m) + " x " + std::to_string(nb) + " x 6]");
    for (double v : ds.values)
      if (!std::isfinite(v)) throw InputError(file, ds_path, "expected finite values");
    d.*member = ds.values;
  }
  d.descriptions = r.ReadStrings("/modes/description", m);
  for (auto [ds_path, member, width] : {std::tuple{"/bodies/position", &ModesData::body_position, std::size_t{3}},
                                        std::tuple{"/bodies/size", &ModesData::body_size, std::size_t{3}}}) {
    const h5::Dataset ds = r.ReadDataset(ds_path);
    if (ds.shape != std::vector<std::size_t>{nb, width})
      throw InputError(file, ds_path, "expected shape [" + std::to_string(nb) + " x 3]");
    for (double v : ds.values)
      if (!std::isfinite(v)) throw InputError(file, ds_path, "expected finite values");
    d.*member = ds.values;
  }
  d.body_wheelset = r.ReadVector("/bodies/wheelset", nb, nb);
  d.contact_table = r.ReadStringAttribute("/", "contact_table");
  if (r.HasAttribute("/", "critical_speed_m_s")) {
    d.critical_found = true;
    d.critical = r.ReadNumberAttribute("/", "critical_speed_m_s");
    d.critical_low = r.ReadNumberAttribute("/", "critical_low_m_s");
    d.critical_high = r.ReadNumberAttribute("/", "critical_high_m_s");
    d.critical_mode = r.ReadStringAttribute("/", "critical_mode");
  }
  return d;
}

}  // namespace flange
