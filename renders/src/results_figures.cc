// Figures of a results file: time histories, derailment quotients with
// their limits, a wheelset in its flangeway (flange plot results,
// derailment, gangway).
#include "flange/renders/figures.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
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
#include "variable_caption.h"

namespace flange::renders {

namespace {

// The abscissa, /time or /distance, with its units: 1-D, finite, one value or more
h5::Dataset Abscissa(const h5::Reader& in, const std::string& name) {
  h5::Dataset d = in.ReadDataset(name);
  d.values = in.ReadVector(name, 1);
  return d;
}

}  // namespace

std::string ResultsFigure(const FigureJob& j) {
  const h5::Reader in(j.file, h5::kResultsKind, h5::kResultsVersion);
  const std::string xname = j.vs == "distance" ? "/distance" : "/time";
  const h5::Dataset x = Abscissa(in, xname);
  // curves grouped by units, one panel per unit
  std::vector<std::string> units;
  std::map<std::string, Panel> by_units;
  for (std::string v : j.vars) {
    if (v.empty()) continue;
    if (v.front() != '/') v = "/" + v;
    if (!in.HasObject(v) && in.selection().empty())
      throw InputError(j.file, v, "no such variable (see the datasets with h5ls -r " + j.file + ")");
    const h5::Dataset d = in.ReadDataset(v);
    if (d.values.size() != x.values.size())
      throw InputError(j.file, v,
                       "has " + std::to_string(d.values.size()) + " values, " + xname + " has " +
                           std::to_string(x.values.size()) + " (not a time history)");
    if (!by_units.count(d.units)) {
      units.push_back(d.units);
      Panel p;
      p.x_label = Axis(j.vs, x.units);
      by_units[d.units] = p;
    }
    Panel& p = by_units[d.units];
    p.series.push_back({VariableCaption(v), x.values, d.values});
    // one curve: its name on the axis; several: their units (the legend names them)
    p.y_label = p.series.size() == 1 ? Axis(VariableCaption(v), d.units) : "(" + d.units + ")";
  }
  if (units.empty()) throw std::invalid_argument("--var: no variable given");
  // a mark where each body passes each ramp end: the steps come from there
  // (a body's frame follows the track's cant where the body is)
  std::vector<double> marks;
  if (!j.ramp_track.empty()) {
    if (j.vs != "distance") throw std::invalid_argument("--mark-ramps marks distances: give --vs distance");
    const TrackFileData t = ReadTrackFile(j.ramp_track);
    const std::vector<double> ends = CantRampEnds(t.s, t.cant_left, t.cant_right);
    if (!in.HasAttribute("/", "track_start_m"))
      throw InputError(j.file, "attribute track_start_m", "missing (results of an older flange: run again)");
    const double start = in.ReadNumberAttribute("/", "track_start_m");
    std::set<std::string> bodies;
    for (const std::string& d : in.DatasetPaths())
      if (d.rfind("/bodies/", 0) == 0) bodies.insert(d.substr(0, d.find('/', 8)));
    for (const std::string& b : bodies) {
      if (!in.HasAttribute(b, "position_x_m")) continue;
      const double x_b = in.ReadNumberAttribute(b, "position_x_m");
      for (double e : ends) marks.push_back(e - start - x_b);
    }
  }
  std::vector<Panel> panels;
  for (const std::string& u : units) {
    panels.push_back(by_units[u]);
    panels.back().x_marks = marks;
  }
  FigureOptions o;
  o.width = j.width;
  o.height = j.height;
  o.title = j.title.empty() ? j.file : j.title;
  WriteFigure(j.out, o, panels);
  return Line("%s: %zu variable(s) in %zu panel(s) -> %s\n", j.file.c_str(), j.vars.size(), panels.size(),
              j.out.c_str());
}

std::string DerailmentFigure(const FigureJob& j) {
  const h5::Reader in(j.file, h5::kResultsKind, h5::kResultsVersion);
  const std::string xname = j.vs == "distance" ? "/distance" : "/time";
  const h5::Dataset x = Abscissa(in, xname);
  const std::string base = h5::WheelsetGroup(j.wheelset);
  // the group is there for every wheelset, whatever series the run kept
  if (!in.HasObject(base)) throw InputError(j.file, base, "no such wheelset in the results (wheelsets count from 1)");
  auto series = [&](const std::string& name, const std::string& label, int colour) {
    Series s{label, x.values, in.ReadSeries(name, x.values.size())};
    s.colour = colour;
    return s;
  };
  auto level = [&](double v, const std::string& label, int colour) {
    Series s{label, {x.values.front(), x.values.back()}, {v, v}};
    s.dashed = true;
    s.colour = colour;
    return s;
  };
  // the wheelset's own table's limits (results before per-wheelset tables: the run's)
  const std::string limits = in.HasAttribute(base, "nadal_limit_left") ? base : "/";
  const double q0l = in.ReadNumberAttribute(limits, "nadal_limit_left"),
               q0r = in.ReadNumberAttribute(limits, "nadal_limit_right");
  Panel nadal, russian;
  nadal.x_label = russian.x_label = Axis(j.vs, x.units);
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
  std::vector<Panel> panels{nadal, russian};
  // the combined factor and the lift past the critical position (eq. 1.10-1.11), in newer results
  if (in.HasObject(base + "/left/safety_factor_combined")) {
    Panel combined, lift;
    combined.x_label = lift.x_label = nadal.x_label;
    combined.y_label = "combined safety factor S_comb";
    combined.series = {series(base + "/left/safety_factor_combined", "S_comb left", 0),
                       series(base + "/right/safety_factor_combined", "S_comb right", 1), level(1.0, "limit 1", 7)};
    lift.y_label = "wheel lift past the critical position (mm)";
    for (const char* side : {"left", "right"}) {
      Series z = series(base + "/" + side + "/wheel_lift", std::string("lift ") + side, side[0] == 'l' ? 0 : 1);
      for (double& v : z.y) v *= 1e3;
      lift.series.push_back(z);
    }
    lift.series.push_back(level(0.0, "critical position", 7));
    panels.push_back(combined);
    panels.push_back(lift);
  }
  FigureOptions o;
  o.width = j.width;
  o.height = std::max(j.height, 300 * static_cast<int>(panels.size()));
  o.title = j.title.empty() ? j.file + ", wheelset " + std::to_string(j.wheelset) : j.title;
  WriteFigure(j.out, o, panels);
  return Line("%s: derailment quotients of wheelset %d -> %s\n", j.file.c_str(), j.wheelset, j.out.c_str());
}

std::string GangwayFigure(const FigureJob& j) {
  const h5::Reader in(j.file, h5::kResultsKind, h5::kResultsVersion);
  const std::string xname = j.vs == "distance" ? "/distance" : "/time";
  const h5::Dataset x = Abscissa(in, xname);
  const std::string base = h5::WheelsetGroup(j.wheelset);
  const std::string body = "/bodies/wheelset_" + std::to_string(j.wheelset) + "/y";
  if (!in.HasObject(base)) throw InputError(j.file, base, "no such wheelset in the results (wheelsets count from 1)");
  if (!in.HasObject(body)) throw InputError(j.file, body, "no such body in the results (a wheelset of a vehicle run)");
  in.ReadDataset(base + "/left/irregularity_lateral");  // says so when the run did not record it
  for (const char* a : {"flange_clearance_left_m", "flange_clearance_right_m"})
    if (!in.HasAttribute("/", a))
      throw InputError(j.file, "/",
                       std::string("no attribute '") + a + "' (the profile pair has no two-point contact)");
  const double cl = in.ReadNumberAttribute("/", "flange_clearance_left_m"),
               cr = in.ReadNumberAttribute("/", "flange_clearance_right_m");
  auto mm = [&](const std::string& n) {
    std::vector<double> v = in.ReadSeries(n, x.values.size());
    for (double& e : v) e *= 1e3;
    return v;
  };
  // where each flange touches: the rail's lateral irregularity and deflection
  // (outward) and the flange clearance
  const std::vector<double> il = mm(base + "/left/irregularity_lateral"), ir = mm(base + "/right/irregularity_lateral");
  const std::vector<double> ul = mm(base + "/left/rail_lateral_deflection"),
                            ur = mm(base + "/right/rail_lateral_deflection");
  Series left{"left flange contact", x.values, {}}, right{"right flange contact", x.values, {}},
      ws{"wheelset lateral position", x.values, mm(body)};
  for (std::size_t i = 0; i < il.size(); ++i) {
    left.y.push_back(il[i] + ul[i] + 1e3 * cl);
    right.y.push_back(ir[i] - ur[i] - 1e3 * cr);
  }
  left.colour = right.colour = 7;
  right.dashed = true;
  ws.colour = 0;
  Panel p;
  p.x_label = Axis(j.vs, x.units);
  p.y_label = "lateral (mm, + left)";
  p.series = {ws, left, right};
  FigureOptions o;
  o.width = j.width;
  o.height = j.height;
  o.title = j.title.empty() ? j.file + ", wheelset " + std::to_string(j.wheelset) + " in its flangeway" : j.title;
  WriteFigure(j.out, o, {p});
  return Line("%s: wheelset %d in its flangeway (clearance %.2f / %.2f mm) -> %s\n", j.file.c_str(), j.wheelset,
              1e3 * cl, 1e3 * cr, j.out.c_str());
}

}  // namespace flange::renders
