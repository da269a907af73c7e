#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/profiles/flange_dimensions.h"
#include "flange/profiles/standard.h"

namespace flange {

const char* const kWheelFrame = "SCW: origin on the running circle, y along the axle toward the flange, z up (mm)";
const char* const kRailFrame = "SCR: origin at the head top on the symmetry axis, y toward the track inside, z up (mm)";

const std::vector<StandardProfileInfo>& StandardProfiles() {
  static const std::vector<StandardProfileInfo> kList = {
      {"s1002",
       {},
       ProfileKind::kWheel,
       "S1002 wheel",
       "EN 13715 / UIC 510-2 S1002, sections A-H from their published equations"},
      {"cone20",
       {"wagon-1-20"},
       ProfileKind::kWheel,
       "1:20 coned wagon wheel",
       "1:20 cone, R12 root, 70 deg flank, Sd 32.5 / Sh 28 (EN 15313), line/arc construction"},
      {"cone40",
       {},
       ProfileKind::kWheel,
       "1:40 coned wheel",
       "1:40 cone, R12 root, 70 deg flank, Sd 32.5 / Sh 28 (EN 15313), line/arc construction"},
      {"60e1",
       {"uic60"},
       ProfileKind::kRail,
       "60E1 (UIC60) rail head",
       "EN 13674-1 60E1: R300 (|y| <= 10), R80, R13, 1:20 flank, 72 mm at 14 mm below crown"},
      {"54e1",
       {"uic54"},
       ProfileKind::kRail,
       "54E1 (UIC54) rail head",
       "EN 13674-1 54E1: R300, R80, R13, 1:20 flank, 70 mm at 14 mm below crown; crown chord "
       "and flank end as for 60E1"},
  };
  return kList;
}

const StandardProfileInfo& FindStandardProfile(const std::string& name) {
  const std::string key = ToLower(name);
  std::string known;
  for (const auto& info : StandardProfiles()) {
    if (info.name == key) return info;
    for (const auto& a : info.aliases) {
      if (a == key) return info;
    }
    known += (known.empty() ? "" : ", ") + info.name;
  }
  throw InputError("unknown standard profile '" + name + "' (known: " + known + ")");
}

PiecewiseProfile StandardDefinition(const std::string& name) {
  const std::string id = FindStandardProfile(name).name;
  if (id == "s1002") return S1002Definition();
  if (id == "cone20") return ConedWheelDefinition(1.0 / 20.0);
  if (id == "cone40") return ConedWheelDefinition(1.0 / 40.0);
  if (id == "60e1") return Rail60E1Definition();
  return Rail54E1Definition();
}

ProfileData MakeStandardProfile(const std::string& name, double step_mm) {
  const StandardProfileInfo& info = FindStandardProfile(name);
  ProfileData p;
  p.name = info.name;
  p.kind = info.kind;
  p.meta.Set("title", info.title);
  p.meta.Set("source", info.source);
  p.meta.Set("frame", info.kind == ProfileKind::kWheel ? kWheelFrame : kRailFrame);
  p.meta.Set("sample_step_mm", std::to_string(step_mm));
  StandardDefinition(info.name).Sample(step_mm, p.y_mm, p.z_mm);
  AnnotateFlangeDimensions(p);
  return p;
}

}  // namespace flange
