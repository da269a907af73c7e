#include "flange/profiles/line_arc_spec.h"

#include <toml++/toml.h>

#include <cmath>
#include <stdexcept>

#include "flange/formats/error.h"
#include "flange/profiles/flange_dimensions.h"
#include "flange/profiles/line_arc.h"
#include "flange/profiles/standard.h"

namespace flange {

ProfileData BuildProfileFromSpec(const std::filesystem::path& file) {
  const std::string f = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(f, "", "no such file");
  toml::table t;
  try {
    t = toml::parse_file(f);
  } catch (const toml::parse_error& e) {
    throw InputError(f, AtLine(e.source().begin.line), std::string(e.description()));
  }
  ProfileData p;
  p.name = t["name"].value_or(file.stem().string());
  const auto kind = t["kind"].value<std::string>();
  if (!kind) throw InputError(f, "", "missing kind = \"wheel\" | \"rail\"");
  p.kind = ParseProfileKind(*kind, f);
  const double step = t["step_mm"].value_or(0.25);
  if (!(step > 0.0 && step <= 5.0)) throw InputError(f, "step_mm", "must be in (0, 5] mm");
  const toml::array* pts = t["points"].as_array();
  if (!pts || pts->size() < 2) throw InputError(f, "points", "expected an array of at least 2 [y, z] pairs");
  const toml::array* radii = t["radii"].as_array();
  if (radii && radii->size() != pts->size()) {
    throw InputError(f, "radii", "has " + std::to_string(radii->size()) + " entries (expected " +
                                     std::to_string(pts->size()) + ", one per point)");
  }
  std::vector<Vertex> v;
  for (std::size_t i = 0; i < pts->size(); ++i) {
    const toml::array* pair = (*pts)[i].as_array();
    const std::string where = "points[" + std::to_string(i) + "]";
    if (!pair || pair->size() != 2) throw InputError(f, where, "expected [y, z] in mm");
    const auto y = (*pair)[0].value<double>();
    const auto z = (*pair)[1].value<double>();
    if (!y || !z || !std::isfinite(*y) || !std::isfinite(*z)) {
      throw InputError(f, where, "expected two finite numbers [y, z] in mm");
    }
    double r = 0.0;
    if (radii) {
      const auto rv = (*radii)[i].value<double>();
      if (!rv) throw InputError(f, "radii[" + std::to_string(i) + "]", "expected a number (mm)");
      r = *rv;
    }
    v.push_back({*y, *z, r});
  }
  try {
    BuildLineArcProfile(v).Sample(step, p.y_mm, p.z_mm);
  } catch (const std::invalid_argument& e) {
    throw InputError(f, "", e.what());
  }
  p.meta.Set("source", t["source"].value_or(std::string("line/arc specification ") + file.filename().string()));
  p.meta.Set("frame", p.kind == ProfileKind::kWheel ? kWheelFrame : kRailFrame);
  p.meta.Set("sample_step_mm", std::to_string(step));
  AnnotateFlangeDimensions(p);
  return p;
}

}  // namespace flange
