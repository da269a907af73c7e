// Figures of track and irregularity files: plan, curvature and cant;
// irregularities and their PSD against the target spectrum.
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
#include "flange/tracks/realisation_spectra.h"

namespace flange::renders {

std::string TrackFigure(const FigureJob& j) {
  const TrackFileData t = ReadTrackFile(j.file);
  Panel plan, curv, cant;
  plan.x_label = "x (m)";
  plan.y_label = "y (m)";
  plan.series.push_back({"centre line", t.x, t.y});
  curv.x_label = "distance s (m)";
  // curvature in 1/km (1000 / R), cant in mm: the numbers engineers quote
  auto times = [](std::vector<double> v, double f) {
    for (double& x : v) x *= f;
    return v;
  };
  curv.y_label = "curvature, + left (1/km)";
  curv.series.push_back({"curvature", t.s, times(t.curvature, 1e3)});
  cant.x_label = "distance s (m)";
  cant.y_label = "rail height from cant (mm)";
  cant.series.push_back({"left rail", t.s, times(t.cant_left, 1e3)});
  cant.series.push_back({"right rail", t.s, times(t.cant_right, 1e3)});
  FigureOptions o;
  o.width = j.width;
  o.height = std::max(j.height, 900);
  o.title = j.title.empty() ? (t.name.empty() ? j.file : t.name) : j.title;
  WriteFigure(j.out, o, {plan, curv, cant});
  return Line("%s: plan, curvature and cant over %.0f m -> %s\n", j.file.c_str(), t.s.back() - t.s.front(),
              j.out.c_str());
}

std::string IrregularitiesFigure(const FigureJob& j) {
  const IrregularityFileData d = ReadIrregularityFile(j.file);
  auto mm = [](const std::vector<double>& v) {
    std::vector<double> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = 1e3 * v[i];
    return out;
  };
  Panel vert, lat;
  vert.x_label = lat.x_label = "distance s (m)";
  vert.y_label = "vertical (mm, + up)";
  lat.y_label = "lateral (mm, + left)";
  vert.series = {{"left rail", d.s, mm(d.vertical_left)}, {"right rail", d.s, mm(d.vertical_right)}};
  lat.series = {{"left rail", d.s, mm(d.lateral_left)}, {"right rail", d.s, mm(d.lateral_right)}};
  std::vector<Panel> panels{vert, lat};
  // the realisation's spectra against its target, when it was made from one
  std::string note;
  if (d.text.count("spectrum")) try {
      const tracks::RealisationSpectra r = tracks::EstimateSpectra(d, j.file);
      Panel psd;
      psd.x_label = "wavenumber (rad/m)";
      psd.y_label = "PSD (m² / (rad/m))";
      psd.log_x = psd.log_y = true;
      int colour = 0;
      for (const tracks::ComponentSpectra& c : r.components) {
        if (!c.has_target) continue;
        // inside the band it was made in (beyond it the target is 0)
        Series e{std::string(tracks::ComponentName(c.component)) + " (Welch)", {}, {}};
        Series t{"target", {}, {}};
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
  FigureOptions o;
  o.width = j.width;
  o.height = panels.size() > 2 ? std::max(j.height, 1100) : j.height;
  o.title = j.title.empty() ? j.file : j.title;
  WriteFigure(j.out, o, panels);
  return Line("%s: irregularities over %.0f m%s -> %s\n", j.file.c_str(), d.s.back() - d.s.front(),
              panels.size() > 2 ? " and their PSD against the target" : note.c_str(), j.out.c_str());
}

}  // namespace flange::renders
