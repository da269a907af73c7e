#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "flange/runtime/contact/friction.h"
#include "scenario_sections.h"

namespace flange::runtime::scenario_file {

namespace {

// The inertial rail bodies: the degrees of freedom, the keys for both
// sides, then Table 1.1's own per side (mleftrail, cyleftrail, ...).
void ReadRailBodies(Table& c, ContactSettings* k) {
  if (c.Has("rail_dofs")) {
    k->rail_dofs = {false, false, false};
    const char* names[kRailDofs] = {"lateral", "vertical", "roll"};
    for (const std::string& d : c.Strings("rail_dofs")) {
      int i = 0;
      while (i < kRailDofs && d != names[i]) ++i;
      if (i == kRailDofs)
        c.Fail("rail_dofs", c.Name("rail_dofs") + ": \"" + d + "\" is not one of lateral, vertical, roll");
      if (k->rail_dofs[static_cast<std::size_t>(i)]) c.Fail("rail_dofs", c.Name("rail_dofs") + ": \"" + d + "\" twice");
      k->rail_dofs[static_cast<std::size_t>(i)] = true;
    }
    if (k->rail_dofs == std::array<bool, kRailDofs>{false, false, false})
      c.Fail("rail_dofs", c.Name("rail_dofs") + " needs at least one of lateral, vertical, roll");
  }
  RailBody both = k->rail_bodies[0];
  // from a rail's metre (60 kg) to a track panel's share under a wheel (a
  // few hundred kg); 10 t bounds a study's extreme
  both.mass = c.NumberIn("rail_mass", both.mass, 1.0, 1e4);
  // a fastening's rotational stiffness from a soft pad's 1e4 to rigid
  both.roll_stiffness = c.NumberIn("rail_roll_stiffness", both.roll_stiffness, 1e2, kMaxStiffness);
  both.roll_damping = c.NumberIn("rail_roll_damping", both.roll_damping, 0.0, kMaxStiffness);
  both.roll_inertia = c.NumberIn("rail_roll_inertia", both.roll_inertia, 1e-3, 1e3);
  both.roll_depth = c.NumberIn("rail_roll_depth", both.roll_depth, 0.0, 1.0);
  for (std::size_t side = 0; side < 2; ++side) {
    RailBody& b = k->rail_bodies[side];
    b = both;
    const std::string on = side == 0 ? "leftrail" : "rightrail";
    b.mass = c.NumberIn("m" + on, b.mass, 1.0, 1e4);
    b.lateral_stiffness = c.NumberIn("cy" + on, k->rail_lateral_stiffness, 1e3, kMaxStiffness);
    b.lateral_damping = c.NumberIn("dissy" + on, k->rail_lateral_damping, 0.0, kMaxStiffness);
    b.vertical_stiffness = c.NumberIn("cz" + on, k->rail_vertical_stiffness, 1e3, kMaxStiffness);
    b.vertical_damping = c.NumberIn("dissz" + on, k->rail_vertical_damping, 0.0, kMaxStiffness);
    b.roll_stiffness = c.NumberIn("cangl" + on, b.roll_stiffness, 1e2, kMaxStiffness);
    b.roll_damping = c.NumberIn("dissang" + on, b.roll_damping, 0.0, kMaxStiffness);
  }
}

}  // namespace

void ReadContactSection(Table c, const ScenarioPaths& paths, Scenario* s) {
  if (!c.Has("table")) c.Fail("", "contact.table is required (a file from flange contact-table)");
  s->table = paths.Input(c, "table");
  const std::vector<std::string> own = c.Strings("wheelset_tables");
  for (std::size_t i = 0; i < own.size(); ++i) {
    if (own[i].empty()) {
      s->wheelset_tables.emplace_back();
      continue;
    }
    const std::filesystem::path p = paths.Resolve(c.Name("wheelset_tables"), own[i]);
    if (!std::filesystem::exists(p))
      c.Fail("wheelset_tables", c.Name("wheelset_tables") + "[" + std::to_string(i) + "]: no such file: " + p.string());
    s->wheelset_tables.push_back(p);
  }
  ContactSettings& k = s->contact;
  k.creep_model = c.Enum("creep_model", CreepModel::kLinearKalker,
                         {{"kalker", CreepModel::kLinearKalker},
                          {"fastsim", CreepModel::kFastsim},
                          {"polach", CreepModel::kPolach},
                          {"mueller", CreepModel::kMueller},
                          {"minov", CreepModel::kMinov}});
  k.mueller_exponent = c.NumberIn("mueller_m", k.mueller_exponent, 0.1, 100.0);
  k.polach.spin = c.Bool("polach_spin", k.polach.spin);
  k.shear_yield = c.NumberIn("shear_yield", k.shear_yield, kMinShearYield, kMaxShearYield);
  // Polach's reduction factors of the Kalker coefficient: at most 1 in his
  // papers; up to 10 allowed for studies
  k.polach.k_a = c.NumberIn("polach_ka", k.polach.k_a, 1e-3, 10.0);
  k.polach.k_s = c.NumberIn("polach_ks", k.polach.k_s, 1e-3, 10.0);
  FrictionLaw& f = k.friction;
  const std::string preset = c.String("friction_preset", "");
  if (!preset.empty()) {
    try {
      const FrictionPreset& fp = FindFrictionPreset(preset);
      f.a = fp.a;
      f.b = fp.b;
    } catch (const std::invalid_argument& e) {
      c.Fail("friction_preset", std::string("contact.friction_preset: ") + e.what());
    }
  }
  // the sliding-velocity decrease f0 ((1 - A) exp(-B v) + A) (§1.3.3), over a preset's
  f.a = c.NumberIn("friction_a", f.a, 0.0, 1.0);
  f.b = c.NumberIn("friction_b", f.b, 0.0, 1e3);
  f.running = c.NumberIn("friction", f.running, 0.0, 2.0);
  f.side = c.NumberIn("friction_side", f.running, 0.0, 2.0);
  f.angle_from = c.NumberIn("friction_angle_from_deg", f.angle_from / kDeg, 0.0, 90.0) * kDeg;
  f.angle_to = c.NumberIn("friction_angle_to_deg", f.angle_to / kDeg, 0.0, 90.0) * kDeg;
  if (std::string why; !f.IsValid(&why)) c.Fail("", "contact: " + why);
  k.rail_vertical_stiffness = c.NumberIn("rail_vertical_stiffness", k.rail_vertical_stiffness, 1e3, kMaxStiffness);
  k.rail_vertical_damping = c.NumberIn("rail_vertical_damping", k.rail_vertical_damping, 0.0, kMaxStiffness);
  k.rail_lateral_stiffness = c.NumberIn("rail_lateral_stiffness", k.rail_lateral_stiffness, 1e3, kMaxStiffness);
  k.rail_lateral_damping = c.NumberIn("rail_lateral_damping", k.rail_lateral_damping, 0.0, kMaxStiffness);
  s->rail_stiffness_file = paths.Input(c, "rail_stiffness_file");
  s->friction_file = paths.Input(c, "friction_file");
  s->friction_of_time = c.Enum("friction_axis", false, {{"distance", false}, {"time", true}});
  // the rail model (§1.4.2.4.1.1): massless (0-20 Hz) or inertial (to 100 Hz)
  k.rail_model = c.Enum("rail", k.rail_model, {{"massless", RailModel::kMassless}, {"inertial", RailModel::kInertial}});
  ReadRailBodies(c, &k);
  k.contact_damping_ratio = c.NumberIn("contact_damping_ratio", k.contact_damping_ratio, 0.0, 2.0);
  // the normal problem: Hertz, or Kik and Piotrowski's patches from a
  // multi-point table (inertial rail, §1.3.2)
  k.normal_model = c.Enum("normal", k.normal_model,
                          {{"hertz", NormalModel::kHertz}, {"kik-piotrowski", NormalModel::kKikPiotrowski}});
  k.kik_piotrowski.interpenetration_factor =
      c.NumberIn("interpenetration_factor", k.kik_piotrowski.interpenetration_factor, 0.05, 1.0);
  k.kik_piotrowski.strips =
      static_cast<int>(c.Integer("kik_piotrowski_strips", k.kik_piotrowski.strips, 1, kKikPiotrowskiMaxStrips));
  k.rail_outer_passes = static_cast<int>(c.Integer("rail_outer_passes", k.rail_outer_passes, 1, 64));
  k.jacobian_outer_passes = static_cast<int>(c.Integer("jacobian_outer_passes", k.jacobian_outer_passes, 1, 64));
  k.fastsim.strips = static_cast<int>(c.Integer("fastsim_strips", k.fastsim.strips, 1, 1000));
  k.fastsim.elements = static_cast<int>(c.Integer("fastsim_elements", k.fastsim.elements, 1, 1000));
  k.creep_speed_min = c.NumberIn("creep_speed_min", k.creep_speed_min, 1e-6, 10.0);
  s->jump_limit = c.Positive("jump_limit", s->jump_limit);
  c.Done();
}

}  // namespace flange::runtime::scenario_file
