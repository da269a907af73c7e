#include "flange/runtime/contact/creep_sweep.h"

#include <stdexcept>

namespace flange::runtime {
namespace {

double* SweptField(CreepCase* c, CreepSettings* s, const std::string& name) {
  if (name == "xi_x") return &c->creepage.xi;
  if (name == "xi_y") return &c->creepage.eta;
  if (name == "phi") return &c->creepage.phi;
  if (name == "load") return &c->normal_force;
  if (name == "friction") return &s->friction;
  throw std::invalid_argument("creep sweep: no input '" + name + "' (xi_x, xi_y, phi, load or friction)");
}

}  // namespace

CreepCurvesData SweepCreep(const CreepCase& base, const std::vector<CreepModel>& models, const CreepSettings& settings,
                           const std::string& swept, const std::vector<double>& values, const std::string& source) {
  CreepCurvesData d;
  d.swept = swept;
  d.swept_values = values;
  d.source = source;
  for (CreepModel m : models) d.curves.push_back({CreepModelName(m), {}, {}, {}, {}});
  for (double v : values) {
    CreepCase c = base;
    CreepSettings s = settings;
    *SweptField(&c, &s, swept) = v;
    const CreepEvaluation e = EvaluateCreep(c, models, s);
    d.xi_x.push_back(c.creepage.xi);
    d.xi_y.push_back(c.creepage.eta);
    d.phi.push_back(c.creepage.phi);
    d.normal_force.push_back(c.normal_force);
    d.friction.push_back(s.friction);
    d.a.push_back(e.patch.a);
    d.b.push_back(e.patch.b);
    d.max_pressure.push_back(e.patch.max_pressure);
    d.approach.push_back(e.from_hertz ? e.patch.penetration : 0.0);
    d.c11.push_back(e.kalker.c11);
    d.c22.push_back(e.kalker.c22);
    d.c23.push_back(e.kalker.c23);
    d.c33.push_back(e.kalker.c33);
    for (std::size_t k = 0; k < e.models.size(); ++k) {
      const ModelForce& f = e.models[k];
      CreepCurve& curve = d.curves[k];
      curve.fx.push_back(f.force.fx);
      curve.fy.push_back(f.force.fy);
      if (f.has_moment) curve.mz.push_back(f.moment);
      if (f.has_adhesion) curve.adhesion.push_back(f.force.adhesion_fraction);
    }
  }
  d.numbers = {{"young_pa", settings.material.young},
               {"poisson", settings.material.poisson},
               {"speed_m_s", settings.speed},
               {"fastsim_strips", settings.models.fastsim.strips},
               {"fastsim_elements", settings.models.fastsim.elements},
               {"polach_ka", settings.models.polach.k_a},
               {"polach_ks", settings.models.polach.k_s},
               {"polach_spin", settings.models.polach.spin ? 1.0 : 0.0},
               {"mueller_m", settings.models.mueller_exponent}};
  return d;
}

}  // namespace flange::runtime
