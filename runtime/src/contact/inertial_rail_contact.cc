// WheelRailContact on inertial rails (§1.3.2): the rail bodies' deflections
// are given, so each wheel's contact is one table lookup, the candidates'
// Hertz forces at their approach, the separating contact's damping and the
// creep forces.
#include <cmath>

#include "flange/runtime/contact/wheel_rail_contact.h"
#include "rail_state.h"

namespace flange::runtime {

void WheelRailContact::Contacts(const WheelsetMotion& motion, const RailBodies& rails, double wheel_mass,
                                WheelsetContacts* out) const {
  const Axle axle(motion);
  // the rail bodies' own motion joins the rails' place and speed under the
  // wheel (the irregularities'): outward is +y for the left rail, down is -z
  WheelsetMotion m = motion;
  for (std::size_t si = 0; si < 2; ++si) {
    const double sign = si == 0 ? 1.0 : -1.0;
    m.rail_vy[si] += sign * rails.lateral_rate[si];
    m.rail_vz[si] -= rails.vertical_rate[si];
  }
  const double damping = 2.0 * s_.contact_damping_ratio * std::sqrt(wheel_mass);
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    const std::size_t si = static_cast<std::size_t>(side);
    const double dy = table_.data().side[si].scr_scw_m - sign * (m.y - m.rail_y[si]);
    const double height = m.z + sign * half_running_ * std::sin(m.roll) - m.rail_z[si] - m.wheel_lift[si];
    RailState st;
    Tables(m, side, &st);
    // the rail body giving way outward by u moves the wheel over it by +u
    const double u = rails.lateral[si], w = rails.vertical[si];
    Look(side, dy + u, -sign * m.roll, &st);
    st.u = u;
    st.dz = w;
    for (std::size_t k = 0; k < 2; ++k) {
      const ContactCandidate& c = k == 0 ? st.look.tread : st.look.flange;
      st.normal[k] = st.approach[k] = st.hertz[k] = 0.0;
      if (!c.valid) continue;
      HertzConstants(c, k, &st);
      const double d = c[kWheelHeight] - height - w;
      if (!(st.hertz[k] > 0.0) || d <= 0.0) continue;
      st.approach[k] = d;
      st.normal[k] = st.hertz[k] * d * std::sqrt(d);
    }
    std::array<ContactResult, 2>& wheel = (*out)[si];
    Finish(m, axle, side, st, &wheel, damping);
    for (ContactResult& r : wheel) r.height = height + w;
  }
}

}  // namespace flange::runtime
