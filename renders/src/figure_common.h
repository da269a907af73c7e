// Small helpers shared by the figure files (renders/src/*_figures.cc).
#pragma once
#include <cstdio>
#include <string>

#include "flange/renders/figure.h"
#include "flange/runtime/contact/creep_force.h"

namespace flange::renders {

// "name (units)", or the name alone for dimensionless values
inline std::string Axis(const std::string& name, const std::string& units) {
  return units.empty() || units == "1" ? name : name + " (" + units + ")";
}

// printf into a string: the line a figure command prints
template <class... A>
std::string Line(const char* format, A... args) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, format, args...);
  std::string s(buf);
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

// Text for HTML: &, < and > escaped (the report's index.html)
inline std::string HtmlEscape(const std::string& v) {
  std::string o;
  for (char c : v)
    o += c == '&'   ? std::string("&amp;")
         : c == '<' ? std::string("&lt;")
         : c == '>' ? std::string("&gt;")
                    : std::string(1, c);
  return o;
}

// A FASTSIM traction field drawn: the patch map (edge, adhesion and slip
// elements, traction arrows) and the centre strip's traction against the
// friction bound (renders/src/contact_figures.cc).
struct PatchPanels {
  Panel map, strip;
};
PatchPanels DrawPatch(const runtime::PatchInput& p, const runtime::PatchTraction& field);

}  // namespace flange::renders
