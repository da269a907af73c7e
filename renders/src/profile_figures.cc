// Figures of profiles and profile pairs (flange plot profile, pair).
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
#include "flange/profiles/import.h"
#include "flange/profiles/profile.h"
#include "flange/profiles/standard.h"
#include "flange/renders/figure.h"

namespace flange::renders {

std::string PairFigure(const FigureJob& j) {
  const h5::Reader in(j.file, "pair-analysis", 1);
  // a series scaled to mm or degrees, of n values (0: any number, at least one)
  auto scaled = [&](const std::string& name, double factor, std::size_t n) {
    std::vector<double> v = n ? in.ReadVector(name, n, n) : in.ReadVector(name, 1);
    for (double& x : v) x *= factor;
    return v;
  };
  const std::vector<double> y = scaled("/y", 1e3, 0);
  const std::size_t n = y.size();  // every per-shift series has one value per shift
  auto mm = [&](const std::string& name) { return scaled(name, 1e3, n); };
  auto deg = [&](const std::string& name) { return scaled(name, 180.0 / M_PI, n); };
  // the "all contacts" view (Figure 1.113) of the left wheel: the rail, the
  // wheel drawn centred and lifted by a gap, and for a set of shifts a line
  // from the contact point on the rail to the same contact point on the wheel
  Panel points;
  points.x_label = "y (mm, rail profile frame, left rail)";
  points.y_label = "z (mm)";
  points.equal_aspect = true;
  points.height = 2.0;  // drawn to scale: the section is wide, so it gets the room of two panels
  const std::vector<double> yr = mm("/left/y_rail"), zr = mm("/left/z_rail"), yw = mm("/left/y_wheel"),
                            zw = mm("/left/z_wheel");
  std::size_t centre = 0;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (std::abs(y[i]) < std::abs(y[centre])) centre = i;
  constexpr double kGap = 12.0;  // mm between the drawn wheel and rail, so the lines show
  const double dy = yr[centre] - yw[centre], dz = zr[centre] - zw[centre] + kGap;
  if (in.HasObject("/left/wheel_profile")) {
    const ProfileData rail = ReadProfileDataset(in, j.file, "/left/rail_profile", ProfileKind::kRail);
    const ProfileData wheel = ReadProfileDataset(in, j.file, "/left/wheel_profile", ProfileKind::kWheel);
    Series r{"rail " + rail.name, rail.y_mm, rail.z_mm},
        w{"wheel " + wheel.name + " (centred, lifted " + FormatNumber(kGap) + " mm)", {}, {}};
    r.colour = 7;
    w.colour = 0;
    for (std::size_t i = 0; i < wheel.y_mm.size(); ++i) {
      w.x.push_back(wheel.y_mm[i] + dy);
      w.y.push_back(wheel.z_mm[i] + dz);
    }
    points.series = {r, w};
  }
  // about 25 shifts, and every shift in flange contact so the jump shows
  Series links{"contact point pairs (every " +
                   FormatNumber(std::max(1.0, std::round(static_cast<double>(y.size()) / 25.0)) *
                                (y.size() > 1 ? y[1] - y[0] : 0.0)) +
                   " mm of shift)",
               {},
               {}};
  links.colour = 1;
  const std::size_t every =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(static_cast<double>(y.size()) / 25.0)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < y.size(); ++i) {
    if ((i + centre) % every != 0) continue;
    for (double v : {yr[i], yw[i] + dy, nan}) links.x.push_back(v);
    for (double v : {zr[i], zw[i] + dz, nan}) links.y.push_back(v);
  }
  points.series.push_back(links);
  Panel rrd, angle, conicity;
  rrd.x_label = angle.x_label = "lateral shift y (mm)";
  rrd.y_label = "rolling radius difference (mm)";
  rrd.series = {{"r_left - r_right", y, mm("/dr")}};
  const double lambda = in.ReadNumberAttribute("/", "lambda");
  Series linear{"2 lambda y, lambda " + FormatNumber(lambda, 4), y, {}};
  for (double v : y) linear.y.push_back(2.0 * lambda * v);
  linear.dashed = true;
  rrd.series.push_back(linear);
  angle.y_label = "contact angle (deg)";
  angle.series = {{"left", y, deg("/left/contact_angle")}, {"right", y, deg("/right/contact_angle")}};
  // E(y) = (beta_l - beta_r)/2 e0 and its linearisation epsilon y (§1.3.1.1.3.2)
  Panel e_panel;
  e_panel.x_label = rrd.x_label;
  e_panel.y_label = "E(y) (mm rad)";
  const double epsilon = in.ReadNumberAttribute("/", "epsilon");
  Series e_lin{"epsilon y, epsilon " + FormatNumber(epsilon, 4), y, {}};
  for (double v : y) e_lin.y.push_back(epsilon * v);
  e_lin.dashed = true;
  e_panel.series = {{"E(y)", y, mm("/e")}, e_lin};
  conicity.x_label = "amplitude (mm)";
  conicity.y_label = "EN 15302 equivalent conicity";
  const std::vector<double> amplitude = scaled("/conicity/amplitude", 1e3, 0);
  conicity.series = {
      {"tan gamma_e", amplitude, in.ReadVector("/conicity/tan_gamma_e", amplitude.size(), amplitude.size())}};
  FigureOptions o;
  o.width = j.width;
  o.height = std::max(j.height, 1500);
  o.title = j.title.empty() ? j.file : j.title;
  WriteFigure(j.out, o, {points, rrd, angle, e_panel, conicity});
  return Line("%s: contact points, dr, contact angles, E(y) and conicity -> %s\n", j.file.c_str(), j.out.c_str());
}

std::string ProfilesFigure(const FigureJob& j) {
  // wheels and rails in their own panels, each drawn to scale, and below
  // each its profiles' curvature (the spline's, as the contact search sees it)
  std::vector<Profile> wheels, rails;
  std::string names;
  for (const std::string& arg : j.profiles) {
    ProfileData d = std::filesystem::exists(arg) ? ImportProfile(arg, ImportOptions{})
                                                 : MakeStandardProfile(FindStandardProfile(arg).name);
    if (d.name.empty()) d.name = std::filesystem::path(arg).stem().string();
    names += (names.empty() ? "" : ", ") + d.name;
    (d.kind == ProfileKind::kWheel ? wheels : rails).emplace_back(std::move(d));
  }
  std::vector<Panel> panels;
  for (const std::vector<Profile>* group : {&wheels, &rails}) {
    if (group->empty()) continue;
    const bool wheel = group == &wheels;
    Panel shape, curvature;
    shape.x_label = wheel ? "y (mm, wheel profile frame: toward the flange)"
                          : "y (mm, rail profile frame: toward the track inside)";
    shape.y_label = wheel ? "z (mm, wheel)" : "z (mm, rail)";
    shape.equal_aspect = true;
    curvature.x_label = shape.x_label;
    curvature.y_label = "curvature (1/m, convex > 0)";
    for (const Profile& p : *group) {
      shape.series.push_back({p.name(), p.data().y_mm, p.data().z_mm});
      Series k{p.name(), {}, {}};
      for (double y = p.y_min(); y <= p.y_max(); y += 0.1) {
        k.x.push_back(y);
        k.y.push_back(1e3 * p.Curvature(y));
      }
      curvature.series.push_back(k);
    }
    panels.push_back(shape);
    panels.push_back(curvature);
  }
  FigureOptions o;
  o.width = j.width;
  o.height = std::max(j.height, 500 * static_cast<int>(panels.size() / 2));
  o.title = j.title.empty() ? names : j.title;
  WriteFigure(j.out, o, panels);
  return Line("%s: %zu wheel and %zu rail profiles -> %s\n", names.c_str(), wheels.size(), rails.size(), j.out.c_str());
}

}  // namespace flange::renders
