// VehicleDynamics: one vehicle of a train alone, its rows of the right-hand
// side and its block of the Jacobian, for an integration partitioned by
// vehicle (partitioned_integrator.h).
#include <algorithm>

#include "flange/runtime/vehicle/vehicle.h"

namespace flange::runtime {

BodyRange VehicleDynamics::MemberBodies(int m) const {
  const TrainMember& v = model_.members[static_cast<std::size_t>(m)];
  return {v.first_body, v.first_body + v.bodies};
}

int VehicleDynamics::MemberRhs(int m, double t, const double* x, double* xdot) const {
  const BodyRange only = MemberBodies(m);
  Wrench* contact = work_.contact.data();
  for (int w : wheelsets_)
    if (only.Has(w)) ContactWrench(t, x, w, conditions_.contact.rail_outer_passes, &contact[w]);
  return Evaluate(t, x, contact, xdot, nullptr, only);
}

int VehicleDynamics::MemberJacobian(int m, const std::vector<int>& states, double t, const double* x, const double* inc,
                                    double* jac, double* work) const {
  const BodyRange only = MemberBodies(m);
  const std::size_t size = static_cast<std::size_t>(StateSize()), n = states.size();
  // as VehicleBlockJacobian: the base with the Jacobian's outer passes, one
  // column at a time moving its own body's contacts alone
  const int passes = conditions_.contact.jacobian_outer_passes;
  Wrench* contact = work_.jacobian_contact.data();
  for (int w : wheelsets_)
    if (only.Has(w)) ContactWrench(t, x, w, passes, &contact[w]);
  double* xp = work;
  double* fp = work + size;
  double* f0 = work + 2 * size;
  if (const int flag = Evaluate(t, x, contact, f0, nullptr, only); flag != 0) return flag;
  std::copy(x, x + size, xp);
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t j = static_cast<std::size_t>(states[c]);
    bool moves = false;
    const int b = ColumnBody(j, &moves);
    const Wrench kept = b >= 0 ? contact[b] : Wrench{};
    xp[j] = x[j] + inc[j];
    if (moves) ContactWrench(t, xp, b, passes, &contact[b]);
    if (const int flag = Evaluate(t, xp, contact, fp, nullptr, only); flag != 0) return flag;
    for (std::size_t r = 0; r < n; ++r) {
      const std::size_t i = static_cast<std::size_t>(states[r]);
      jac[c * n + r] = (fp[i] - f0[i]) / inc[j];
    }
    if (b >= 0) contact[b] = kept;
    xp[j] = x[j];
  }
  return 0;
}

}  // namespace flange::runtime
