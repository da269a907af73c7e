// Two-point contact along a sweep of the wheel toward the flange
// (§1.3.1.1.2): the running-surface ("tread") and flange candidates are
// followed step by step, the jump criteria (eta_y, eta_n) detect the change
// of the lowest point onto the flange, and the critical position is refined
// between the two steps where the two candidates are equally low.
#pragma once
#include <functional>
#include <vector>

#include "flange/contact/nearest.h"

namespace flange::contact {

struct TwoPointTrack {
  std::vector<int> tread;   // per step: index of the running-surface candidate in that step's minima, -1 if none
  std::vector<int> flange;  // per step: index of the flange candidate, -1 if none
  int jump = -1;  // first step where the flange candidate is the lowest; -1 if the pair has one-point contact only
};

// steps: the minima of each step, ordered from far from the flange toward it.
TwoPointTrack TrackTwoPoint(const std::vector<std::vector<ContactPoint>>& steps, const ContactCriteria& criteria);

struct CriticalPosition {
  double s = 0;         // sweep parameter where both candidates are equally low (dy* or y*)
  ContactPoint tread;   // running-surface point there
  ContactPoint flange;  // flange point there
};

// Refines the critical position between s_before (last step with the tread
// lowest) and s_after (first step with the flange lowest). minima(s) gives
// the candidates at any s in between; tread/flange seed the search.
CriticalPosition RefineCritical(const std::function<std::vector<ContactPoint>(double)>& minima, double s_before,
                                double s_after, const ContactPoint& tread, const ContactPoint& flange,
                                double tolerance);

}  // namespace flange::contact
