#include "flange/formats/contact_table_file.h"

#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/profile_dataset.h"

namespace flange {
namespace {

const char* const kSides[2] = {"left", "right"};

void WriteSlot(h5::Writer& w, const std::string& base, const ContactSlot& slot, std::size_t na, std::size_t ny) {
  const auto& info = ContactFields();
  for (int f = 0; f < kContactFieldCount; ++f)
    w.WriteDataset(base + "/" + info[static_cast<std::size_t>(f)].name, slot.field[static_cast<std::size_t>(f)],
                   {na, ny}, info[static_cast<std::size_t>(f)].units, info[static_cast<std::size_t>(f)].description);
  w.WriteDataset(base + "/valid", slot.valid, {na, ny}, "1", "1 where this contact candidate exists");
}

std::vector<double> Expect(const h5::Reader& r, const std::string& file, const std::string& path,
                           const std::vector<std::size_t>& shape) {
  if (!r.HasObject(path)) throw InputError(file, "dataset " + path, "missing");
  h5::Dataset d = r.ReadDataset(path);
  if (d.shape != shape) {
    auto join = [](const std::vector<std::size_t>& v) {
      std::string out;
      for (std::size_t n : v) {
        if (!out.empty()) out += 'x';
        out += std::to_string(n);
      }
      return out;
    };
    const std::string want = join(shape), got = join(d.shape);
    throw InputError(file, "dataset " + path, "expected shape " + want + ", got " + got);
  }
  for (double x : d.values)
    if (!std::isfinite(x)) throw InputError(file, "dataset " + path, "non-finite value");
  return d.values;
}

std::vector<double> Grid(const h5::Reader& r, const std::string& file, const std::string& path, std::size_t min_size) {
  if (!r.HasObject(path)) throw InputError(file, "dataset " + path, "missing");
  h5::Dataset d = r.ReadDataset(path);
  if (d.shape.size() != 1 || d.values.size() < min_size)
    throw InputError(file, "dataset " + path,
                     "expected a 1-D grid of at least " + std::to_string(min_size) + " values");
  for (std::size_t i = 1; i < d.values.size(); ++i)
    if (!(d.values[i] > d.values[i - 1])) throw InputError(file, "dataset " + path, "grid must increase strictly");
  return d.values;
}

void WriteMultipoint(h5::Writer& w, const std::string& base, const ContactMultipoint& m, std::size_t na,
                     std::size_t ny) {
  const auto& info = ContactFields();
  const std::size_t k = static_cast<std::size_t>(m.points), ns = m.s_m.size();
  w.WriteDataset(base + "/s", m.s_m, "m", "offsets along each potential point's tangent");
  w.WriteDataset(base + "/count", m.count, {na, ny}, "1", "potential contact points at the grid entry");
  for (int f = 0; f < kContactFieldCount; ++f)
    w.WriteDataset(base + "/" + info[static_cast<std::size_t>(f)].name, m.field[static_cast<std::size_t>(f)],
                   {na, ny, k}, info[static_cast<std::size_t>(f)].units, info[static_cast<std::size_t>(f)].description);
  w.WriteDataset(base + "/separation", m.separation, {na, ny, k, ns}, "m",
                 "separation of the undeformed profiles along the point's normal at the offsets s, the wheel at the "
                 "point's touching height");
  w.SetAttribute(base, "points", static_cast<double>(m.points));
}

ContactMultipoint ReadMultipoint(const h5::Reader& r, const std::string& file, const std::string& base, std::size_t na,
                                 std::size_t ny) {
  ContactMultipoint m;
  const double points = r.ReadNumberAttribute(base, "points");
  if (!(points >= 1.0 && points <= kMultipointMaxPoints && points == std::floor(points)))
    throw InputError(file, "attribute " + base + "/points",
                     "expected a whole number of points from 1 to " + std::to_string(kMultipointMaxPoints));
  m.points = static_cast<int>(points);
  const std::size_t k = static_cast<std::size_t>(m.points);
  m.s_m = Grid(r, file, base + "/s", 2);
  if (m.s_m.size() > static_cast<std::size_t>(kMultipointMaxOffsets))
    throw InputError(file, "dataset " + base + "/s",
                     "expected at most " + std::to_string(kMultipointMaxOffsets) + " offsets");
  m.count = Expect(r, file, base + "/count", {na, ny});
  for (double c : m.count)
    if (!(c >= 0.0 && c <= points && c == std::floor(c)))
      throw InputError(file, "dataset " + base + "/count", "expected whole counts from 0 to " + std::to_string(k));
  for (int f = 0; f < kContactFieldCount; ++f)
    m.field[static_cast<std::size_t>(f)] =
        Expect(r, file, base + "/" + ContactFields()[static_cast<std::size_t>(f)].name, {na, ny, k});
  m.separation = Expect(r, file, base + "/separation", {na, ny, k, m.s_m.size()});
  return m;
}

}  // namespace

const std::array<ContactFieldInfo, kContactFieldCount>& ContactFields() {
  static const std::array<ContactFieldInfo, kContactFieldCount> kInfo = {{
      {"y_rail", "m", "contact point on the rail, SCR y (toward the track inside)"},
      {"z_rail", "m", "contact point on the rail, SCR z (up)"},
      {"y_wheel", "m", "contact point on the wheel, SCW y (toward the flange)"},
      {"z_wheel", "m", "contact point on the wheel, SCW z (up)"},
      {"contact_angle", "rad", "angle of the rail normal from the SCR0 vertical, positive toward the flange"},
      {"rolling_radius", "m", "rolling radius r0 - z_wheel"},
      {"curvature_wheel", "1/m", "lateral curvature of the wheel profile, convex toward the rail > 0"},
      {"curvature_rail", "1/m", "lateral curvature of the rail profile, convex > 0"},
      {"curvature_rolling", "1/m", "wheel curvature in the rolling direction, cos(contact_angle) / rolling_radius"},
      {"wheel_height", "m", "height of the wheel origin above the SCR0 origin at which this point touches"},
      {"gap", "m", "vertical gap between this point and the lowest point at the same wheel position"},
      {"overswing", "m/rad", "longitudinal flange overswing per unit angle of attack, r tan(contact_angle)"},
  }};
  return kInfo;
}

void WriteContactTable(const std::filesystem::path& path, const ContactTableData& t) {
  h5::Writer w(path, kContactTableKind, kContactTableVersion);
  for (int s = 0; s < 2; ++s) {
    const ContactTableSide& side = t.side[static_cast<std::size_t>(s)];
    const std::string base = std::string("/") + kSides[s];
    const std::size_t ny = side.dy_m.size(), na = side.dalpha_rad.size();
    w.WriteDataset(base + "/dy", side.dy_m, "m", "wheel offset over the rail in SCR0 (grid)");
    w.WriteDataset(base + "/dalpha", side.dalpha_rad, "rad", "wheel roll relative to the rail (grid)");
    w.WriteDataset(base + "/dy_star", side.dy_star_m, "m",
                   "critical offset of two-point contact per dalpha (meaningful where has_two_point = 1)");
    w.WriteDataset(base + "/has_two_point", side.has_two_point, "1", "1 where the pair reaches two-point contact");
    WriteSlot(w, base + "/tread", side.tread, na, ny);
    WriteSlot(w, base + "/flange", side.flange, na, ny);
    if (side.multipoint.points > 0) WriteMultipoint(w, base + "/multipoint", side.multipoint, na, ny);
    WriteProfileDataset(w, base + "/wheel_profile", side.wheel);
    WriteProfileDataset(w, base + "/rail_profile", side.rail);
    w.SetAttribute(base, "inclination_rad", side.inclination_rad);
    w.SetAttribute(base, "scr_scw_m", side.scr_scw_m);
    w.SetAttribute(base, "wheel_name", side.wheel.name);
    w.SetAttribute(base, "rail_name", side.rail.name);
  }
  w.SetAttribute("/", "r0_m", t.r0_m);
  w.SetAttribute("/", "running_circles_m", t.running_circles_m);
  w.SetAttribute("/", "eta_y_m", t.eta_y_m);
  w.SetAttribute("/", "eta_n", t.eta_n);
  if (t.roller_radius_m > 0.0) w.SetAttribute("/", "roller_radius_m", t.roller_radius_m);
  w.SetAttribute("/", "created_by", t.created_by);
  w.Commit();
}

ContactTableData ReadContactTable(const std::filesystem::path& path) {
  const std::string file = path.string();
  h5::Reader r(path, kContactTableKind, kContactTableVersion);
  ContactTableData t;
  t.r0_m = r.ReadNumberAttribute("/", "r0_m");
  t.running_circles_m = r.ReadNumberAttribute("/", "running_circles_m");
  t.eta_y_m = r.ReadNumberAttribute("/", "eta_y_m");
  t.eta_n = r.ReadNumberAttribute("/", "eta_n");
  if (r.HasAttribute("/", "roller_radius_m")) {
    t.roller_radius_m = r.ReadNumberAttribute("/", "roller_radius_m");
    if (!(t.roller_radius_m > 0.0))
      throw InputError(file, "attribute /roller_radius_m",
                       "expected a positive radius (m), got " + std::to_string(t.roller_radius_m));
  }
  t.created_by = r.ReadStringAttribute("/", "created_by");
  for (int s = 0; s < 2; ++s) {
    ContactTableSide& side = t.side[static_cast<std::size_t>(s)];
    const std::string base = std::string("/") + kSides[s];
    side.dy_m = Grid(r, file, base + "/dy", 2);
    side.dalpha_rad = Grid(r, file, base + "/dalpha", 1);
    const std::size_t ny = side.dy_m.size(), na = side.dalpha_rad.size();
    side.dy_star_m = Expect(r, file, base + "/dy_star", {na});
    side.has_two_point = Expect(r, file, base + "/has_two_point", {na});
    for (ContactSlot* slot : {&side.tread, &side.flange}) {
      const std::string sb = base + (slot == &side.tread ? "/tread" : "/flange");
      for (int f = 0; f < kContactFieldCount; ++f)
        slot->field[static_cast<std::size_t>(f)] =
            Expect(r, file, sb + "/" + ContactFields()[static_cast<std::size_t>(f)].name, {na, ny});
      slot->valid = Expect(r, file, sb + "/valid", {na, ny});
    }
    if (r.HasObject(base + "/multipoint")) side.multipoint = ReadMultipoint(r, file, base + "/multipoint", na, ny);
    side.wheel = ReadProfileDataset(r, file, base + "/wheel_profile", ProfileKind::kWheel);
    side.rail = ReadProfileDataset(r, file, base + "/rail_profile", ProfileKind::kRail);
    side.inclination_rad = r.ReadNumberAttribute(base, "inclination_rad");
    side.scr_scw_m = r.ReadNumberAttribute(base, "scr_scw_m");
  }
  if (!(t.r0_m > 0.0)) throw InputError(file, "attribute /r0_m", "expected a positive radius");
  return t;
}

}  // namespace flange
