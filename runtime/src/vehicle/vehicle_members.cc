// VehicleDynamics: one vehicle of a train alone, its rows of the right-hand
// side and its block of the Jacobian, for an integration partitioned by
// vehicle (partitioned_integrator.h).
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
  return QuotientJacobian(MemberBodies(m), states.data(), states.size(), t, x, inc, jac, work);
}

}  // namespace flange::runtime
