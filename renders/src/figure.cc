#include "flange/renders/figure.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <system_error>

namespace flange::renders {
namespace {

// a colour-blind-safe palette (Okabe and Ito)
constexpr double kPalette[][3] = {{0.0, 0.447, 0.698},   {0.835, 0.369, 0.0},   {0.0, 0.620, 0.451},
                                  {0.8, 0.475, 0.655},   {0.337, 0.706, 0.914}, {0.902, 0.624, 0.0},
                                  {0.941, 0.894, 0.259}, {0.0, 0.0, 0.0}};

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// a decade tick of a logarithmic axis: 0.01, 0.1, 1, 10, 100 or 1e-05, 1e+06
std::string DecadeLabel(double exponent) {
  char buf[32];
  const int e = static_cast<int>(std::lround(exponent));
  if (e >= -2 && e <= 3) std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, e));
  else std::snprintf(buf, sizeof buf, "1e%d", e);
  return buf;
}

std::string Label(double v, double step) {
  char buf[32];
  if (std::abs(v) < 1e-12 * std::max(1.0, step)) v = 0.0;
  const double mag = std::max(std::abs(v), step);
  if (mag >= 1e5 || mag < 1e-3) std::snprintf(buf, sizeof buf, "%.3g", v);
  else {
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

// 10^e for the tick labels of an axis whose ticks reach 1e4 or more (or
// stay below 1e-2), e a multiple of 3, and the "×10³" to put in its label
int Exponent(const std::vector<double>& ticks) {
  double m = 0.0;
  for (double t : ticks) m = std::max(m, std::abs(t));
  if (!(m > 0.0) || (m >= 1e-2 && m < 1e4)) return 0;
  return static_cast<int>(std::floor(std::log10(m) / 3.0)) * 3;
}

std::string Superscript(int e) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = e < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(e))) out += digits[c - '0'];
  return out;
}

}  // namespace

namespace {
// The unit with an SI prefix for 10^e ("m", -3: "mm"; "N", 3: "kN"), or ""
// where none fits (a unit whose first factor has a power, a dimensionless
// value, an exponent without a prefix).
std::string Prefixed(const std::string& unit, int e) {
  static const std::pair<int, const char*> kPrefixes[] = {{-9, "n"}, {-6, "µ"}, {-3, "m"},
                                                          {3, "k"},  {6, "M"},  {9, "G"}};
  // the first factor, a base unit standing alone (a prefix on m^2 would square)
  static const char* kBases[] = {"m", "N", "Pa", "W", "J", "s", "rad", "Hz"};
  const std::size_t end = unit.find_first_of(" /^²³·");
  const std::string first = unit.substr(0, end);
  if (end != std::string::npos && unit[end] != ' ' && unit[end] != '/') return "";
  if (std::find(std::begin(kBases), std::end(kBases), first) == std::end(kBases)) return "";
  for (const auto& [exponent, prefix] : kPrefixes)
    if (exponent == e) return prefix + unit;
  return "";
}
}  // namespace

std::string ScaledLabel(const std::string& label, int e) {
  if (e == 0) return label;
  const std::size_t open = label.rfind('(');
  const std::size_t close = label.rfind(')');
  if (open != std::string::npos && close != std::string::npos && close > open) {
    const std::string unit = label.substr(open + 1, close - open - 1);
    if (const std::string p = Prefixed(unit, e); !p.empty()) return label.substr(0, open + 1) + p + label.substr(close);
  }
  const std::string factor = "×10" + Superscript(e);
  if (open == std::string::npos) return label + " (" + factor + ")";
  return label.substr(0, open + 1) + factor + " " + label.substr(open + 1);
}

namespace {

void Text(cairo_t* cr, double x, double y, const std::string& s, double ax, double ay, double angle = 0.0) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -ax * e.width - e.x_bearing, ay * e.height);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

// A panel's data ranges and plot area: where a value is drawn.
struct PlotFrame {
  Range rx, ry;
  double left = 0, right = 0, top = 0, bottom = 0;
  double X(double v) const { return left + (v - rx.lo) / (rx.hi - rx.lo) * (right - left); }
  double Y(double v) const { return bottom - (v - ry.lo) / (ry.hi - ry.lo) * (bottom - top); }
};

// the ranges of the panel's finite data, padded, and its plot area inside
// (x0, y0, w, h): room for the tick and axis labels
PlotFrame Frame(const Panel& p, double x0, double y0, double w, double h, double font) {
  PlotFrame f;
  Range& rx = f.rx;
  Range& ry = f.ry;
  for (const Series& s : p.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (p.log_x && !(s.x[i] > 0.0)) continue;
      if (p.log_y && !(s.y[i] > 0.0)) continue;
      rx.Add(p.log_x ? std::log10(s.x[i]) : s.x[i]);
      ry.Add(p.log_y ? std::log10(s.y[i]) : s.y[i]);
    }
  if (!rx.valid() || !ry.valid()) throw std::invalid_argument("figure: a panel has no finite data");
  const bool fixed_x = std::isfinite(p.x_from) && std::isfinite(p.x_to) && p.x_to > p.x_from && !p.log_x;
  if (fixed_x) rx.lo = p.x_from, rx.hi = p.x_to;
  auto widen = [](Range& r) {
    if (r.hi - r.lo < 1e-12 * std::max(1.0, std::abs(r.hi))) {
      const double d = std::max(1e-12, 0.05 * std::abs(r.hi));
      r.lo -= d;
      r.hi += d;
    }
  };
  widen(rx);
  widen(ry);
  const double pad = 0.05 * (ry.hi - ry.lo);
  ry.lo -= pad;
  ry.hi += pad;
  // markers at the ends of the data are drawn whole, not clipped by the frame
  if (!fixed_x && std::any_of(p.series.begin(), p.series.end(), [](const Series& s) { return s.markers > 0.0; })) {
    const double xpad = 0.03 * (rx.hi - rx.lo);
    rx.lo -= xpad;
    rx.hi += xpad;
  }
  // plot area inside the panel: room for tick labels and axis labels
  f.left = x0 + 5.5 * font, f.right = x0 + w - 1.5 * font, f.top = y0 + 1.0 * font, f.bottom = y0 + h - 3.5 * font;
  const double left = f.left, right = f.right, top = f.top, bottom = f.bottom;
  if (p.equal_aspect) {
    // widen the range that is drawn at the finer scale
    const double sx = (rx.hi - rx.lo) / (right - left), sy = (ry.hi - ry.lo) / (bottom - top);
    if (sx > sy) {
      const double c = 0.5 * (ry.lo + ry.hi), half = 0.5 * sx * (bottom - top);
      ry.lo = c - half;
      ry.hi = c + half;
    } else {
      const double c = 0.5 * (rx.lo + rx.hi), half = 0.5 * sy * (right - left);
      rx.lo = c - half;
      rx.hi = c + half;
    }
  }
  return f;
}

// a y label longer than the axis puts its name in a box at the plot's
// top left (its units stay on the axis)
bool NameInBox(cairo_t* cr, const Panel& p, const PlotFrame& f) {
  const double top = f.top, bottom = f.bottom;
  // a y label longer than the axis puts its name in a box at the plot's
  // top left (its units stay on the axis)
  cairo_text_extents_t e;
  cairo_text_extents(cr, p.y_label.c_str(), &e);
  return e.x_advance > 0.95 * (bottom - top) && p.y_label.rfind(" (") != std::string::npos && !p.y_label.empty() &&
         p.y_label.back() == ')';
}

// The legend's entries and box.
struct Legend {
  bool shown = false;
  std::vector<std::size_t> entries;  // the labelled series
  double x = 0, y = 0, w = 0, h = 0, line = 0;
};

// legend, when there is more than one curve (a curve without a label,
// e.g. the markers on a line, has no entry), in the corner of the plot
// area that covers the fewest data (top right when they tie); room made
// above the data when every corner covers some
Legend PlaceLegend(cairo_t* cr, const Panel& p, bool name_in_box, double font, PlotFrame* frame) {
  PlotFrame& f = *frame;
  Range& ry = f.ry;
  const double left = f.left, right = f.right, top = f.top, bottom = f.bottom;
  Legend g;
  std::vector<std::size_t> entries;
  for (std::size_t k = 0; k < p.series.size(); ++k)
    if (!p.series[k].label.empty()) entries.push_back(k);
  const bool legend = p.series.size() > 1 && !entries.empty();
  double lx = 0.0, ly = 0.0, bw = 0.0, bh = 0.0;
  const double line = 1.4 * font;
  if (legend) {
    double wmax = 0.0;
    for (const Series& s : p.series) {
      cairo_text_extents_t e;
      cairo_text_extents(cr, s.label.c_str(), &e);
      wmax = std::max(wmax, e.x_advance);
    }
    bw = wmax + 3.5 * font;
    bh = line * static_cast<double>(entries.size()) + 0.6 * font;
    // points of the curves under a box (along each segment every half font
    // height, and with a margin round the box, so a line crossing it counts)
    auto covered = [&](double bx, double by) {
      const double m = 0.5 * font, x0b = bx - m, x1b = bx + bw + m, y0b = by - m, y1b = by + bh + m;
      auto inside = [&](double qx, double qy) { return qx >= x0b && qx <= x1b && qy >= y0b && qy <= y1b; };
      int n = 0;
      for (const Series& c : p.series) {
        double last_x = NAN, last_y = NAN;
        for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
          if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i]) || (p.log_x && !(c.x[i] > 0.0)) ||
              (p.log_y && !(c.y[i] > 0.0))) {
            last_x = NAN;
            continue;
          }
          const double X = f.X(p.log_x ? std::log10(c.x[i]) : c.x[i]), Y = f.Y(p.log_y ? std::log10(c.y[i]) : c.y[i]);
          if (inside(X, Y)) ++n;
          if (std::isfinite(last_x) && c.markers <= 0.0) {
            const int steps = std::min(200, static_cast<int>(std::hypot(X - last_x, Y - last_y) / (0.5 * font)));
            for (int k = 1; k < steps; ++k) {
              const double u = static_cast<double>(k) / steps;
              if (inside(last_x + u * (X - last_x), last_y + u * (Y - last_y))) ++n;
            }
          }
          last_x = X, last_y = Y;
        }
      }
      return n;
    };
    const double margin = 0.5 * font;
    const std::pair<double, double> corners[] = {{right - bw - margin, top + margin},
                                                 {left + margin, top + margin},
                                                 {right - bw - margin, bottom - bh - margin},
                                                 {left + margin, bottom - bh - margin}};
    lx = corners[0].first, ly = corners[0].second;
    int fewest = covered(lx, ly);
    for (std::size_t c = 1; c < 4 && fewest > 0; ++c) {
      if (c == 1 && name_in_box) continue;  // the top left holds the axis's name
      if (const int n = covered(corners[c].first, corners[c].second); n < fewest)
        fewest = n, lx = corners[c].first, ly = corners[c].second;
    }
    // every corner covers data: room above the data for the legend, top right
    if (fewest > 0 && !p.log_y) {
      ry.hi += (ry.hi - ry.lo) * (bh + 2.0 * margin) / std::max(font, bottom - top - bh - 2.0 * margin);
      lx = corners[0].first, ly = corners[0].second;
    }
  }
  g.shown = legend;
  g.entries = entries;
  g.x = lx, g.y = ly, g.w = bw, g.h = bh, g.line = line;
  return g;
}

// the grid, the ticks and their labels, the axis labels and the frame;
// returns the y axis's name when it goes in a box
std::string DrawAxes(cairo_t* cr, const Panel& p, const PlotFrame& f, bool name_in_box, double x0, double font) {
  const Range &rx = f.rx, &ry = f.ry;
  const double left = f.left, right = f.right, top = f.top, bottom = f.bottom;
  // logarithmic axes tick whole decades
  auto ticks = [](const Range& r, bool log, int target) {
    if (!log) return NiceTicks(r.lo, r.hi, target);
    std::vector<double> t;
    const int every = std::max(1, static_cast<int>(std::ceil((r.hi - r.lo) / target)));
    for (double d = std::ceil(r.lo); d <= r.hi + 1e-9; d += every) t.push_back(d);
    return t;
  };
  const std::vector<double> xt = ticks(rx, p.log_x, 8), yt = ticks(ry, p.log_y, 6);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
  for (double t : xt) {
    cairo_move_to(cr, f.X(t), top);
    cairo_line_to(cr, f.X(t), bottom);
  }
  for (double t : yt) {
    cairo_move_to(cr, left, f.Y(t));
    cairo_line_to(cr, right, f.Y(t));
  }
  cairo_stroke(cr);
  if (!p.x_marks.empty()) {
    const double dash[2] = {0.4 * font, 0.3 * font};
    cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
    cairo_set_dash(cr, dash, 2, 0.0);
    for (double m : p.x_marks) {
      const double v = p.log_x ? (m > 0.0 ? std::log10(m) : NAN) : m;
      if (!(v >= rx.lo && v <= rx.hi)) continue;
      cairo_move_to(cr, f.X(v), top);
      cairo_line_to(cr, f.X(v), bottom);
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
  const int ex = p.log_x ? 0 : Exponent(xt), ey = p.log_y ? 0 : Exponent(yt);
  const double sx = std::pow(10.0, -ex), sy = std::pow(10.0, -ey);
  for (double t : xt)
    Text(cr, f.X(t), bottom + 0.4 * font, p.log_x ? DecadeLabel(t) : Label(t * sx, xstep * sx), 0.5, 1.0);
  for (double t : yt)
    Text(cr, left - 0.4 * font, f.Y(t), p.log_y ? DecadeLabel(t) : Label(t * sy, ystep * sy), 1.0, 0.5);
  Text(cr, 0.5 * (left + right), bottom + 2.0 * font, ScaledLabel(p.x_label, ex), 0.5, 1.0);
  std::string y_label = ScaledLabel(p.y_label, ey), y_name;
  if (const std::size_t open = y_label.rfind(" ("); name_in_box && open != std::string::npos) {
    y_name = y_label.substr(0, open);
    y_label = y_label.substr(open + 1);
  }
  Text(cr, x0 + 1.0 * font, 0.5 * (top + bottom), y_label, 0.5, 1.0, -M_PI / 2.0);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  return y_name;
}

// the curves (lines or markers), clipped to the plot area
void DrawCurves(cairo_t* cr, const Panel& p, const PlotFrame& f, double font) {
  const double left = f.left, right = f.right, top = f.top, bottom = f.bottom;
  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  cairo_set_line_width(cr, std::max(1.5, font / 8.0));
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const Series& s = p.series[k];
    const double* c = kPalette[static_cast<std::size_t>(s.colour >= 0 ? s.colour : static_cast<int>(k)) %
                               (sizeof kPalette / sizeof kPalette[0])];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    const double dash[2] = {3.0 * font / 5.0, 2.0 * font / 5.0};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0.0);
    bool pen = false;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const bool ok =
          std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!p.log_x || s.x[i] > 0.0) && (!p.log_y || s.y[i] > 0.0);
      if (!ok) {
        pen = false;
        continue;
      }
      const double X = f.X(p.log_x ? std::log10(s.x[i]) : s.x[i]), Y = f.Y(p.log_y ? std::log10(s.y[i]) : s.y[i]);
      if (s.markers > 0.0) {
        const double m = s.markers * font;
        cairo_rectangle(cr, X - 0.5 * m, Y - 0.5 * m, m, m);
        continue;
      }
      if (pen) cairo_line_to(cr, X, Y);
      else cairo_move_to(cr, X, Y);
      pen = true;
    }
    if (s.markers > 0.0) cairo_fill(cr);
    else cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_restore(cr);
}

void DrawNameBox(cairo_t* cr, const std::string& y_name, const PlotFrame& f, double font) {
  const double left = f.left, top = f.top;
  cairo_text_extents_t e;
  cairo_text_extents(cr, y_name.c_str(), &e);
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.9);
  cairo_rectangle(cr, left + 0.5 * font, top + 0.5 * font, e.x_advance + 1.0 * font, 1.6 * font);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
  Text(cr, left + 1.0 * font, top + 1.3 * font, y_name, 0.0, 0.5);
}

void DrawLegend(cairo_t* cr, const Panel& p, const Legend& g, double font) {
  const double lx = g.x, ly = g.y, bw = g.w, bh = g.h, line = g.line;
  const std::vector<std::size_t>& entries = g.entries;
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.9);
  cairo_rectangle(cr, lx, ly, bw, bh);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const std::size_t k = entries[e];
    const Series& s = p.series[k];
    const double* c = kPalette[static_cast<std::size_t>(s.colour >= 0 ? s.colour : static_cast<int>(k)) %
                               (sizeof kPalette / sizeof kPalette[0])];
    const double yy = ly + 0.3 * font + line * (static_cast<double>(e) + 0.5);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_set_line_width(cr, std::max(1.5, font / 8.0));
    const double dash[2] = {3.0 * font / 5.0, 2.0 * font / 5.0};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0.0);
    if (s.markers > 0.0) {
      cairo_rectangle(cr, lx + 1.0 * font, yy - 0.4 * font, 0.8 * font, 0.8 * font);
      cairo_fill(cr);
    } else {
      cairo_move_to(cr, lx + 0.5 * font, yy);
      cairo_line_to(cr, lx + 2.3 * font, yy);
      cairo_stroke(cr);
    }
    cairo_set_dash(cr, nullptr, 0, 0.0);
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    Text(cr, lx + 2.8 * font, yy, p.series[k].label, 0.0, 0.5);
  }
}

void DrawPanel(cairo_t* cr, const Panel& p, double x0, double y0, double w, double h, double font) {
  PlotFrame f = Frame(p, x0, y0, w, h, font);
  cairo_set_font_size(cr, font);
  cairo_set_line_width(cr, std::max(1.0, font / 14.0));
  const bool name_in_box = NameInBox(cr, p, f);
  const Legend legend = PlaceLegend(cr, p, name_in_box, font, &f);
  const std::string y_name = DrawAxes(cr, p, f, name_in_box, x0, font);
  DrawCurves(cr, p, f, font);
  if (!y_name.empty()) DrawNameBox(cr, y_name, f, font);
  if (legend.shown) DrawLegend(cr, p, legend, font);
}

// Cairo numbers its SVG surfaces per process ("surface128"); one name for
// all makes the same figure the same file
void NormaliseSvg(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::string key = "id=\"surface";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + key.size())) {
    std::size_t end = at + key.size();
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
    text.replace(at + key.size(), end - at - key.size(), "1");
  }
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!(hi > lo) || target < 1) return out;
  const double raw = (hi - lo) / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double step = (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) out.push_back(t);
  return out;
}

void WriteFigure(const std::filesystem::path& file, const FigureOptions& o, const std::vector<Panel>& panels) {
  if (panels.empty()) throw std::invalid_argument("figure: nothing to plot");
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png" && ext != ".svg" && ext != ".pdf")
    throw std::invalid_argument(file.string() + ": expected a .png, .svg or .pdf file name");
  if (o.width < 200 || o.height < 150) throw std::invalid_argument("figure: at least 200 x 150");
  const std::filesystem::path tmp = file.string() + ".part";
  cairo_surface_t* surface = nullptr;
  if (ext == ".png") surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, o.width, o.height);
  else if (ext == ".svg") surface = cairo_svg_surface_create(tmp.c_str(), o.width, o.height);
  else {
    surface = cairo_pdf_surface_create(tmp.c_str(), o.width, o.height);
    // a fixed date: the same input gives the same file
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
  }
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double font = std::max(11.0, o.width / 75.0);
  double y = 0.0;
  // the title's lines (split at '\n'), the first larger; a line too wide for the figure is set smaller
  for (std::size_t from = 0, line = 0; from < o.title.size(); ++line) {
    const std::size_t end = std::min(o.title.find('\n', from), o.title.size());
    const std::string text = o.title.substr(from, end - from);
    from = end + 1;
    double size = (line == 0 ? 1.2 : 1.0) * font;
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    if (e.x_advance > 0.96 * o.width) {
      size *= 0.96 * o.width / e.x_advance;
      cairo_set_font_size(cr, size);
    }
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    Text(cr, 0.5 * o.width, y + 0.6 * font, text, 0.5, 1.0);
    y += (line == 0 ? 1.6 : 1.35) * font;
  }
  if (y > 0.0) y += 0.6 * font;
  auto share = [](const Panel& p) { return std::isfinite(p.height) && p.height > 0.0 ? p.height : 1.0; };
  double shares = 0.0;
  for (const Panel& p : panels) shares += share(p);
  try {
    for (const Panel& p : panels) {
      const double h = (o.height - y) / shares * share(p);
      shares -= share(p);
      DrawPanel(cr, p, 0.0, y, o.width, h, font);
      y += h;
    }
  } catch (...) {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  cairo_destroy(cr);
  cairo_status_t st = CAIRO_STATUS_SUCCESS;
  if (ext == ".png") st = cairo_surface_write_to_png(surface, tmp.c_str());
  cairo_surface_finish(surface);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(file.string() + ": could not write the figure (" + cairo_status_to_string(st) + ")");
  }
  if (ext == ".svg") NormaliseSvg(tmp);
  std::filesystem::rename(tmp, file);
}

}  // namespace flange::renders
