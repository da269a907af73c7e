// Comfort time series (flange plot comfort) from a flange comfort -o file:
// the continuous comfort Cc(t) of each axis with the class limits of
// Table 1.8, P_DE(t), and the 1 s means of P_CT.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "figure_common.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/renders/figures.h"

namespace flange::renders {

namespace {
// the class lines' colours (the figure palette's sky blue, amber and pink):
// apart from each other and from the Cc curves' first three
constexpr int kClassColour[3] = {4, 5, 3};
}  // namespace

std::string ComfortFigure(const FigureJob& j) {
  const h5::Reader in(j.file, "comfort", 1);
  std::vector<Panel> panels;
  Panel cc;
  cc.x_label = "time (s)";
  cc.y_label = "Cc, 5 s RMS of the weighted acceleration (m/s^2)";
  const char* axis[3] = {"x", "y", "z"};
  double t0 = 0.0, t1 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const std::string g = std::string("/cc/") + axis[k] + "/";
    if (!in.HasObject(g + "cc")) continue;
    Series s{std::string("Cc_") + axis[k], in.ReadVector(g + "t", 1), {}};
    s.y = in.ReadVector(g + "cc", s.x.size(), s.x.size());
    t0 = cc.series.empty() ? s.x.front() : std::min(t0, s.x.front());
    t1 = std::max(t1, s.x.back());
    cc.series.push_back(s);
  }
  if (!cc.series.empty()) {
    // Table 1.8: very comfortable < 0.2, comfortable < 0.3, borderline < 0.4 m/s^2
    const char* names[3] = {"0.2: very comfortable below", "0.3: comfortable below", "0.4: borderline below"};
    for (int c = 0; c < 3; ++c) {
      Series limit{names[c], {t0, t1}, {0.2 + 0.1 * c, 0.2 + 0.1 * c}};
      limit.dashed = true;
      limit.colour = kClassColour[c];
      cc.series.push_back(limit);
    }
    panels.push_back(cc);
  }
  if (in.HasObject("/pde/pde")) {
    Panel pde;
    pde.x_label = "time (s)";
    pde.y_label = "P_DE (% of passengers)";
    Series s{"P_DE", in.ReadVector("/pde/t", 1), {}};
    s.y = in.ReadVector("/pde/pde", s.x.size(), s.x.size());
    pde.series.push_back(s);
    panels.push_back(pde);
  }
  if (in.HasObject("/pct/y1s")) {
    Panel pct;
    pct.x_label = "time (s)";
    pct.y_label = "P_CT: 1 s means";
    const std::vector<double> t = in.ReadVector("/pct/t", 1);
    Series y{"lateral acceleration (m/s^2)", t, in.ReadVector("/pct/y1s", t.size(), t.size())};
    Series jerk{"its rate (m/s^3)", t, in.ReadVector("/pct/jerk1s", t.size(), t.size())};
    Series roll{"roll rate x 10 (rad/s)", t, in.ReadVector("/pct/roll1s", t.size(), t.size())};
    for (double& v : roll.y) v *= 10.0;
    pct.series = {y, jerk, roll};
    panels.push_back(pct);
  }
  if (panels.empty()) throw InputError(j.file, "", "no comfort time series (Cc, P_DE or P_CT) in the file");
  // one time axis for every panel: the span of all their series
  double from = std::numeric_limits<double>::infinity(), to = -from;
  for (const Panel& p : panels)
    for (const Series& s : p.series)
      for (double t : s.x)
        if (std::isfinite(t)) from = std::min(from, t), to = std::max(to, t);
  for (Panel& p : panels) {
    p.x_from = from, p.x_to = to;
    for (Series& s : p.series)
      if (s.dashed) s.x = {from, to};  // the class lines across the whole axis
  }
  FigureOptions o;
  o.width = j.width;
  o.height = std::max(j.height, 350 * static_cast<int>(panels.size()));
  const std::string source = in.HasAttribute("/", "source") ? in.ReadStringAttribute("/", "source") : j.file;
  std::string title = "ride comfort of " + source;
  if (in.HasAttribute("/", "nmv"))
    title += Line("\nN_MV %.2f, N_VD %.2f", in.ReadNumberAttribute("/", "nmv"), in.ReadNumberAttribute("/", "nvd"));
  o.title = j.title.empty() ? title : j.title;
  WriteFigure(j.out, o, panels);
  return Line("%s: comfort, %zu panels -> %s", j.file.c_str(), panels.size(), j.out.c_str());
}

}  // namespace flange::renders
