#include "plot_command.h"

#include <cstdio>
#include <map>
#include <stdexcept>

#include "cli_common.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/irregularity_file.h"
#include "flange/formats/track_file.h"
#include "flange/render/figure.h"

namespace flange::cli {
namespace {

void AddCommon(CLI::App* a, std::string* file, std::string* out, int* width, int* height, std::string* title) {
  a->add_option("file", *file, "input HDF5 file")->required();
  a->add_option("-o,--out", *out, "figure: .png, .svg or .pdf")->required();
  a->add_option("--width", *width, "width in pixels (PNG) or points (SVG, PDF), default 1200");
  a->add_option("--height", *height, "height, default 800");
  a->add_option("--title", *title, "title above the figure (default: the file's name)");
}

std::string Label3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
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
  irregularities_ = app_->add_subcommand("irregularities", "vertical and lateral irregularities of both rails");
  AddCommon(irregularities_, &file_, &out_, &width_, &height_, &title_);
  derailment_ = app_->add_subcommand("derailment", "derailment quotients of a wheelset with their limits (§1.4.3.1.4)");
  AddCommon(derailment_, &file_, &out_, &width_, &height_, &title_);
  derailment_->add_option("--wheelset", wheelset_, "wheelset, counted from the front from 1 (default 1)");
  derailment_->add_option("--vs", vs_, "abscissa: time or distance")->check(CLI::IsMember({"time", "distance"}));
}

int PlotCommand::Run() {
  if (results_->parsed()) return Results();
  if (track_->parsed()) return Track();
  if (derailment_->parsed()) return Derailment();
  return Irregularities();
}

int PlotCommand::Results() {
  const h5::Reader in(file_, "results", 1);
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
  render::FigureOptions o;
  o.width = width_;
  o.height = height_;
  o.title = title_.empty() ? file_ : title_;
  render::WriteFigure(out_, o, {vert, lat});
  std::printf("%s: irregularities over %.0f m -> %s\n", file_.c_str(), d.s.back() - d.s.front(), out_.c_str());
  return kExitOk;
}

int PlotCommand::Derailment() {
  const h5::Reader in(file_, "results", 1);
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
                  level(q0l, "Nadal limit q0 left " + Label3(q0l), 0)};
  if (std::abs(q0r - q0l) > 1e-9) nadal.series.push_back(level(q0r, "Nadal limit q0 right " + Label3(q0r), 1));
  if (in.HasObject(base + "/weinstock")) {
    nadal.series.push_back(series(base + "/weinstock", "Weinstock", 2));
    nadal.series.push_back(level(1.0, "Weinstock limit 1", 2));
  }
  russian.y_label = "safety factor (capped at 5)";
  russian.series = {series(base + "/left/safety_factor", "S_RU left", 0),
                    series(base + "/right/safety_factor", "S_RU right", 1),
                    series(base + "/left/safety_factor_refined", "S_RU,r left", 4),
                    series(base + "/right/safety_factor_refined", "S_RU,r right", 5), level(1.0, "limit 1", 7)};
  render::FigureOptions o;
  o.width = width_;
  o.height = height_;
  o.title = title_.empty() ? file_ + ", wheelset " + std::to_string(wheelset_) : title_;
  render::WriteFigure(out_, o, {nadal, russian});
  std::printf("%s: derailment quotients of wheelset %d -> %s\n", file_.c_str(), wheelset_, out_.c_str());
  return kExitOk;
}

}  // namespace flange::cli
