// The drives' sections of a vehicle file (vehicle_file.cc reads the rest):
// joints, gear meshes and a cog railway's racks.
#include "vehicle_file_drives.h"

namespace flange::runtime::vehicle_file {

namespace {

// the teeth's stiffness, damping and backlash, then the whole gear checked
void Mesh(Table& t, const std::string& where, const char* radius, Values& c, Gear* g, VehicleModel* m) {
  g->stiffness = c.Required(t, "stiffness", where);
  g->damping = c.Optional(t, "damping", where, 0.0);
  g->backlash = c.Optional(t, "backlash", where, 0.0);
  if (const std::string p = g->Problem(); !p.empty()) t.Fail(radius, where + ": " + p);
  t.Done();
  m->gears.push_back(*g);
}

}  // namespace

void ReadJoints(std::vector<Table> sections, Values& c, VehicleModel* model) {
  VehicleModel& m = *model;
  for (Table& t : sections) {
    Joint j;
    j.name = t.String("name", "");
    const std::string where = "joint '" + j.name + "'";
    if (j.name.empty()) t.Fail("name", "a joint needs a name");
    const std::string type = t.String("type", "");
    if (type == "revolute") j.type = JointType::kRevolute;
    else if (type == "prismatic") j.type = JointType::kPrismatic;
    else if (type == "fixed") j.type = JointType::kFixed;
    else t.Fail("type", where + ".type: expected \"revolute\", \"prismatic\" or \"fixed\", got \"" + type + "\"");
    j.parent = c.Body(t, "parent", where, false);
    j.child = c.Body(t, "child", where, false);
    j.point = c.Point(t, "point", where, true);
    if (j.type != JointType::kFixed) {
      const Eigen::Vector3d axis = c.Vector(t, "axis", where, true);
      if (!(axis.norm() > 1e-12)) t.Fail("axis", where + ".axis must not be zero");
      j.axis = axis.normalized();
    }
    if (j.parent == j.child) t.Fail("child", where + ": a body cannot hang on itself");
    if (m.bodies[static_cast<std::size_t>(j.child)].wheelset)
      t.Fail("child", where + ".child: a wheelset moves freely on its rails; hang the other body on it");
    for (const Joint& other : m.joints) {
      if (other.name == j.name) t.Fail("name", "two joints named '" + j.name + "'");
      if (other.child == j.child)
        t.Fail("child", where + ".child: body '" + m.bodies[static_cast<std::size_t>(j.child)].name +
                            "' already hangs on joint '" + other.name + "'");
    }
    t.Done();
    m.joints.push_back(j);
  }
}

void ReadGears(std::vector<Table> sections, Values& c, VehicleModel* model) {
  VehicleModel& m = *model;
  for (Table& t : sections) {
    Gear g;
    g.name = t.String("name", "gear"), g.stage = t.String("stage", "");
    const std::string where = "gear '" + g.name + "'";
    g.body_a = c.Body(t, "a", where, true), g.body_b = c.Body(t, "b", where, false);
    g.centre_a = c.Point(t, "centre_a", where, true);
    g.centre_b = c.Point(t, "centre_b", where, true);
    g.radius_a = c.Required(t, "radius_a", where);
    g.radius_b = c.Required(t, "radius_b", where);
    const std::string mesh = t.String("mesh", "external");
    if (mesh != "external" && mesh != "internal")
      t.Fail("mesh", where + ".mesh: expected \"external\" or \"internal\", got \"" + mesh + "\"");
    g.internal = mesh == "internal";
    if (g.body_a < 0 || g.body_b < 0) t.Fail("a", where + ": a gear meshes two bodies, not the track");
    for (int i : {g.body_a, g.body_b})
      if (!m.bodies[static_cast<std::size_t>(i)].spins())
        t.Fail(i == g.body_a ? "a" : "b", where + ": body '" + m.bodies[static_cast<std::size_t>(i)].name +
                                              "' neither spins as a wheelset nor is a rotor (rotor = true)");
    Mesh(t, where, "radius_a", c, &g, model);
  }
}
// a cog railway's rack under a pinion (§1.5.3): a gear whose wheel is the track
void ReadRacks(std::vector<Table> sections, Values& c, VehicleModel* model) {
  for (Table& t : sections) {
    const std::string name = t.String("name", "rack"), where = "rack '" + name + "'";
    const int pinion = c.Body(t, "pinion", where, false);
    Gear g = Gear::Rack(pinion, c.Point(t, "centre", where, true), c.Required(t, "radius", where));
    g.name = name, g.stage = t.String("stage", "");
    // the 100 mm of the Riggenbach, Strub and Von Roll racks by default
    g.tooth_pitch = c.Optional(t, "tooth_pitch", where, 0.1);
    Mesh(t, where, "radius", c, &g, model);  // (the model's check: the pinion spins)
  }
}

}  // namespace flange::runtime::vehicle_file
