// A cog railway's rack along the track (§1.5): where it lies, in sections
// of track arc length, each with a sprung entry and exit piece over which
// a pinion's teeth come gradually into and out of mesh (Abt's spring-
// mounted entry section). A pinion's depth of mesh is 0 off the rack, 1 on
// it, and a smooth step 3u^2 - 2u^3 of the distance u (0..1) into an entry
// or out of an exit; the rack's teeth lie at multiples of the tooth pitch
// from s = 0 in every section. In an entry the pinion meets the rack
// through the entry piece's springs, stiffness k_e along the track at the
// pitch point at full depth, k_e e / (1 - e) at depth e, in series with
// its teeth's k: the mesh carries the share e k_e / (e k_e + (1 - e) k) of
// the teeth's force, so that a pinion entering out of phase is turned into
// the nearest gap by the springs, not by its teeth. Without sections the
// rack runs the whole length (the manual's model, §1.5.1). Evaluation
// never allocates.
#pragma once
#include <string>
#include <vector>

namespace flange::runtime {

class RackSections {
 public:
  struct Section {
    double from = 0, to = 0;  // m, arc length
  };
  RackSections() = default;  // the rack everywhere
  // sections in order along the track, apart (from < to, each after the
  // last's to); entry (m): the entry's and the exit's length, each at most
  // half its section; entry_stiffness: k_e (N/m). Throws
  // std::invalid_argument naming what is wrong.
  RackSections(std::vector<Section> sections, double entry, double entry_stiffness);

  bool everywhere() const { return sections_.empty(); }
  const std::vector<Section>& sections() const { return sections_; }
  double entry() const { return entry_; }
  double entry_stiffness() const { return entry_stiffness_; }
  // the depth of mesh (0..1) of a pinion whose pitch point is at arc length s (m)
  double Engagement(double s) const;
  // the share of its teeth's force (0..1) that a mesh of tooth stiffness
  // k (N/m) carries at depth e
  double Share(double e, double k) const;

 private:
  std::vector<Section> sections_;
  double entry_ = 0, entry_stiffness_ = 0;
};

}  // namespace flange::runtime
