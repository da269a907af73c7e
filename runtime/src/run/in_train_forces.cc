#include "in_train_forces.h"

#include <cstdio>
#include <map>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/results_schema.h"
#include "flange/formats/text_fields.h"

namespace flange::runtime {
namespace {

// "%.17g": the forces replay at full precision
std::string Full(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

void InTrainForces::Record(double t, const double* x) {
  v_.Elements(t, x, &states_);
  const std::size_t n = states_.couplings.size();
  on_a_.resize(n);
  on_b_.resize(n);
  time_.push_back(t);
  for (std::size_t k = 0; k < n; ++k) {
    on_a_[k].push_back(states_.couplings[k].on_a_body);
    on_b_[k].push_back(states_.couplings[k].on_b_body);
  }
}

void InTrainForces::Write(const std::filesystem::path& folder) const {
  const VehicleModel& m = v_.model();
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw InputError(folder.string(), "", "cannot make the folder for the in-train forces: " + ec.message());
  std::map<std::string, std::string> tables;  // per vehicle: its [[coupler]] tables
  for (std::size_t k = 0; k < m.couplings.size(); ++k) {
    const Coupling& c = m.couplings[k];
    for (int side = 0; side < 2; ++side) {
      const int body = side == 0 ? c.body_a : c.body_b;
      const TrainMember& member = *MemberOf(m, body);
      const std::string stem = h5::Slug(member.name) + "_" + h5::Slug(c.name);
      const std::vector<Eigen::Vector3d>& f = side == 0 ? on_a_[k] : on_b_[k];
      std::string& toml = tables[member.name];
      const Eigen::Vector3d p = (side == 0 ? c.point_a : c.point_b) - Eigen::Vector3d(member.offset, 0.0, 0.0);
      toml += "[[coupler]]  # " + std::string(side == 0 ? "rear" : "front") + " coupling '" + c.name + "'\n";
      toml += "name = \"" + c.name + "\"\nbody = \"" +
              m.bodies[static_cast<std::size_t>(body)].name.substr(member.name.size() + 1) + "\"\n";
      toml += "point = [" + Full(p.x()) + ", " + Full(p.y()) + ", " + Full(p.z()) + "]\naxis = \"time\"\n";
      const char* axis[3] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a) {
        std::string text = "# t (s)  f" + std::string(axis[a]) + " (N): coupling '" + c.name + "' on '" +
                           m.bodies[static_cast<std::size_t>(body)].name + "', its body axes\n";
        for (std::size_t i = 0; i < time_.size(); ++i) text += Full(time_[i]) + " " + Full(f[i](a)) + "\n";
        const std::string file = stem + "_f" + axis[a] + ".txt";
        WriteTextAtomically(folder / file, text);
        toml += "f" + std::string(axis[a]) + " = \"" + file + "\"\n";
      }
      toml += "\n";
    }
  }
  for (const auto& [vehicle, toml] : tables)
    WriteTextAtomically(folder / (h5::Slug(vehicle) + "_couplers.toml"),
                        "# in-train forces on train vehicle '" + vehicle +
                            "' (§1.4.2.6): paste into a scenario of\n"
                            "# that vehicle alone, the files relative to the scenario's folder\n\n" +
                            toml);
}

}  // namespace flange::runtime
