// [[train]] and [[coupling]]: a train's vehicles and the couplings between
// them (scenario.h TrainVehicleInput, CouplingInput; coupling.h).
#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/runtime/vehicle/vehicle_model.h"
#include "scenario_sections.h"

namespace flange::runtime::scenario_file {
namespace {

// the longest spacing between two vehicles' origins (m): a 100 m vehicle
constexpr double kMaxSpacing = 100.0;

TrainVehicleInput ReadTrainVehicle(Table t, const ScenarioPaths& paths, const Scenario& s) {
  TrainVehicleInput in;
  in.name = t.String("name");
  if (in.name.find('.') != std::string::npos) t.Fail("name", "train.name must not hold a '.' (it prefixes the bodies)");
  for (const TrainVehicleInput& other : s.train)
    if (other.name == in.name) t.Fail("name", "two vehicles of the train named '" + in.name + "'");
  in.kind = t.Enum("type", VehicleKind::kFile,
                   {{"file", VehicleKind::kFile}, {"manchester-vehicle1", VehicleKind::kManchesterVehicle1}});
  if (in.kind == VehicleKind::kFile) {
    if (!t.Has("file")) t.Fail("name", "train vehicle '" + in.name + "' needs file = \"vehicle.toml\"");
    in.file = paths.Input(t, "file");
  }
  in.spacing = s.train.empty() ? t.NumberIn("spacing", 0.0, 0.0, 0.0) : t.NumberIn("spacing", 0.0, 1.0, kMaxSpacing);
  if (!s.train.empty() && !t.Has("spacing"))
    t.Fail("spacing", "train vehicle '" + in.name + "' needs spacing (m from the previous vehicle's origin)");
  in.table = paths.Input(t, "table");
  if (t.Has("speed")) in.speed = t.NumberIn("speed", 0.0, 0.0, kMaxSpeed);
  // a [parameters] table overrides the vehicle file's parameters
  Table p = t.Section("parameters");
  if (p.present() && in.kind != VehicleKind::kFile) p.Fail("", "parameters are for a vehicle file's");
  for (const std::string& key : p.Keys()) {
    const toml::node* n = p.Node(key);
    if (n->is_number()) in.parameters[key] = FormatNumber(p.Number(key), 17);
    else if (n->is_string()) in.parameters[key] = p.String(key);
    else p.Fail(key, key + " must be a number or an expression (a parameter of the vehicle file)");
  }
  p.Done();
  t.Done();
  return in;
}

// rows of (stroke m, force N)
std::vector<std::vector<double>> Characteristic(Table& t, const std::string& key) {
  std::vector<std::vector<double>> rows = t.Rows(key, 2);
  if (rows.size() < 2) t.Fail(key, t.Name(key) + " needs two rows [stroke m, force N] or more, from [0, 0]");
  return rows;
}

CouplingInput ReadCoupling(Table t, const Scenario& s) {
  CouplingInput in;
  in.front = t.String("front");
  in.rear = t.String("rear");
  std::size_t front = s.train.size(), rear = s.train.size();
  for (std::size_t k = 0; k < s.train.size(); ++k) {
    if (s.train[k].name == in.front) front = k;
    if (s.train[k].name == in.rear) rear = k;
  }
  if (front == s.train.size()) t.Fail("front", "no vehicle '" + in.front + "' in the train");
  if (rear == s.train.size()) t.Fail("rear", "no vehicle '" + in.rear + "' in the train");
  if (rear != front + 1) t.Fail("rear", "a coupling joins a vehicle to the one right behind it in [[train]]");
  in.name = t.String("name", in.front + "-" + in.rear);
  for (const CouplingInput& other : s.couplings)
    if (other.name == in.name) t.Fail("name", "two couplings named '" + in.name + "'");
  in.front_body = t.String("front_body", in.front_body);
  in.rear_body = t.String("rear_body", in.rear_body);
  for (const char* key : {"front_point", "rear_point"}) {
    const auto p = t.Triple(key);
    if (!p) t.Fail("", std::string("coupling.") + key + " must be [x, y, z] (m, its vehicle's frame)");
    const Eigen::Vector3d v((*p)[0], (*p)[1], (*p)[2]);
    if (!(v.cwiseAbs().maxCoeff() <= kMaxVehiclePoint))
      t.Fail(key, std::string("coupling.") + key + " must lie within " + FormatNumber(kMaxVehiclePoint) +
                      " m of its vehicle's origin");
    (key[0] == 'f' ? in.front_point : in.rear_point) = v;
  }
  in.buffer = Characteristic(t, "buffer");
  in.draw = Characteristic(t, "draw");
  in.slack = t.NumberIn("slack", 0.0, 0.0, 1.0);
  in.preload = t.NumberIn("preload", 0.0, 0.0, 1e7);
  if (in.slack > 0.0 && in.preload > 0.0) t.Fail("preload", "a tightened coupling (preload) has no slack");
  in.friction = t.NumberIn("friction", 0.0, 0.0, 1.0);
  in.friction_velocity = t.NumberIn("friction_velocity", in.friction_velocity, 1e-5, 1.0);
  t.Done();
  return in;
}

}  // namespace

void ReadTrainSections(std::vector<Table> vehicles, std::vector<Table> couplings, const ScenarioPaths& paths,
                       Scenario* s) {
  for (Table& t : vehicles) s->train.push_back(ReadTrainVehicle(t, paths, *s));
  if (s->train.empty()) {
    if (!couplings.empty()) couplings.front().Fail("front", "[[coupling]] joins the vehicles of a [[train]]");
    return;
  }
  s->vehicle = VehicleKind::kTrain;
  for (Table& t : couplings) s->couplings.push_back(ReadCoupling(t, *s));
}

}  // namespace flange::runtime::scenario_file
