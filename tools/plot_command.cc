#include "plot_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "cli_common.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/contact_table_file.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/formats/irregularity_file.h"
#include "flange/formats/profile_dataset.h"
#include "flange/formats/text_fields.h"
#include "flange/formats/track_file.h"
#include "flange/profiles/import.h"
#include "flange/profiles/profile.h"
#include "flange/profiles/standard.h"
#include "flange/render/figure.h"
#include "flange/runtime/creep_force.h"
#include "flange/tracks/realisation_spectra.h"

namespace flange::cli {
namespace {

void AddCommon(CLI::App* a, std::string* file, std::string* out, int* width, int* height, std::string* title) {
  a->add_option("file", *file, "input HDF5 file")->required();
  a->add_option("-o,--out", *out, "figure: .png, .svg or .pdf")->required();
  a->add_option("--width", *width, "width in pixels (PNG) or points (SVG, PDF), default 1200");
  a->add_option("--height", *height, "height, default 800");
  a->add_option("--title", *title, "title above the figure (default: the file's name)");
}

std::string Axis(const std::string& name, const std::string& units) {
  return units.empty() || units == "1" ? name : name + " (" + units + ")";
}

}  // namespace

PlotCommand::PlotCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("plot", "report figures of results, tracks and irregularities (PNG, SVG, PDF)");
  app_->require_subcommand(1);
  results_ = app_->add_subcommand("results", "time histories of results variables");
  AddCommon(results_, &file_, &out_, &width_, &height_, &title_);
  results_->add_option("--var", vars_, "dataset names, e.g. wheelset1/left/Q,wheelset1/right/Q (same units share a panel)")
      ->required()
      ->delimiter(',');
  results_->add_option("--vs", vs_, "abscissa: time or distance")->check(CLI::IsMember({"time", "distance"}));
  results_->footer("Example: flange plot results results.h5 --var wheelset1/left/Q,wheelset1/right/Q --vs distance -o q.png");
  track_ = app_->add_subcommand("track", "plan view, curvature and cant against distance");
  AddCommon(track_, &file_, &out_, &width_, &height_, &title_);
  irregularities_ = app_->add_subcommand("irregularities", "irregularities of both rails and their PSD against the target spectrum");
  AddCommon(irregularities_, &file_, &out_, &width_, &height_, &title_);
  derailment_ = app_->add_subcommand("derailment", "derailment quotients of a wheelset with their limits (§1.4.3.1.4)");
  AddCommon(derailment_, &file_, &out_, &width_, &height_, &title_);
  derailment_->add_option("--wheelset", wheelset_, "wheelset, counted from the front from 1 (default 1)");
  derailment_->add_option("--vs", vs_, "abscissa: time or distance")->check(CLI::IsMember({"time", "distance"}));
  gangway_ = app_->add_subcommand("gangway", "a wheelset's lateral motion inside the flangeway (Figure 1.245)");
  AddCommon(gangway_, &file_, &out_, &width_, &height_, &title_);
  gangway_->add_option("--wheelset", wheelset_, "wheelset, counted from the front from 1 (default 1)");
  gangway_->add_option("--vs", vs_, "abscissa: time or distance")->check(CLI::IsMember({"time", "distance"}));
  pair_ = app_->add_subcommand("pair", "a profile pair: contact points, rolling radius difference, contact angles, conicity");
  AddCommon(pair_, &file_, &out_, &width_, &height_, &title_);
  contact_ = app_->add_subcommand("contact", "cross-section of a wheel on its rail at a time, with the contact forces");
  AddCommon(contact_, &file_, &out_, &width_, &height_, &title_);
  contact_->add_option("--time", time_, "time of the run (s)")->required();
  contact_->add_option("--wheel", wheel_, "wheelset number and side, e.g. 1L or 3R (default 1L)");
  contact_->add_option("--table", table_, "contact table of the run (default: the one the results name)");
  profile_ = app_->add_subcommand("profile", "wheel and rail profiles drawn to scale, with their curvature");
  profile_->add_option("profiles", profiles_, "profile files (.prf, MiniProf, SIMPACK, text) or standard names (s1002, 60e1, ...)")
      ->required();
  profile_->add_option("-o,--out", out_, "figure: .png, .svg or .pdf")->required();
  profile_->add_option("--width", width_, "width in pixels (PNG) or points (SVG, PDF), default 1200");
  profile_->add_option("--height", height_, "height, default 800");
  profile_->add_option("--title", title_, "title above the figure (default: the profiles' names)");
  profile_->footer("Example: flange plot profile s1002 worn.whl 60e1 -o profiles.png");
  patch_ = app_->add_subcommand("patch", "a contact patch at a time: adhesion and slip zones, traction (FASTSIM)");
  AddCommon(patch_, &file_, &out_, &width_, &height_, &title_);
  patch_->add_option("--time", time_, "time of the run (s)")->required();
  patch_->add_option("--wheel", wheel_, "wheelset number and side, e.g. 1L or 3R (default 1L)");
  patch_->add_option("--contact", slot_, "tread or flange (default the one carrying more load)")
      ->check(CLI::IsMember({"tread", "flange"}));
  patch_->footer("Example: flange plot patch results.h5 --time 5.0 --wheel 1L -o patch.png");
}

int PlotCommand::Run() {
  if (results_->parsed()) return Results();
  if (track_->parsed()) return Track();
  if (derailment_->parsed()) return Derailment();
  if (contact_->parsed()) return Contact();
  if (patch_->parsed()) return Patch();
  if (profile_->parsed()) return Profiles();
  if (pair_->parsed()) return Pair();
  if (gangway_->parsed()) return Gangway();
  return Irregularities();
}

int PlotCommand::Results() {
  const h5::Reader in(file_, h5::kResultsKind, h5::kResultsVersion);
  const std::string xname = vs_ == "distance" ? "/distance" : "/time";
  const h5::Dataset x = in.ReadDataset(xname);
  // curves grouped by units, one panel per unit
  std::vector<std::string> units;
  std::map<std::string, render::Panel> by_units;
  for (std::string v : vars_) {
    if (v.empty()) continue;
    if (v.front() != '/') v = "/" + v;
    if (!in.HasObject(v)) throw InputError(file_, v, "no such variable (see the datasets with h5ls -r " + file_ + ")");
    const h5::Dataset d = in.ReadDataset(v);
    if (d.values.size() != x.values.size())
      throw InputError(file_, v, "has " + std::to_string(d.values.size()) + " values, " + xname + " has " +
                                     std::to_string(x.values.size()) + " (not a time history)");
    if (!by_units.count(d.units)) {
      units.push_back(d.units);
      render::Panel p;
      p.x_label = Axis(vs_, x.units);
      by_units[d.units] = p;
    }
    render::Panel& p = by_units[d.units];
    p.series.push_back({v.substr(1), x.values, d.values});
    // one curve: its name on the axis; several: their units (the legend names them)
    p.y_label = p.series.size() == 1 ? Axis(v.substr(1), d.units) : "(" + d.units + ")";
  }
  if (units.empty()) throw std::invalid_argument("--var: no variable given");
  std::vector<render::Panel> panels;
  for (const std::string& u : units) panels.push_back(by_units[u]);
  render::FigureOptions o;
  o.width = width_;
  o.height = height_;
  o.title = title_.empty() ? file_ : title_;
  render::WriteFigure(out_, o, panels);
  std::printf("%s: %zu variable(s) in %zu panel(s) -> %s\n", file_.c_str(), vars_.size(), panels.size(), out_.c_str());
  return kExitOk;
}

int PlotCommand::Track() {
  const TrackFileData t = ReadTrackFile(file_);
  render::Panel plan, curv, cant;
  plan.x_label = "x (m)";
  plan.y_label = "y (m)";
  plan.series.push_back({"centre line", t.x, t.y});
  curv.x_label = "distance s (m)";
  curv.y_label = "curvature (1/m, + left)";
  curv.series.push_back({"curvature", t.s, t.curvature});
  cant.x_label = "distance s (m)";
  cant.y_label = "rail height from cant (m)";
  cant.series.push_back({"left rail", t.s, t.cant_left});
  cant.series.push_back({"right rail", t.s, t.cant_right});
  render::FigureOptions o;
  o.width = width_;
  o.height = std::max(height_, 900);
  o.title = title_.empty() ? (t.name.empty() ? file_ : t.name) : title_;
  render::WriteFigure(out_, o, {plan, curv, cant});
  std::printf("%s: plan, curvature and cant over %.0f m -> %s\n", file_.c_str(), t.s.back() - t.s.front(), out_.c_str());
  return kExitOk;
}

int PlotCommand::Irregularities() {
  const IrregularityFileData d = ReadIrregularityFile(file_);
  auto mm = [](const std::vector<double>& v) {
    std::vector<double> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = 1e3 * v[i];
    return out;
  };
  render::Panel vert, lat;
  vert.x_label = lat.x_label = "distance s (m)";
  vert.y_label = "vertical (mm, + up)";
  lat.y_label = "lateral (mm, + left)";
  vert.series = {{"left rail", d.s, mm(d.vertical_left)}, {"right rail", d.s, mm(d.vertical_right)}};
  lat.series = {{"left rail", d.s, mm(d.lateral_left)}, {"right rail", d.s, mm(d.lateral_right)}};
  std::vector<render::Panel> panels{vert, lat};
  // the realisation's spectra against its target, when it was made from one
  std::string note;
  if (d.text.count("spectrum")) try {
    const tracks::RealisationSpectra r = tracks::EstimateSpectra(d, file_);
    render::Panel psd;
    psd.x_label = "wavenumber (rad/m)";
    psd.y_label = "PSD (m² / (rad/m))";
    psd.log_x = psd.log_y = true;
    int colour = 0;
    for (const tracks::ComponentSpectra& c : r.components) {
      if (!c.has_target) continue;
      // inside the band it was made in (beyond it the target is 0)
      render::Series e{std::string(tracks::ComponentName(c.component)) + " (Welch)", {}, {}};
      render::Series t{"target", {}, {}};
      for (std::size_t i = 0; i < c.estimate.omega.size(); ++i) {
        const double w = c.estimate.omega[i];
        if (w < r.omega_min || w > r.omega_max) continue;
        e.x.push_back(w);
        e.y.push_back(c.estimate.psd[i]);
        t.x.push_back(w);
        t.y.push_back(c.target[i]);
      }
      e.colour = t.colour = colour++;
      t.dashed = true;
      psd.series.push_back(e);
      psd.series.push_back(t);
    }
    if (!psd.series.empty()) panels.push_back(psd);
  } catch (const InputError& e) {
    note = std::string(" (no PSD panel: ") + e.what() + ")";
  }
  render::FigureOptions o;
  o.width = width_;
  o.height = panels.size() > 2 ? std::max(height_, 1100) : height_;
  o.title = title_.empty() ? file_ : title_;
  render::WriteFigure(out_, o, panels);
  std::printf("%s: irregularities over %.0f m%s -> %s\n", file_.c_str(), d.s.back() - d.s.front(),
              panels.size() > 2 ? " and their PSD against the target" : note.c_str(), out_.c_str());
  return kExitOk;
}

int PlotCommand::Derailment() {
  const h5::Reader in(file_, h5::kResultsKind, h5::kResultsVersion);
  const std::string xname = vs_ == "distance" ? "/distance" : "/time";
  const h5::Dataset x = in.ReadDataset(xname);
  const std::string base = "/wheelset" + std::to_string(wheelset_);
  if (!in.HasObject(base + "/left/L_over_V"))
    throw InputError(file_, base, "no such wheelset in the results (wheelsets count from 1)");
  auto series = [&](const std::string& name, const std::string& label, int colour) {
    render::Series s{label, x.values, in.ReadDataset(name).values};
    s.colour = colour;
    return s;
  };
  auto level = [&](double v, const std::string& label, int colour) {
    render::Series s{label, {x.values.front(), x.values.back()}, {v, v}};
    s.dashed = true;
    s.colour = colour;
    return s;
  };
  const double q0l = in.ReadNumberAttribute("/", "nadal_limit_left"), q0r = in.ReadNumberAttribute("/", "nadal_limit_right");
  render::Panel nadal, russian;
  nadal.x_label = russian.x_label = Axis(vs_, x.units);
  nadal.y_label = "Y/Q and Weinstock";
  nadal.series = {series(base + "/left/L_over_V", "Y/Q left", 0), series(base + "/right/L_over_V", "Y/Q right", 1),
                  level(q0l, "Nadal limit q0 left " + FormatNumber(q0l, 4), 0)};
  if (std::abs(q0r - q0l) > 1e-9) nadal.series.push_back(level(q0r, "Nadal limit q0 right " + FormatNumber(q0r, 4), 1));
  if (in.HasObject(base + "/weinstock")) {
    nadal.series.push_back(series(base + "/weinstock", "Weinstock", 2));
    nadal.series.push_back(level(1.0, "Weinstock limit 1", 2));
  }
  russian.y_label = "safety factor (capped at 5)";
  russian.series = {series(base + "/left/safety_factor", "S_RU left", 0),
                    series(base + "/right/safety_factor", "S_RU right", 1),
                    series(base + "/left/safety_factor_refined", "S_RU,r left", 4),
                    series(base + "/right/safety_factor_refined", "S_RU,r right", 5), level(1.0, "limit 1", 7)};
  std::vector<render::Panel> panels{nadal, russian};
  // the combined factor and the lift past the critical position (eq. 1.10-1.11), in newer results
  if (in.HasObject(base + "/left/safety_factor_combined")) {
    render::Panel combined, lift;
    combined.x_label = lift.x_label = nadal.x_label;
    combined.y_label = "combined safety factor S_comb";
    combined.series = {series(base + "/left/safety_factor_combined", "S_comb left", 0),
                       series(base + "/right/safety_factor_combined", "S_comb right", 1), level(1.0, "limit 1", 7)};
    lift.y_label = "wheel lift past the critical position (mm)";
    for (const char* side : {"left", "right"}) {
      render::Series z = series(base + "/" + side + "/wheel_lift", std::string("lift ") + side, side[0] == 'l' ? 0 : 1);
      for (double& v : z.y) v *= 1e3;
      lift.series.push_back(z);
    }
    lift.series.push_back(level(0.0, "critical position", 7));
    panels.push_back(combined);
    panels.push_back(lift);
  }
  render::FigureOptions o;
  o.width = width_;
  o.height = std::max(height_, 300 * static_cast<int>(panels.size()));
  o.title = title_.empty() ? file_ + ", wheelset " + std::to_string(wheelset_) : title_;
  render::WriteFigure(out_, o, panels);
  std::printf("%s: derailment quotients of wheelset %d -> %s\n", file_.c_str(), wheelset_, out_.c_str());
  return kExitOk;
}

int PlotCommand::Gangway() {
  const h5::Reader in(file_, h5::kResultsKind, h5::kResultsVersion);
  const std::string xname = vs_ == "distance" ? "/distance" : "/time";
  const h5::Dataset x = in.ReadDataset(xname);
  const std::string base = "/wheelset" + std::to_string(wheelset_);
  const std::string body = "/bodies/wheelset_" + std::to_string(wheelset_) + "/y";
  if (!in.HasObject(base + "/left/irregularity_lateral") || !in.HasObject(body))
    throw InputError(file_, base, "no such wheelset with its track data in the results (wheelsets count from 1)");
  for (const char* a : {"flange_clearance_left_m", "flange_clearance_right_m"})
    if (!in.HasAttribute("/", a))
      throw InputError(file_, "/", std::string("no attribute '") + a + "' (the profile pair has no two-point contact)");
  const double cl = in.ReadNumberAttribute("/", "flange_clearance_left_m"),
               cr = in.ReadNumberAttribute("/", "flange_clearance_right_m");
  auto mm = [&](const std::string& n) {
    std::vector<double> v = in.ReadDataset(n).values;
    for (double& e : v) e *= 1e3;
    return v;
  };
  // where each flange touches: the rail's lateral irregularity and deflection
  // (outward) and the flange clearance
  const std::vector<double> il = mm(base + "/left/irregularity_lateral"), ir = mm(base + "/right/irregularity_lateral");
  const std::vector<double> ul = mm(base + "/left/rail_lateral_deflection"), ur = mm(base + "/right/rail_lateral_deflection");
  render::Series left{"left flange contact", x.values, {}}, right{"right flange contact", x.values, {}},
      ws{"wheelset lateral position", x.values, mm(body)};
  for (std::size_t i = 0; i < il.size(); ++i) {
    left.y.push_back(il[i] + ul[i] + 1e3 * cl);
    right.y.push_back(ir[i] - ur[i] - 1e3 * cr);
  }
  left.colour = right.colour = 7;
  right.dashed = true;
  ws.colour = 0;
  render::Panel p;
  p.x_label = Axis(vs_, x.units);
  p.y_label = "lateral (mm, + left)";
  p.series = {ws, left, right};
  render::FigureOptions o;
  o.width = width_;
  o.height = height_;
  o.title = title_.empty() ? file_ + ", wheelset " + std::to_string(wheelset_) + " in its flangeway" : title_;
  render::WriteFigure(out_, o, {p});
  std::printf("%s: wheelset %d in its flangeway (clearance %.2f / %.2f mm) -> %s\n", file_.c_str(), wheelset_, 1e3 * cl,
              1e3 * cr, out_.c_str());
  return kExitOk;
}

int PlotCommand::Pair() {
  const h5::Reader in(file_, "pair-analysis", 1);
  auto mm = [&](const std::string& name) {
    std::vector<double> v = in.ReadDataset(name).values;
    for (double& x : v) x *= 1e3;
    return v;
  };
  auto deg = [&](const std::string& name) {
    std::vector<double> v = in.ReadDataset(name).values;
    for (double& x : v) x *= 180.0 / M_PI;
    return v;
  };
  const std::vector<double> y = mm("/y");
  // the "all contacts" view (Figure 1.113) of the left wheel: the rail, the
  // wheel drawn centred and lifted by a gap, and for a set of shifts a line
  // from the contact point on the rail to the same contact point on the wheel
  render::Panel points;
  points.x_label = "y (mm, rail profile frame, left rail)";
  points.y_label = "z (mm)";
  points.equal_aspect = true;
  const std::vector<double> yr = mm("/left/y_rail"), zr = mm("/left/z_rail"), yw = mm("/left/y_wheel"), zw = mm("/left/z_wheel");
  std::size_t centre = 0;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (std::abs(y[i]) < std::abs(y[centre])) centre = i;
  constexpr double kGap = 12.0;  // mm between the drawn wheel and rail, so the lines show
  const double dy = yr[centre] - yw[centre], dz = zr[centre] - zw[centre] + kGap;
  if (in.HasObject("/left/wheel_profile")) {
    const ProfileData rail = ReadProfileDataset(in, file_, "/left/rail_profile", ProfileKind::kRail);
    const ProfileData wheel = ReadProfileDataset(in, file_, "/left/wheel_profile", ProfileKind::kWheel);
    render::Series r{"rail " + rail.name, rail.y_mm, rail.z_mm}, w{"wheel " + wheel.name + " (centred, lifted " + FormatNumber(kGap) + " mm)", {}, {}};
    r.colour = 7;
    w.colour = 0;
    for (std::size_t i = 0; i < wheel.y_mm.size(); ++i) {
      w.x.push_back(wheel.y_mm[i] + dy);
      w.y.push_back(wheel.z_mm[i] + dz);
    }
    points.series = {r, w};
  }
  // about 25 shifts, and every shift in flange contact so the jump shows
  render::Series links{"contact point pairs (every " + FormatNumber(std::max(1.0, std::round(static_cast<double>(y.size()) / 25.0)) * (y.size() > 1 ? y[1] - y[0] : 0.0)) + " mm of shift)", {}, {}};
  links.colour = 1;
  const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(static_cast<double>(y.size()) / 25.0)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < y.size(); ++i) {
    if ((i + centre) % every != 0) continue;
    for (double v : {yr[i], yw[i] + dy, nan}) links.x.push_back(v);
    for (double v : {zr[i], zw[i] + dz, nan}) links.y.push_back(v);
  }
  points.series.push_back(links);
  render::Panel rrd, angle, conicity;
  rrd.x_label = angle.x_label = "lateral shift y (mm)";
  rrd.y_label = "rolling radius difference (mm)";
  rrd.series = {{"r_left - r_right", y, mm("/dr")}};
  const double lambda = in.ReadNumberAttribute("/", "lambda");
  render::Series linear{"2 lambda y, lambda " + FormatNumber(lambda, 4), y, {}};
  for (double v : y) linear.y.push_back(2.0 * lambda * v);
  linear.dashed = true;
  rrd.series.push_back(linear);
  angle.y_label = "contact angle (deg)";
  angle.series = {{"left", y, deg("/left/contact_angle")}, {"right", y, deg("/right/contact_angle")}};
  // E(y) = (beta_l - beta_r)/2 e0 and its linearisation epsilon y (§1.3.1.1.3.2)
  render::Panel e_panel;
  e_panel.x_label = rrd.x_label;
  e_panel.y_label = "E(y) (mm rad)";
  const double epsilon = in.ReadNumberAttribute("/", "epsilon");
  render::Series e_lin{"epsilon y, epsilon " + FormatNumber(epsilon, 4), y, {}};
  for (double v : y) e_lin.y.push_back(epsilon * v);
  e_lin.dashed = true;
  e_panel.series = {{"E(y)", y, mm("/e")}, e_lin};
  conicity.x_label = "amplitude (mm)";
  conicity.y_label = "equivalent conicity (EN 15302)";
  conicity.series = {{"tan gamma_e", mm("/conicity/amplitude"), in.ReadDataset("/conicity/tan_gamma_e").values}};
  render::FigureOptions o;
  o.width = width_;
  o.height = std::max(height_, 1500);
  o.title = title_.empty() ? file_ : title_;
  render::WriteFigure(out_, o, {points, rrd, angle, e_panel, conicity});
  std::printf("%s: contact points, dr, contact angles, E(y) and conicity -> %s\n", file_.c_str(), out_.c_str());
  return kExitOk;
}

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
  if (!in.HasObject(base + "tread/y_rail")) throw InputError(file, base, "no such wheel in the results");
  return {base, side};
}

// The output step nearest `time`, refused outside the run; t gets the times
std::size_t NearestStep(const h5::Reader& in, const std::string& file, double time, std::vector<double>* t) {
  *t = in.ReadDataset("/time").values;
  const double step = t->size() > 1 ? (*t)[1] - (*t)[0] : 0.0;
  if (t->empty() || time < t->front() - 0.5 * step || time > t->back() + 0.5 * step)
    throw InputError(file, "/time", "t = " + std::to_string(time) + " s is outside the run (" + std::to_string(t->front()) +
                                        " .. " + std::to_string(t->back()) + " s)");
  std::size_t k = 0;
  for (std::size_t i = 1; i < t->size(); ++i)
    if (std::abs((*t)[i] - time) < std::abs((*t)[k] - time)) k = i;
  return k;
}

// an arrow from (x0, y0) by (dx, dy) as line pieces broken by NaN
void AddArrow(render::Series* out, double x0, double y0, double dx, double dy, double max_head) {
  const double len = std::hypot(dx, dy), nan = std::numeric_limits<double>::quiet_NaN();
  if (len < 1e-9) return;
  const double ux = dx / len, uy = dy / len, head = std::min(max_head, 0.4 * len);
  for (double v : {x0, x0 + dx, nan, x0 + dx, x0 + dx - head * (ux + 0.5 * uy), nan, x0 + dx, x0 + dx - head * (ux - 0.5 * uy), nan})
    out->x.push_back(v);
  for (double v : {y0, y0 + dy, nan, y0 + dy, y0 + dy - head * (uy - 0.5 * ux), nan, y0 + dy, y0 + dy - head * (uy + 0.5 * ux), nan})
    out->y.push_back(v);
}

}  // namespace

int PlotCommand::Contact() {
  const h5::Reader in(file_, h5::kResultsKind, h5::kResultsVersion);
  const auto [base, side] = WheelGroup(in, file_, wheel_);
  const std::size_t digits = wheel_.size() - 1;
  std::vector<double> t;
  const std::size_t k = NearestStep(in, file_, time_, &t);
  // the profiles, from the run's contact table
  std::filesystem::path table = table_.empty() ? std::filesystem::path(in.ReadStringAttribute("/", "contact_table"))
                                               : std::filesystem::path(table_);
  if (table_.empty() && !std::filesystem::exists(table) && table.is_relative())
    table = std::filesystem::path(file_).parent_path() / table;
  if (!std::filesystem::exists(table))
    throw InputError(file_, "contact_table", "the run's contact table " + table.string() + " is not there; give it with --table");
  const ContactTableData data = ReadContactTable(table);
  const ProfileData& rail = data.side[static_cast<std::size_t>(side)].rail;
  const ProfileData& wheel = data.side[static_cast<std::size_t>(side)].wheel;
  struct Point {
    bool active;
    double yr, zr, yw, zw, normal, fy;
  };
  auto at = [&](const std::string& slot) {
    auto v = [&](const char* f) { return in.ReadDataset(base + slot + "/" + f).values[k] ; };
    return Point{v("active") > 0.5, 1e3 * v("y_rail"), 1e3 * v("z_rail"), 1e3 * v("y_wheel"), 1e3 * v("z_wheel"),
                 v("normal_force"), v("creep_force_y")};
  };
  const Point tread = at("tread"), flange = at("flange");
  if (!tread.active && !flange.active)
    throw InputError(file_, base, "the wheel has no contact at t = " + std::to_string(t[k]) + " s (lifted off its rail)");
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
  render::Series rail_line{"rail " + rail.name, rail.y_mm, rail.z_mm}, wheel_line{"wheel " + wheel.name, {}, {}};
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
  render::Series normal{"normal force (20 mm per 100 kN)", {}, {}}, creep{"lateral creep force", {}, {}};
  normal.colour = 1;
  creep.colour = 2;
  auto arrow = [](render::Series* out, double x0, double y0, double dx, double dy) { AddArrow(out, x0, y0, dx, dy, 2.0); };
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
  render::Panel panel;
  panel.x_label = "y (mm, rail profile frame)";
  panel.y_label = "z (mm)";
  panel.equal_aspect = true;
  panel.series = {rail_line, wheel_line};
  if (!normal.x.empty()) panel.series.push_back(normal);
  if (!creep.x.empty()) panel.series.push_back(creep);
  render::FigureOptions o;
  o.width = width_;
  o.height = height_;
  char title[256];
  std::snprintf(title, sizeof title, "wheelset %s %s at t = %.3f s: %s", wheel_.substr(0, digits).c_str(),
                side == 0 ? "left" : "right", t[k], forces.c_str());
  o.title = title_.empty() ? title : title_;
  render::WriteFigure(out_, o, {panel});
  std::printf("%s: %s -> %s\n", file_.c_str(), title, out_.c_str());
  return kExitOk;
}

int PlotCommand::Profiles() {
  // wheels and rails in their own panels, each drawn to scale, and below
  // each its profiles' curvature (the spline's, as the contact search sees it)
  std::vector<Profile> wheels, rails;
  std::string names;
  for (const std::string& arg : profiles_) {
    ProfileData d = std::filesystem::exists(arg) ? ImportProfile(arg, ImportOptions{})
                                                 : MakeStandardProfile(FindStandardProfile(arg).name);
    if (d.name.empty()) d.name = std::filesystem::path(arg).stem().string();
    names += (names.empty() ? "" : ", ") + d.name;
    (d.kind == ProfileKind::kWheel ? wheels : rails).emplace_back(std::move(d));
  }
  std::vector<render::Panel> panels;
  for (const std::vector<Profile>* group : {&wheels, &rails}) {
    if (group->empty()) continue;
    const bool wheel = group == &wheels;
    render::Panel shape, curvature;
    shape.x_label = wheel ? "y (mm, wheel profile frame: toward the flange)" : "y (mm, rail profile frame: toward the track inside)";
    shape.y_label = wheel ? "z (mm, wheel)" : "z (mm, rail)";
    shape.equal_aspect = true;
    curvature.x_label = shape.x_label;
    curvature.y_label = "curvature (1/m, convex > 0)";
    for (const Profile& p : *group) {
      shape.series.push_back({p.name(), p.data().y_mm, p.data().z_mm});
      render::Series k{p.name(), {}, {}};
      for (double y = p.y_min(); y <= p.y_max(); y += 0.1) {
        k.x.push_back(y);
        k.y.push_back(1e3 * p.Curvature(y));
      }
      curvature.series.push_back(k);
    }
    panels.push_back(shape);
    panels.push_back(curvature);
  }
  render::FigureOptions o;
  o.width = width_;
  o.height = std::max(height_, 500 * static_cast<int>(panels.size() / 2));
  o.title = title_.empty() ? names : title_;
  render::WriteFigure(out_, o, panels);
  std::printf("%s: %zu wheel and %zu rail profiles -> %s\n", names.c_str(), wheels.size(), rails.size(), out_.c_str());
  return kExitOk;
}

int PlotCommand::Patch() {
  const h5::Reader in(file_, h5::kResultsKind, h5::kResultsVersion);
  const auto [base, side] = WheelGroup(in, file_, wheel_);
  std::vector<double> t;
  const std::size_t k = NearestStep(in, file_, time_, &t);
  auto v = [&](const std::string& slot, const char* f) { return in.ReadDataset(base + slot + "/" + f).values[k]; };
  std::string slot = slot_;
  if (slot.empty()) slot = v("flange", "active") > 0.5 && v("flange", "normal_force") > v("tread", "normal_force") ? "flange" : "tread";
  if (v(slot, "active") < 0.5)
    throw InputError(file_, base + slot, "the " + slot + " contact carries no load at t = " + std::to_string(t[k]) + " s");
  // FASTSIM on a fine grid for the recorded patch and creepages (steel, §1.3.1.2.2)
  runtime::PatchInput p;
  p.a = v(slot, "semi_axis_a");
  p.b = v(slot, "semi_axis_b");
  p.normal_force = v(slot, "normal_force");
  p.friction = v(slot, "friction");
  const runtime::Creepage c{v(slot, "creepage_x"), v(slot, "creepage_y"), v(slot, "spin")};
  const runtime::FastsimOptions grid{24, 48};
  const runtime::PatchTraction field = runtime::FastsimTraction(p, c, grid);
  render::Series ellipse{"patch edge", {}, {}}, stick{"adhesion", {}, {}}, slip{"slip", {}, {}};
  render::Series traction{"traction on the wheel", {}, {}};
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
  for (std::size_t i = 0; i < field.x.size(); ++i) {
    render::Series& zone = field.slip[i] ? slip : stick;
    zone.x.push_back(1e3 * field.x[i]);
    zone.y.push_back(1e3 * field.y[i]);
    const std::size_t strip = i / static_cast<std::size_t>(grid.elements), element = i % static_cast<std::size_t>(grid.elements);
    if (strip % 3 == 1 && element % 4 == 2)
      AddArrow(&traction, 1e3 * field.x[i], 1e3 * field.y[i], arrow_scale * field.px[i], arrow_scale * field.py[i], 0.15e3 * p.b);
  }
  render::Panel map;
  map.x_label = "x along the rolling direction (mm)";
  map.y_label = "y across it (mm)";
  map.equal_aspect = true;
  map.series = {ellipse};
  if (!stick.x.empty()) map.series.push_back(stick);
  if (!slip.x.empty()) map.series.push_back(slip);
  if (!traction.x.empty()) map.series.push_back(traction);
  // the strips nearest the centre line: traction against the bound mu p(x)
  render::Panel strip;
  strip.x_label = map.x_label;
  strip.y_label = "tangential stress (MPa)";
  const std::size_t mid = static_cast<std::size_t>(grid.strips / 2);
  render::Series tau{"|traction|, centre strip", {}, {}}, bound{"friction bound mu p", {}, {}};
  bound.dashed = true;
  const double p0 = 2.0 * p.normal_force / (M_PI * p.a * p.b);
  for (int i = 0; i < grid.elements; ++i) {
    const std::size_t e = mid * static_cast<std::size_t>(grid.elements) + static_cast<std::size_t>(i);
    tau.x.push_back(1e3 * field.x[e]);
    tau.y.push_back(1e-6 * std::hypot(field.px[e], field.py[e]));
    const double y = field.y[e], x = field.x[e];
    bound.x.push_back(1e3 * x);
    bound.y.push_back(1e-6 * p.friction * p0 * std::max(0.0, 1.0 - (x / p.a) * (x / p.a) - (y / p.b) * (y / p.b)));
  }
  strip.series = {tau, bound};
  render::FigureOptions o;
  o.width = width_;
  o.height = std::max(height_, 1000);
  char title[320];
  std::snprintf(title, sizeof title,
                "wheelset %s %s, %s contact at t = %.3f s\nN %.1f kN, a %.2f mm, b %.2f mm, xi %.2e, eta %.2e, "
                "spin %.3f 1/m\nFASTSIM (24 x 48): Fx %.2f kN, Fy %.2f kN, adhesion %.0f %% of the elements; "
                "the run: Fx %.2f kN, Fy %.2f kN",
                wheel_.substr(0, wheel_.size() - 1).c_str(), side == 0 ? "left" : "right", slot.c_str(), t[k],
                1e-3 * p.normal_force, 1e3 * p.a, 1e3 * p.b, c.xi, c.eta, c.phi, 1e-3 * field.force.fx, 1e-3 * field.force.fy,
                100.0 * field.force.adhesion_fraction, 1e-3 * v(slot, "creep_force_x"), 1e-3 * v(slot, "creep_force_y"));
  o.title = title_.empty() ? title : title_;
  render::WriteFigure(out_, o, {map, strip});
  std::string line(title);
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::printf("%s: %s -> %s\n", file_.c_str(), line.c_str(), out_.c_str());
  return kExitOk;
}

ReportCommand::ReportCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("report", "a folder of standard figures of a results file with an index page");
  app_->add_option("file", file_, "results HDF5 file (flange run)")->required();
  app_->add_option("-o,--out", out_, "report folder (created)")->required();
  app_->add_option("--table", table_, "contact table of the run (default: the one the results name)");
  app_->footer("Example: flange report results.h5 -o report/");
}

int ReportCommand::Run() {
  const h5::Reader in(file_, h5::kResultsKind, h5::kResultsVersion);
  const std::filesystem::path dir(out_);
  std::filesystem::create_directories(dir);
  PlotCommand plot;
  plot.file_ = file_;
  plot.table_ = table_;
  plot.vs_ = "distance";
  std::vector<std::pair<std::string, std::string>> figures;  // file, caption
  auto draw = [&](const std::string& name, const std::string& caption, int (PlotCommand::*f)()) {
    plot.out_ = (dir / name).string();
    plot.title_.clear();
    (plot.*f)();
    figures.emplace_back(name, caption);
  };
  // the largest values and where they are
  struct Peak {
    double value = -1.0, time = 0.0;
    std::string where;
  };
  Peak q, y, lv, weinstock;
  Peak safety{1e300, 0.0, ""};
  const std::vector<double> t = in.ReadDataset("/time").values;
  auto scan = [&](const std::string& name, const std::string& where, Peak* p, bool smallest = false) {
    if (!in.HasObject(name)) return;
    const std::vector<double> v = in.ReadDataset(name).values;
    for (std::size_t i = 0; i < v.size() && i < t.size(); ++i) {
      const double a = smallest ? v[i] : std::abs(v[i]);
      if (smallest ? a < p->value : a > p->value) *p = {a, t[i], where};
    }
  };
  int wheelsets = 0;
  while (in.HasObject("/wheelset" + std::to_string(wheelsets + 1) + "/left/Q")) ++wheelsets;
  if (wheelsets == 0) throw InputError(file_, "/wheelset1/left/Q", "no wheel forces in the results");
  for (int k = 1; k <= wheelsets; ++k) {
    const std::string ws = "/wheelset" + std::to_string(k);
    for (const char* side : {"left", "right"}) {
      const std::string where = "wheelset " + std::to_string(k) + " " + side;
      scan(ws + "/" + side + "/Q", where, &q);
      scan(ws + "/" + side + "/Y", where, &y);
      scan(ws + "/" + side + "/L_over_V", where, &lv);
      scan(ws + "/" + side + "/safety_factor", where, &safety, true);
    }
    scan(ws + "/weinstock", "wheelset " + std::to_string(k), &weinstock);
    plot.vars_ = {ws.substr(1) + "/left/Q", ws.substr(1) + "/right/Q", ws.substr(1) + "/left/Y", ws.substr(1) + "/right/Y"};
    draw("wheel_forces_" + std::to_string(k) + ".png", "wheel forces Q and Y of wheelset " + std::to_string(k),
         &PlotCommand::Results);
    plot.wheelset_ = k;
    if (in.HasObject(ws + "/weinstock"))
      draw("derailment_" + std::to_string(k) + ".png", "derailment criteria of wheelset " + std::to_string(k) + " with their limits",
           &PlotCommand::Derailment);
    if (in.HasAttribute("/", "flange_clearance_left_m") && in.HasObject("/bodies/wheelset_" + std::to_string(k) + "/y"))
      draw("gangway_" + std::to_string(k) + ".png", "wheelset " + std::to_string(k) + " in its flangeway",
           &PlotCommand::Gangway);
  }
  if (in.HasObject("/bodies/car_body/y_acceleration")) {
    plot.vars_ = {"bodies/car_body/y_acceleration", "bodies/car_body/z_acceleration"};
    draw("car_body_accelerations.png", "car body accelerations at its centre of gravity (track frame)",
         &PlotCommand::Results);
  }
  // the contact window where Y/Q is largest (needs the run's contact table)
  std::string contact_note;
  if (lv.value > 0.0) {
    const std::size_t sp = lv.where.rfind(' ');
    plot.wheel_ = lv.where.substr(std::string("wheelset ").size(), sp - std::string("wheelset ").size()) +
                  (lv.where.substr(sp + 1) == "left" ? "L" : "R");
    plot.time_ = lv.time;
    try {
      draw("contact_max_y_over_q.png", "contact at the largest Y/Q (" + lv.where + ", t = " + FormatNumber(lv.time) + " s)",
           &PlotCommand::Contact);
      draw("patch_max_y_over_q.png", "contact patch there: adhesion and slip (FASTSIM)", &PlotCommand::Patch);
    } catch (const InputError& e) {
      contact_note = std::string("\nNo contact window: ") + e.what() + "\n";
    }
  }
  // the index: the same facts as Markdown and as HTML
  auto num = [&](const char* a) { return in.HasAttribute("/", a) ? in.ReadNumberAttribute("/", a) : 0.0; };
  auto fmt = [](const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  const std::string title = "Run report: " + std::filesystem::path(file_).filename().string();
  const std::vector<std::string> facts = {
      "status: " + in.ReadStringAttribute("/", "status"),
      "vehicle: " + in.ReadStringAttribute("/", in.HasAttribute("/", "vehicle_name") ? "vehicle_name" : "vehicle") +
          ", track: " + (in.HasAttribute("/", "track") ? in.ReadStringAttribute("/", "track") : std::string("tangent")),
      "simulated " + fmt("%.3f", t.empty() ? 0.0 : t.back()) + " s in " + fmt("%.3f", num("wall_time_s")) + " s wall; " +
          fmt("%.0f", num("solver_steps")) + " steps, " + fmt("%.0f", num("solver_rhs_evaluations")) +
          " right-hand sides, " + fmt("%.0f", num("solver_jacobian_evaluations")) + " Jacobians"};
  struct Row {
    std::string quantity, value;
    const Peak* peak;
  };
  const std::vector<Row> rows = {{"Q (kN)", fmt("%.1f", 1e-3 * q.value), &q},
                                 {"Y (kN)", fmt("%.1f", 1e-3 * y.value), &y},
                                 {"Y/Q", fmt("%.3f", lv.value), &lv},
                                 {"Weinstock", fmt("%.3f", std::max(weinstock.value, 0.0)), &weinstock},
                                 {"smallest safety factor S_RU", fmt("%.2f", safety.value), &safety}};
  const std::string limits =
      "Nadal limit q0: " + fmt("%.3f", num("nadal_limit_left")) + " left, " + fmt("%.3f", num("nadal_limit_right")) + " right.";
  std::string md = "# " + title + "\n\n";
  for (const std::string& f : facts) md += "- " + f + "\n";
  md += "\n| quantity | largest | where | t (s) |\n|---|---|---|---|\n";
  for (const Row& r : rows) md += "| " + r.quantity + " | " + r.value + " | " + r.peak->where + " | " + fmt("%.3f", r.peak->time) + " |\n";
  md += "\n" + limits + "\n" + contact_note + "\n## Figures\n\n";
  for (const auto& [name, caption] : figures) md += "### " + caption + "\n\n![" + caption + "](" + name + ")\n\n";
  WriteTextAtomically(dir / "index.md", md);
  // HTML for a browser with the figures inline; text escaped for &, < and >
  auto esc = [](std::string v) {
    std::string o;
    for (char c : v) o += c == '&' ? std::string("&amp;") : c == '<' ? std::string("&lt;") : c == '>' ? std::string("&gt;") : std::string(1, c);
    return o;
  };
  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + esc(title) +
                     "</title>\n<style>body{font-family:sans-serif;max-width:1250px;margin:auto}table{border-collapse:collapse}"
                     "td,th{border:1px solid #999;padding:3px 8px}img{max-width:100%}</style></head><body>\n<h1>" +
                     esc(title) + "</h1>\n<ul>\n";
  for (const std::string& f : facts) html += "<li>" + esc(f) + "</li>\n";
  html += "</ul>\n<table>\n<tr><th>quantity</th><th>largest</th><th>where</th><th>t (s)</th></tr>\n";
  for (const Row& r : rows)
    html += "<tr><td>" + esc(r.quantity) + "</td><td>" + r.value + "</td><td>" + esc(r.peak->where) + "</td><td>" +
            fmt("%.3f", r.peak->time) + "</td></tr>\n";
  html += "</table>\n<p>" + esc(limits) + "</p>\n";
  if (!contact_note.empty()) html += "<p>" + esc(contact_note) + "</p>\n";
  html += "<h2>Figures</h2>\n";
  for (const auto& [name, caption] : figures)
    html += "<h3>" + esc(caption) + "</h3>\n<img src=\"" + name + "\" alt=\"" + esc(caption) + "\">\n";
  html += "</body></html>\n";
  WriteTextAtomically(dir / "index.html", html);
  std::printf("%s: report with %zu figures -> %s (and index.html)\n", file_.c_str(), figures.size(),
              (dir / "index.md").c_str());
  return kExitOk;
}

}  // namespace flange::cli
