// Report figures with Cairo (§1.4.3.2-1.4.3.4): panels of line plots with
// axes, "nice" ticks, labels with units, a legend when a panel has more
// than one curve, written as PNG, SVG or PDF by the file's extension.
// Written beside the target and renamed (atomic); the same input gives the
// same file.
#pragma once
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace flange::renders {

struct Series {
  std::string label;         // legend text
  std::vector<double> x, y;  // same length; non-finite points break the line
  bool dashed = false;       // limits and references
  double markers = 0;        // > 0: a filled square of this many font heights at each point, no line
  int colour = -1;           // palette index; -1: by position in the panel
};

struct Panel {
  std::string x_label, y_label;  // with units, e.g. "distance (m)"
  std::vector<Series> series;
  bool log_x = false, log_y = false;
  bool equal_aspect = false;    // one unit is as long on both axes (cross-sections)
  std::vector<double> x_marks;  // dashed vertical lines at these abscissae (e.g. the ends of cant ramps)
  double height = 1.0;          // share of the figure's height, relative to the other panels' shares
  // a fixed abscissa range (panels sharing one time axis); NaN: the data's
  double x_from = std::numeric_limits<double>::quiet_NaN(), x_to = std::numeric_limits<double>::quiet_NaN();
};

struct FigureOptions {
  int width = 1200, height = 800;  // pixels (PNG) or points (SVG, PDF)
  std::string title;
};

// Panels stacked top to bottom. Throws std::invalid_argument for an
// unknown extension, no panels or a panel without data.
void WriteFigure(const std::filesystem::path& file, const FigureOptions& options, const std::vector<Panel>& panels);

// The axis label for tick labels divided by 10^e (e a multiple of 3): the
// unit with its SI prefix where one fits ("lateral (m)", -3: "lateral
// (mm)"; "force (N)", 3: "force (kN)"), "×10ᵉ" in the parentheses
// otherwise ("Y/Q (×10⁻³)").
std::string ScaledLabel(const std::string& label, int e);

// Tick positions between lo and hi at a 1, 2 or 5 times 10^k step, about
// `target` of them.
std::vector<double> NiceTicks(double lo, double hi, int target);

}  // namespace flange::renders
