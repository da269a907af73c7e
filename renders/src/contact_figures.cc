// Figures of one contact of a run: the wheel on its rail with the forces,
// and the patch's adhesion and slip zones by FASTSIM (flange plot contact,
// patch).
#include "flange/renders/figures.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "figure_common.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/contact_table_file.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/irregularity_file.h"
#include "flange/formats/profile_dataset.h"
#include "flange/formats/results_schema.h"
#include "flange/formats/text_fields.h"
#include "flange/formats/track_file.h"
#include "flange/renders/figure.h"
#include "flange/runtime/contact/creep_force.h"

namespace flange::renders {

namespace {

// The results' group of a wheel named like "1L" or "3R" and its side (0 left, 1 right)
std::pair<std::string, int> WheelGroup(const h5::Reader& in, const std::string& file, const std::string& wheel) {
  std::size_t digits = 0;
  while (digits < wheel.size() && std::isdigit(static_cast<unsigned char>(wheel[digits]))) ++digits;
  const char side_letter = digits + 1 == wheel.size() ? static_cast<char>(std::toupper(wheel.back())) : '?';
  if (digits == 0 || (side_letter != 'L' && side_letter != 'R'))
    throw std::invalid_argument("--wheel: expected a wheelset number and L or R, e.g. 1L, got '" + wheel + "'");
  const int side = side_letter == 'L' ? 0 : 1;
  const std::string base = "/wheelset" + wheel.substr(0, digits) + (side == 0 ? "/left/" : "/right/");
  if (!in.HasObject(base)) throw InputError(file, base, "no such wheel in the results");
  in.ReadDataset(base + "tread/y_rail");  // says so when the run did not record it
  return {base, side};
}

// The output step nearest `time`, refused outside the run; t gets the times
std::size_t NearestStep(const h5::Reader& in, const std::string& file, double time, std::vector<double>* t) {
  *t = in.ReadVector("/time", 1);
  const double step = t->size() > 1 ? (*t)[1] - (*t)[0] : 0.0;
  if (time < t->front() - 0.5 * step || time > t->back() + 0.5 * step)
    throw InputError(file, "/time",
                     "t = " + std::to_string(time) + " s is outside the run (" + std::to_string(t->front()) + " .. " +
                         std::to_string(t->back()) + " s)");
  std::size_t k = 0;
  for (std::size_t i = 1; i < t->size(); ++i)
    if (std::abs((*t)[i] - time) < std::abs((*t)[k] - time)) k = i;
  return k;
}

// a series' value at output step k, finite; the series must have one value per output time
double ValueAt(const h5::Reader& in, const std::string& file, const std::string& name, const std::vector<double>& t,
               std::size_t k) {
  const double v = in.ReadSeries(name, t.size())[k];
  if (!std::isfinite(v)) throw InputError(file, "dataset " + name, "is not finite at t = " + FormatNumber(t[k]) + " s");
  return v;
}

// an arrow from (x0, y0) by (dx, dy) as line pieces broken by NaN
void AddArrow(Series* out, double x0, double y0, double dx, double dy, double max_head) {
  const double len = std::hypot(dx, dy), nan = std::numeric_limits<double>::quiet_NaN();
  if (len < 1e-9) return;
  const double ux = dx / len, uy = dy / len, head = std::min(max_head, 0.4 * len);
  for (double v : {x0, x0 + dx, nan, x0 + dx, x0 + dx - head * (ux + 0.5 * uy), nan, x0 + dx,
                   x0 + dx - head * (ux - 0.5 * uy), nan})
    out->x.push_back(v);
  for (double v : {y0, y0 + dy, nan, y0 + dy, y0 + dy - head * (uy - 0.5 * ux), nan, y0 + dy,
                   y0 + dy - head * (uy + 0.5 * ux), nan})
    out->y.push_back(v);
}

}  // namespace

std::string ContactFigure(const FigureJob& j) {
  const h5::Reader in(j.file, h5::kResultsKind, h5::kResultsVersion);
  const auto [base, side] = WheelGroup(in, j.file, j.wheel);
  const std::size_t digits = j.wheel.size() - 1;
  std::vector<double> t;
  const std::size_t k = NearestStep(in, j.file, j.time, &t);
  // the profiles, from the wheelset's contact table (results before
  // per-wheelset tables: the run's)
  const std::string wheelset = base.substr(0, base.find('/', 1));
  const std::string named = in.HasAttribute(wheelset, "contact_table") ? wheelset : "/";
  std::filesystem::path table = j.table.empty() ? std::filesystem::path(in.ReadStringAttribute(named, "contact_table"))
                                                : std::filesystem::path(j.table);
  if (j.table.empty() && !std::filesystem::exists(table) && table.is_relative())
    table = std::filesystem::path(j.file).parent_path() / table;
  if (!std::filesystem::exists(table))
    throw InputError(j.file, "contact_table",
                     "the run's contact table " + table.string() + " is not there; give it with --table");
  const ContactTableData data = ReadContactTable(table);
  const ProfileData& rail = data.side[static_cast<std::size_t>(side)].rail;
  const ProfileData& wheel = data.side[static_cast<std::size_t>(side)].wheel;
  struct Point {
    bool active;
    double yr, zr, yw, zw, normal, fy;
  };
  auto at = [&](const std::string& slot) {
    auto v = [&](const char* f) { return ValueAt(in, j.file, base + slot + "/" + f, t, k); };
    return Point{v("active") > 0.5,  1e3 * v("y_rail"), 1e3 * v("z_rail"), 1e3 * v("y_wheel"),
                 1e3 * v("z_wheel"), v("normal_force"), v("creep_force_y")};
  };
  const Point tread = at("tread"), flange = at("flange");
  if (!tread.active && !flange.active)
    throw InputError(j.file, base,
                     "the wheel has no contact at t = " + std::to_string(t[k]) + " s (lifted off its rail)");
  const Point& ref = tread.active && (!flange.active || tread.normal >= flange.normal) ? tread : flange;
  // the wheel turned about its contact point until its tangent is the rail's there, then moved onto it
  auto slope = [](const ProfileData& p, double y) {
    const double h = 0.05;
    auto z = [&](double u) {
      std::size_t i = 1;
      while (i + 1 < p.y_mm.size() && p.y_mm[i] < u) ++i;
      const double a = (u - p.y_mm[i - 1]) / (p.y_mm[i] - p.y_mm[i - 1]);
      return p.z_mm[i - 1] + a * (p.z_mm[i] - p.z_mm[i - 1]);
    };
    return std::atan((z(y + h) - z(y - h)) / (2.0 * h));
  };
  const double rail_angle = slope(rail, ref.yr), turn = rail_angle - slope(wheel, ref.yw);
  const double c = std::cos(turn), s = std::sin(turn);
  Series rail_line{"rail " + rail.name, rail.y_mm, rail.z_mm}, wheel_line{"wheel " + wheel.name, {}, {}};
  rail_line.colour = 7;
  wheel_line.colour = 0;
  for (std::size_t i = 0; i < wheel.y_mm.size(); ++i) {
    const double dy = wheel.y_mm[i] - ref.yw, dz = wheel.z_mm[i] - ref.zw;
    wheel_line.x.push_back(ref.yr + c * dy - s * dz);
    wheel_line.y.push_back(ref.zr + s * dy + c * dz);
  }
  // forces on the wheel at each contact: normal along the rail's normal,
  // lateral creep along its tangent; 20 mm per 100 kN
  const double scale = 20.0 / 1e5;
  Series normal{"normal force (20 mm per 100 kN)", {}, {}}, creep{"lateral creep force", {}, {}};
  normal.colour = 1;
  creep.colour = 2;
  auto arrow = [](Series* out, double x0, double y0, double dx, double dy) { AddArrow(out, x0, y0, dx, dy, 2.0); };
  std::string forces;
  for (const Point* p : {&tread, &flange}) {
    if (!p->active) continue;
    const double a = slope(rail, p->yr), nx = -std::sin(a), ny = std::cos(a);
    arrow(&normal, p->yr, p->zr, scale * p->normal * nx, scale * p->normal * ny);
    arrow(&creep, p->yr, p->zr, scale * p->fy * ny, -scale * p->fy * nx);
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s N %.1f kN", p == &tread ? "tread" : "flange", 1e-3 * p->normal);
    forces += (forces.empty() ? "" : ", ") + std::string(buf);
  }
  Panel panel;
  panel.x_label = "y (mm, rail profile frame)";
  panel.y_label = "z (mm)";
  panel.equal_aspect = true;
  panel.series = {rail_line, wheel_line};
  if (!normal.x.empty()) panel.series.push_back(normal);
  if (!creep.x.empty()) panel.series.push_back(creep);
  FigureOptions o;
  o.width = j.width;
  o.height = j.height;
  char title[256];
  std::snprintf(title, sizeof title, "wheelset %s %s at t = %.3f s: %s", j.wheel.substr(0, digits).c_str(),
                side == 0 ? "left" : "right", t[k], forces.c_str());
  o.title = j.title.empty() ? title : j.title;
  WriteFigure(j.out, o, {panel});
  return Line("%s: %s -> %s\n", j.file.c_str(), title, j.out.c_str());
}

namespace {
constexpr double kInsideEdge = 0.85;  // the zone markers' grid: this fraction of the ellipse
}  // namespace

PatchPanels DrawPatch(const runtime::PatchInput& p, const runtime::PatchTraction& field) {
  Series ellipse{"patch edge", {}, {}}, stick{"adhesion", {}, {}}, slip{"slip", {}, {}};
  Series traction{"traction on the wheel", {}, {}};
  ellipse.colour = 7;
  stick.colour = 4;
  slip.colour = 1;
  traction.colour = 0;
  stick.markers = slip.markers = 0.4;
  for (int i = 0; i <= 120; ++i) {
    const double a = 2.0 * M_PI * i / 120.0;
    ellipse.x.push_back(1e3 * p.a * std::cos(a));
    ellipse.y.push_back(1e3 * p.b * std::sin(a));
  }
  double pmax = 0.0;
  for (std::size_t i = 0; i < field.x.size(); ++i) pmax = std::max(pmax, std::hypot(field.px[i], field.py[i]));
  // arrows on every third strip and fourth element, the largest traction a third of b long
  const double arrow_scale = pmax > 0.0 ? 1e3 * p.b / 3.0 / pmax : 0.0;
  // the zones on an even grid inside the ellipse, shrunk by 15 % so that
  // each marker lies inside the edge (FASTSIM's own elements crowd at the
  // edge, where a strip is short): each grid point shows the zone of the
  // nearest element
  const int columns = 33, rows = std::max(5, static_cast<int>(std::lround(columns * p.b / p.a)) | 1);
  for (int r = 0; r < rows && !field.x.empty(); ++r)
    for (int c = 0; c < columns; ++c) {
      const double u = -1.0 + 2.0 * (c + 0.5) / columns, v = -1.0 + 2.0 * (r + 0.5) / rows;
      if (u * u + v * v > kInsideEdge * kInsideEdge) continue;
      const double x = u * p.a, y = v * p.b;
      std::size_t nearest = 0;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < field.x.size(); ++i)
        if (const double d = std::hypot(field.x[i] - x, field.y[i] - y); d < best) best = d, nearest = i;
      Series& zone = field.slip[nearest] ? slip : stick;
      zone.x.push_back(1e3 * x);
      zone.y.push_back(1e3 * y);
    }
  for (std::size_t i = 0; i < field.x.size(); ++i) {
    const std::size_t strip = i / static_cast<std::size_t>(field.elements),
                      element = i % static_cast<std::size_t>(field.elements);
    if (strip % 3 == 1 && element % 4 == 2)
      AddArrow(&traction, 1e3 * field.x[i], 1e3 * field.y[i], arrow_scale * field.px[i], arrow_scale * field.py[i],
               0.15e3 * p.b);
  }
  PatchPanels out;
  Panel& map = out.map;
  map.x_label = "x along the rolling direction (mm)";
  map.y_label = "y across it (mm)";
  map.equal_aspect = true;
  map.series = {ellipse};
  if (!stick.x.empty()) map.series.push_back(stick);
  if (!slip.x.empty()) map.series.push_back(slip);
  if (!traction.x.empty()) map.series.push_back(traction);
  // the strips nearest the centre line: traction against the bound mu p(x)
  Panel& strip = out.strip;
  strip.x_label = map.x_label;
  strip.y_label = "tangential stress (MPa)";
  const std::size_t mid = static_cast<std::size_t>(field.strips / 2);
  Series tau{"|traction|, centre strip", {}, {}}, bound{"friction bound mu p", {}, {}};
  bound.dashed = true;
  const double p0 = 2.0 * p.normal_force / (M_PI * p.a * p.b);
  for (int i = 0; i < field.elements; ++i) {
    const std::size_t e = mid * static_cast<std::size_t>(field.elements) + static_cast<std::size_t>(i);
    tau.x.push_back(1e3 * field.x[e]);
    tau.y.push_back(1e-6 * std::hypot(field.px[e], field.py[e]));
    const double y = field.y[e], x = field.x[e];
    bound.x.push_back(1e3 * x);
    bound.y.push_back(1e-6 * p.friction * p0 * std::max(0.0, 1.0 - (x / p.a) * (x / p.a) - (y / p.b) * (y / p.b)));
  }
  strip.series = {tau, bound};
  return out;
}

std::string PatchFigure(const FigureJob& j) {
  const h5::Reader in(j.file, h5::kResultsKind, h5::kResultsVersion);
  const auto [base, side] = WheelGroup(in, j.file, j.wheel);
  std::vector<double> t;
  const std::size_t k = NearestStep(in, j.file, j.time, &t);
  auto v = [&](const std::string& slot, const char* f) { return ValueAt(in, j.file, base + slot + "/" + f, t, k); };
  std::string slot = j.slot;
  if (slot.empty())
    slot = v("flange", "active") > 0.5 && v("flange", "normal_force") > v("tread", "normal_force") ? "flange" : "tread";
  if (v(slot, "active") < 0.5)
    throw InputError(j.file, base + slot,
                     "the " + slot + " contact carries no load at t = " + std::to_string(t[k]) + " s");
  // FASTSIM on a fine grid for the recorded patch and creepages (steel, §1.3.1.2.2)
  runtime::PatchInput p;
  p.a = v(slot, "semi_axis_a");
  p.b = v(slot, "semi_axis_b");
  p.normal_force = v(slot, "normal_force");
  p.friction = v(slot, "friction");
  const runtime::Creepage c{v(slot, "creepage_x"), v(slot, "creepage_y"), v(slot, "spin")};
  const runtime::FastsimOptions grid{24, 48};
  const runtime::PatchTraction field = runtime::FastsimTraction(p, c, grid);
  const PatchPanels panels = DrawPatch(p, field);
  const Panel& map = panels.map;
  const Panel& strip = panels.strip;
  FigureOptions o;
  o.width = j.width;
  o.height = std::max(j.height, 1000);
  char title[320];
  std::snprintf(title, sizeof title,
                "wheelset %s %s, %s contact at t = %.3f s\nN %.1f kN, a %.2f mm, b %.2f mm, xi %.2e, eta %.2e, "
                "spin %.3f 1/m\nFASTSIM (24 x 48): Fx %.2f kN, Fy %.2f kN, adhesion %.0f %% of the elements; "
                "the run: Fx %.2f kN, Fy %.2f kN",
                j.wheel.substr(0, j.wheel.size() - 1).c_str(), side == 0 ? "left" : "right", slot.c_str(), t[k],
                1e-3 * p.normal_force, 1e3 * p.a, 1e3 * p.b, c.xi, c.eta, c.phi, 1e-3 * field.force.fx,
                1e-3 * field.force.fy, 100.0 * field.force.adhesion_fraction, 1e-3 * v(slot, "creep_force_x"),
                1e-3 * v(slot, "creep_force_y"));
  o.title = j.title.empty() ? title : j.title;
  WriteFigure(j.out, o, {map, strip});
  std::string line(title);
  std::replace(line.begin(), line.end(), '\n', ' ');
  return Line("%s: %s -> %s\n", j.file.c_str(), line.c_str(), j.out.c_str());
}

}  // namespace flange::renders
