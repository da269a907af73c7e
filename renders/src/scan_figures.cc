// The scan figure (flange plot scan): quantities of a scan's summary
// against one of its parameters.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "figure_common.h"
#include "flange/formats/error.h"
#include "flange/formats/scan_summary_file.h"
#include "flange/renders/figures.h"

namespace flange::renders {
namespace {

std::filesystem::path SummaryPath(const std::string& file) {
  const std::filesystem::path p(file);
  return std::filesystem::is_directory(p) ? p / "summary.h5" : p;
}

}  // namespace

std::string ScanFigure(const FigureJob& j) {
  const std::filesystem::path file = SummaryPath(j.file);
  const ScanSummaryData d = ReadScanSummaryFile(file);
  const std::string where = file.string();
  // the parameter along x
  const ScanSummaryParameter* x = nullptr;
  for (const ScanSummaryParameter& p : d.parameters)
    if ((j.x.empty() && p.numeric) || p.key == j.x) {
      x = &p;
      break;
    }
  std::string keys;
  for (const ScanSummaryParameter& p : d.parameters) keys += (keys.empty() ? "" : ", ") + p.key;
  if (!x)
    throw InputError(where, "",
                     j.x.empty() ? "no numeric parameter to draw against (--x one of " + keys + ")"
                                 : "no parameter '" + j.x + "' (the scan varies " + keys + ")");
  if (!x->numeric) throw InputError(where, "", "parameter '" + x->key + "' is not numeric: it cannot be an axis");
  // the cases kept
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < d.cases.size(); ++r) rows.push_back(r);
  for (const std::string& w : j.where) {
    const std::size_t eq = w.find('=');
    const std::string key = w.substr(0, eq), value = eq == std::string::npos ? "" : w.substr(eq + 1);
    const auto p = std::find_if(d.parameters.begin(), d.parameters.end(),
                                [&](const ScanSummaryParameter& q) { return q.key == key; });
    if (eq == std::string::npos || p == d.parameters.end())
      throw std::invalid_argument("--where " + w + ": expected KEY=VALUE with KEY one of " + keys);
    std::erase_if(rows, [&](std::size_t r) { return p->text[r] != value; });
  }
  if (rows.empty()) throw std::invalid_argument("no case has the --where values");
  std::vector<const ScanSummaryQuantity*> quantities;
  for (const std::string& name : j.vars) {
    const auto q = std::find_if(d.quantities.begin(), d.quantities.end(),
                                [&](const ScanSummaryQuantity& e) { return e.name == name; });
    if (q == d.quantities.end()) {
      std::string names;
      for (const ScanSummaryQuantity& e : d.quantities) names += (names.empty() ? "" : ", ") + e.name;
      throw InputError(where, "", "no quantity '" + name + "' (the summary has " + names + ")");
    }
    quantities.push_back(&*q);
  }
  if (quantities.empty()) throw std::invalid_argument("name the quantities to draw (--quantity)");
  // one line per combination of the other parameters, in case order
  std::map<std::string, std::vector<std::size_t>> lines;
  std::vector<std::string> order;
  for (const std::size_t r : rows) {
    std::string label;
    for (const ScanSummaryParameter& p : d.parameters)
      if (&p != x) label += (label.empty() ? "" : ", ") + p.key + " = " + p.text[r];
    if (!lines.count(label)) order.push_back(label);
    lines[label].push_back(r);
  }
  std::vector<Panel> panels;
  for (const ScanSummaryQuantity* q : quantities) {
    Panel panel;
    panel.x_label = x->key;
    panel.y_label = Axis(q->name, q->units);
    int colour = 0;
    std::vector<double> fx, fy;  // the cases that did not complete
    for (const std::string& label : order) {
      std::vector<std::size_t> r = lines[label];
      std::stable_sort(r.begin(), r.end(), [&](std::size_t a, std::size_t b) { return x->numbers[a] < x->numbers[b]; });
      Series line{label.empty() ? q->name : label, {}, {}};
      line.colour = colour;
      Series points{"", {}, {}};
      points.markers = 0.45;
      points.colour = colour++;
      for (const std::size_t k : r) {
        line.x.push_back(x->numbers[k]);
        line.y.push_back(q->values[k]);
        points.x.push_back(x->numbers[k]);
        points.y.push_back(q->values[k]);
        if (!d.ok[k] && std::isfinite(q->values[k])) {
          fx.push_back(x->numbers[k]);
          fy.push_back(q->values[k]);
        }
      }
      panel.series.push_back(line);
      panel.series.push_back(points);
    }
    if (!fx.empty()) {
      Series f{"did not complete (derailed, stopped)", fx, fy};
      f.markers = 0.9;
      f.colour = 3;
      panel.series.push_back(f);
    }
    panels.push_back(panel);
  }
  FigureOptions o;
  o.width = j.width;
  o.height = j.height;
  o.title = j.title.empty() ? "scan " + std::filesystem::absolute(file).parent_path().filename().string() + ": " +
                                  std::to_string(rows.size()) + " cases against " + x->key
                            : j.title;
  WriteFigure(j.out, o, panels);
  return Line("%s: %zu quantities of %zu cases against %s -> %s", where.c_str(), quantities.size(), rows.size(),
              x->key.c_str(), j.out.c_str());
}

}  // namespace flange::renders
