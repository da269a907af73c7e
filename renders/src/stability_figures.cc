// Stability figures: the root locus and damping against speed of a
// flange modes file (flange plot modes), and the bifurcation diagram of a
// flange critical-speed file (flange plot critical-speed), the critical
// speeds marked.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "figure_common.h"
#include "flange/formats/critical_speed_file.h"
#include "flange/formats/error.h"
#include "flange/formats/modes_file.h"
#include "flange/renders/figures.h"

namespace flange::renders {
namespace {

// modes above this natural frequency (Hz) are the contact's and the
// wheelsets' stiff ones: left out of the locus
constexpr double kLocusMaxHz = 20.0;
constexpr int kSpeedBands = 5;

// a vertical dashed marker at x over [lo, hi]
Series Marker(const std::string& label, double x, double lo, double hi, int colour) {
  Series s{label, {x, x}, {lo, hi}};
  s.dashed = true;
  s.colour = colour;
  return s;
}

std::pair<double, double> Range(const std::vector<Series>& series) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : series)
    for (double y : s.y)
      if (std::isfinite(y)) {
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
  if (!(lo < hi)) return {lo - 1.0, hi + 1.0};
  return {lo, hi};
}

}  // namespace

std::string ModesFigure(const FigureJob& j) {
  const ModesData d = ReadModesFile(j.file);
  const double v_lo = d.speeds.front(), v_hi = d.speeds.back();
  Panel locus, damping, frequency;
  locus.x_label = "real part of the eigenvalue (1/s)";
  locus.y_label = "damped frequency (Hz)";
  damping.x_label = frequency.x_label = "speed (m/s)";
  damping.y_label = "damping ratio (%)";
  frequency.y_label = "damped frequency (Hz)";
  // the locus in speed bands, coloured from slow to fast
  const int bands = d.speeds.size() > 1 ? kSpeedBands : 1;
  std::vector<Series> band(static_cast<std::size_t>(bands));
  for (int b = 0; b < bands; ++b) {
    const double from = v_lo + (v_hi - v_lo) * b / bands, to = v_lo + (v_hi - v_lo) * (b + 1) / bands;
    band[static_cast<std::size_t>(b)].label = bands == 1 ? Line("%.1f m/s", v_lo) : Line("%.1f .. %.1f m/s", from, to);
    band[static_cast<std::size_t>(b)].markers = 0.35;
    band[static_cast<std::size_t>(b)].colour = b;
  }
  Series all{"modes below " + Line("%.0f", kLocusMaxHz) + " Hz", {}, {}}, kinematic{"least damped", {}, {}};
  Series all_f{"modes below " + Line("%.0f", kLocusMaxHz) + " Hz", {}, {}};
  all.markers = all_f.markers = 0.25;
  all.colour = all_f.colour = 7;
  for (std::size_t i = 0; i < d.modes(); ++i) {
    if (d.rigid[i] > 0.5 || d.natural_hz[i] > kLocusMaxHz) continue;
    const double v = d.mode_speed[i];
    const int b =
        bands == 1 || v_hi <= v_lo ? 0 : std::min(bands - 1, static_cast<int>((v - v_lo) / (v_hi - v_lo) * bands));
    band[static_cast<std::size_t>(b)].x.push_back(d.real[i]);
    band[static_cast<std::size_t>(b)].y.push_back(d.damped_hz[i]);
    if (d.imag[i] > 0.0) {
      all.x.push_back(v);
      all.y.push_back(100.0 * d.damping[i]);
      all_f.x.push_back(v);
      all_f.y.push_back(d.damped_hz[i]);
    }
  }
  // the least damped mode per speed, as a line
  Series least_f{"least damped", {}, {}};
  for (double v : d.speeds) {
    double best = std::numeric_limits<double>::infinity(), f = std::nan("");
    for (std::size_t i = 0; i < d.modes(); ++i)
      if (d.mode_speed[i] == v && d.rigid[i] < 0.5 && d.damping[i] < best) {
        best = d.damping[i];
        f = d.damped_hz[i];
      }
    if (!std::isfinite(best)) continue;
    kinematic.x.push_back(v);
    kinematic.y.push_back(100.0 * best);
    least_f.x.push_back(v);
    least_f.y.push_back(f);
  }
  kinematic.colour = least_f.colour = 1;
  for (Series& s : band)
    if (!s.x.empty()) locus.series.push_back(s);
  if (locus.series.empty())
    throw InputError(j.file, "/modes", "no mode below " + Line("%.0f", kLocusMaxHz) + " Hz to draw");
  Series zero{"zero damping", {v_lo, v_hi}, {0.0, 0.0}};
  zero.dashed = true;
  zero.colour = 7;
  damping.series = {all, kinematic, zero};
  frequency.series = {all_f, least_f};
  if (d.critical_found) {
    const auto [lo, hi] = Range(damping.series);
    damping.series.push_back(Marker(Line("linear critical speed %.2f m/s", d.critical), d.critical, lo, hi, 3));
    const auto [flo, fhi] = Range(frequency.series);
    frequency.series.push_back(Marker(Line("%.2f m/s", d.critical), d.critical, flo, fhi, 3));
  }
  std::vector<Panel> panels = {locus};
  if (d.speeds.size() > 1) {
    panels.push_back(damping);
    panels.push_back(frequency);
  }
  FigureOptions o;
  o.width = j.width;
  o.height = std::max(j.height, 380 * static_cast<int>(panels.size()));
  std::string title = "linear modes of " + d.vehicle + " (held: " + d.hold + ")";
  if (d.speeds.size() > 1)
    title += d.critical_found ? Line("\nlinear critical speed %.2f m/s (%.1f km/h): %s", d.critical, 3.6 * d.critical,
                                     d.critical_mode.c_str())
                              : Line("\nno linear critical speed in %.1f .. %.1f m/s", v_lo, v_hi);
  o.title = j.title.empty() ? title : j.title;
  WriteFigure(j.out, o, panels);
  return Line("%s: %zu modes at %zu speeds -> %s", j.file.c_str(), d.modes(), d.speeds.size(), j.out.c_str());
}

std::string CriticalSpeedFigure(const FigureJob& j) {
  const CriticalSpeedData d = ReadCriticalSpeedFile(j.file);
  const bool slow = d.method == "slow-decrease";
  auto mm = [](std::vector<double> v) {
    for (double& e : v) e *= 1e3;
    return v;
  };
  Panel p;
  p.x_label = "speed (m/s)";
  p.y_label = "leading wheelset, lateral (mm)";
  if (slow) {
    Series y{"lateral position", d.speed, mm(d.lateral)};
    y.colour = 7;
    Series a{"amplitude (half peak-to-peak over the window)", d.speed, mm(d.amplitude)};
    a.colour = 0;
    p.series = {y, a};
  } else {
    Series a{"amplitude over the last part", d.speed, mm(d.amplitude)};
    a.markers = 0.5;
    a.colour = 0;
    Series line{"", d.speed, mm(d.amplitude)};
    line.colour = 0;
    Series r{"RMS about the mean", d.speed, mm(d.rms)};
    r.markers = 0.4;
    r.colour = 2;
    p.series = {a, line, r};
  }
  const double lo_v = *std::min_element(d.speed.begin(), d.speed.end());
  const double hi_v = *std::max_element(d.speed.begin(), d.speed.end());
  if (d.numbers.count("threshold_m")) {
    Series t{"threshold", {lo_v, hi_v}, {1e3 * d.numbers.at("threshold_m"), 1e3 * d.numbers.at("threshold_m")}};
    t.dashed = true;
    t.colour = 7;
    p.series.push_back(t);
  }
  const auto [lo, hi] = Range(p.series);
  if (d.found) p.series.push_back(Marker(Line("nonlinear critical speed %.2f m/s", d.critical), d.critical, lo, hi, 3));
  if (d.linear) p.series.push_back(Marker(Line("linear critical speed %.2f m/s", *d.linear), *d.linear, lo, hi, 4));
  FigureOptions o;
  o.width = j.width;
  o.height = j.height;
  std::string title = "critical speed of " + d.vehicle + " (" + d.method + ")\n";
  title += d.found ? Line("nonlinear %.2f m/s (%.1f km/h)", d.critical, 3.6 * d.critical)
                   : "nonlinear: not found (" + d.status + ")";
  if (d.found && !slow) title += Line(", between %.2f and %.2f m/s", d.low, d.high);
  if (d.linear) title += Line("; linear %.2f m/s", *d.linear);
  o.title = j.title.empty() ? title : j.title;
  WriteFigure(j.out, o, {p});
  return Line("%s: bifurcation diagram over %zu points -> %s", j.file.c_str(), d.speed.size(), j.out.c_str());
}

}  // namespace flange::renders
