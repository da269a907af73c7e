// VehicleDynamics on the inertial rail (§1.1.3.2 Table 1.1, §1.3.2): each
// wheelset's rail bodies, their states after the model's, loaded by their
// wheels and carried by their bushings to the track bed.
#include "flange/runtime/vehicle/vehicle.h"

namespace flange::runtime {

void VehicleDynamics::WheelsetContactsAt(double t, const double* x, int w, int passes, WheelsetContacts* c,
                                         WheelsetMotion* motion) const {
  const WheelRailContact& contact = ContactOf(w);
  const WheelsetMotion m = Motion(t, x, w);
  if (motion != nullptr) *motion = m;
  if (rail_first_ < 0) {
    contact.Contacts(m, passes, c);
    return;
  }
  const std::size_t k = static_cast<std::size_t>(wheelset_of_[static_cast<std::size_t>(w)]);
  RailBodies rails;
  for (int side = 0; side < 2; ++side) {
    const std::size_t i = static_cast<std::size_t>(side);
    rails.lateral[i] = x[RailState(k, side, 0)];
    rails.vertical[i] = x[RailState(k, side, 1)];
    rails.lateral_rate[i] = x[RailState(k, side, 0) + 4];
    rails.vertical_rate[i] = x[RailState(k, side, 1) + 4];
  }
  contact.Contacts(m, rails, 0.5 * model_.bodies[static_cast<std::size_t>(w)].mass, c);
}

void VehicleDynamics::RailBodiesRhs(int i, const double* x, const Wrench& contact, double* xdot) const {
  const std::size_t k = static_cast<std::size_t>(wheelset_of_[static_cast<std::size_t>(i)]);
  const ContactSettings& cs = conditions_.contact;
  for (int side = 0; side < 2; ++side) {
    const std::size_t si = static_cast<std::size_t>(side);
    const int u = RailState(k, side, 0), w = RailState(k, side, 1);
    xdot[u] = x[u + 4];
    xdot[w] = x[w + 4];
    xdot[u + 4] = (contact.rail_y[si] - contact.rail_cy[si] * x[u] - cs.rail_lateral_damping * x[u + 4]) / cs.rail_mass;
    xdot[w + 4] =
        (contact.rail_q[si] - contact.rail_cz[si] * x[w] - cs.rail_vertical_damping * x[w + 4]) / cs.rail_mass;
  }
}

void VehicleDynamics::PlaceRailBodies(double t, double* x) const {
  for (std::size_t k = 0; rail_first_ >= 0 && k < wheelsets_.size(); ++k) {
    WheelsetContacts c;
    contacts_[k].Contacts(Motion(t, x, wheelsets_[k]), &c);
    for (int side = 0; side < 2; ++side) {
      const ContactResult& r = c[static_cast<std::size_t>(side)][0];
      x[RailState(k, side, 0)] = r.rail_lateral;
      x[RailState(k, side, 1)] = r.rail_vertical;
      x[RailState(k, side, 0) + 4] = x[RailState(k, side, 1) + 4] = 0.0;
    }
  }
}

}  // namespace flange::runtime
