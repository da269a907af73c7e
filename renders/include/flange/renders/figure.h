// Report figures with Cairo (§1.4.3.2-1.4.3.4): panels of line plots with
// axes, "nice" ticks, labels with units, a legend when a panel has more
// than one curve, written as PNG, SVG or PDF by the file's extension.
// Written beside the target and renamed (atomic); the same input gives the
// same file.
#pragma once
#include <filesystem>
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
  bool equal_aspect = false;  // one unit is as long on both axes (cross-sections)
};

struct FigureOptions {
  int width = 1200, height = 800;  // pixels (PNG) or points (SVG, PDF)
  std::string title;
};

// Panels stacked top to bottom. Throws std::invalid_argument for an
// unknown extension, no panels or a panel without data.
void WriteFigure(const std::filesystem::path& file, const FigureOptions& options, const std::vector<Panel>& panels);

// Tick positions between lo and hi at a 1, 2 or 5 times 10^k step, about
// `target` of them.
std::vector<double> NiceTicks(double lo, double hi, int target);

}  // namespace flange::renders
