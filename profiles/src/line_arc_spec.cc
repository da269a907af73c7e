#include "flange/profiles/line_arc_spec.h"

#include <cmath>
#include <stdexcept>

#include "flange/formats/error.h"
#include "flange/formats/toml_input.h"
#include "flange/profiles/flange_dimensions.h"
#include "flange/profiles/line_arc.h"
#include "flange/profiles/standard.h"

namespace flange {

ProfileData BuildProfileFromSpec(const std::filesystem::path& file) {
  const std::string f = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(f, "", "no such file");
  const toml_input::Document doc = toml_input::Document::Read(file);
  toml_input::Table t = doc.Root();
  ProfileData p;
  p.name = t.String("name", file.stem().string());
  if (!t.Has("kind")) t.Fail("", "missing kind = \"wheel\" | \"rail\"");
  p.kind = ParseProfileKind(t.Choice("kind", "", {"wheel", "rail"}), f);
  const double step = t.NumberIn("step_mm", 0.25, 1e-3, 5.0);
  const std::vector<std::vector<double>> pts = t.Rows("points", 2);
  if (pts.size() < 2) t.Fail("points", "points: expected an array of at least 2 [y, z] pairs (mm)");
  const std::vector<double> radii = t.Numbers("radii");
  if (t.Has("radii") && radii.size() != pts.size())
    t.Fail("radii", "radii has " + std::to_string(radii.size()) + " entries (expected " + std::to_string(pts.size()) +
                        ", one per point)");
  const std::string source = t.String("source", std::string("line/arc specification ") + file.filename().string());
  t.Done();
  std::vector<Vertex> v;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double r = radii.empty() ? 0.0 : radii[i];
    if (r < 0.0) t.Fail("radii", "radii[" + std::to_string(i) + "] must be >= 0 mm");
    v.push_back({pts[i][0], pts[i][1], r});
  }
  try {
    BuildLineArcProfile(v).Sample(step, p.y_mm, p.z_mm);
  } catch (const std::invalid_argument& e) {
    throw InputError(f, "", e.what());
  }
  p.meta.Set("source", source);
  p.meta.Set("frame", p.kind == ProfileKind::kWheel ? kWheelFrame : kRailFrame);
  p.meta.Set("sample_step_mm", std::to_string(step));
  AnnotateFlangeDimensions(p);
  return p;
}

}  // namespace flange
