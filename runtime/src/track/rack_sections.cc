#include "flange/runtime/track/rack_sections.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flange/formats/text_fields.h"

namespace flange::runtime {

namespace {
double SmoothStep(double u) { return u * u * (3.0 - 2.0 * u); }
}  // namespace

RackSections::RackSections(std::vector<Section> sections, double entry, double entry_stiffness)
    : sections_(std::move(sections)), entry_(entry), entry_stiffness_(entry_stiffness) {
  if (sections_.empty()) throw std::invalid_argument("the rack needs at least one section [from, to]");
  if (!(entry_ > 0.0) || !std::isfinite(entry_)) throw std::invalid_argument("the rack's entry length must be > 0 m");
  if (!(entry_stiffness_ > 0.0) || !std::isfinite(entry_stiffness_))
    throw std::invalid_argument("the rack's entry stiffness must be > 0 N/m");
  for (std::size_t k = 0; k < sections_.size(); ++k) {
    const Section& s = sections_[k];
    const std::string which =
        "rack section " + std::to_string(k + 1) + " [" + FormatNumber(s.from) + ", " + FormatNumber(s.to) + "]";
    if (!std::isfinite(s.from) || !std::isfinite(s.to) || !(s.from < s.to))
      throw std::invalid_argument(which + " must run forward (from < to, m)");
    if (k > 0 && !(s.from > sections_[k - 1].to))
      throw std::invalid_argument(which + " must begin after the section before it ends (sections in order, apart)");
    if (!(2.0 * entry_ <= s.to - s.from))
      throw std::invalid_argument(which + " is shorter than its entry and exit (2 x " + FormatNumber(entry_) + " m)");
  }
}

double RackSections::Engagement(double s) const {
  if (sections_.empty()) return 1.0;
  // the first section not yet passed
  const auto it =
      std::lower_bound(sections_.begin(), sections_.end(), s, [](const Section& a, double v) { return a.to < v; });
  if (it == sections_.end() || s <= it->from) return 0.0;
  if (s < it->from + entry_) return SmoothStep((s - it->from) / entry_);
  if (s > it->to - entry_) return SmoothStep((it->to - s) / entry_);
  return 1.0;
}

double RackSections::Share(double e, double k) const {
  if (e >= 1.0) return 1.0;
  if (e <= 0.0) return 0.0;
  return e * entry_stiffness_ / (e * entry_stiffness_ + (1.0 - e) * k);
}

}  // namespace flange::runtime
