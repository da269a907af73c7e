#include "flange/runtime/run/run_scenario.h"

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/runtime/contact/table_range.h"
#include "flange/runtime/integrator/partitioned_integrator.h"
#include "flange/runtime/run/run_setup.h"
#include "flange/runtime/run/state_file.h"
#include "in_train_forces.h"
#include "results_file.h"

namespace flange::runtime {

void CheckRunOutputs(const Scenario& s, const std::filesystem::path& results) {
  std::vector<std::filesystem::path> outputs = {results};
  if (!s.save_state.empty()) outputs.push_back(s.save_state);
  // the in-train forces' folder: made when missing, so its parent must be writable
  if (!s.in_train_forces.empty())
    outputs.push_back(std::filesystem::is_directory(s.in_train_forces) ? s.in_train_forces / "couplers.toml"
                                                                       : s.in_train_forces);
  CheckOutputPaths(outputs, s.Inputs());
}

void CheckRunSetUp(const Scenario& s, const std::filesystem::path& results) {
  CheckRunOutputs(s, results);
  const RunSetup setup = SetUpRun(s);
  const ResultsFile file(results, s, setup);  // not finished: its file is removed
}

namespace {

// one integrator, or one per vehicle of a train (solver.partition), each
// vehicle reading the states of those its couplings join it to
std::unique_ptr<Stepper> NewStepper(const Scenario& s, const RunSetup& setup) {
  const VehicleDynamics& v = *setup.dynamics;
  if (!s.partition_vehicles)
    return std::make_unique<Integrator>(
        setup.x0.size(), [&v](double t, const double* a, double* d) { return v.Rhs(t, a, d); }, setup.solver, 0.0,
        setup.x0.data());
  const VehicleModel& m = v.model();
  Partition partition;
  partition.parts = v.VehicleColumnGroups().rows;
  partition.reads.resize(m.members.size());
  for (const TrainMember& member : m.members) partition.names.push_back(member.name);
  auto member_of = [&m](int body) {
    const TrainMember* t = MemberOf(m, body);
    return t != nullptr ? static_cast<int>(t - m.members.data()) : -1;
  };
  for (const Coupling& c : m.couplings) {
    const int a = member_of(c.body_a), b = member_of(c.body_b);
    if (a < 0 || b < 0 || a == b) continue;
    partition.reads[static_cast<std::size_t>(a)].push_back(b);
    partition.reads[static_cast<std::size_t>(b)].push_back(a);
  }
  PartJacobianFunction jacobian = [&v, parts = partition.parts](std::size_t p, double t, const double* x,
                                                                const double* inc, double* jac, double* work) {
    return v.MemberJacobian(static_cast<int>(p), parts[p], t, x, inc, jac, work);
  };
  return std::make_unique<PartitionedIntegrator>(
      setup.x0.size(), std::move(partition),
      [&v](std::size_t p, double t, const double* x, double* d) { return v.MemberRhs(static_cast<int>(p), t, x, d); },
      std::move(jacobian), setup.solver, 0.0, setup.x0.data());
}

}  // namespace

RunSummary RunScenario(const Scenario& s, const std::filesystem::path& results, const ProgressFunction& progress) {
  CheckRunOutputs(s, results);
  const RunSetup setup = SetUpRun(s);
  const VehicleDynamics& v = *setup.dynamics;
  std::vector<double> x = setup.x0;
  const std::unique_ptr<Stepper> stepper = NewStepper(s, setup);
  Stepper& in = *stepper;
  ResultsFile file(results, s, setup);
  InTrainForces in_train(v);
  const bool keep_in_train = !s.in_train_forces.empty();
  const VehicleRecorder& rec = file.recorder();
  RunSummary sum;
  const std::vector<int> ws = v.model().Wheelsets();
  double calm_since = -1.0;  // start of the current stretch below settle_energy
  auto check = [&](double t) -> Stop {
    for (std::size_t k = 0; k < ws.size(); ++k) {
      const TableExitAt e = ExitOf(v.contact(k).table(), rec.OffsetOnRail(k, 0), rec.OffsetOnRail(k, 1));
      if (e.exit == TableExit::kInside) continue;
      const std::string stopped = "stopped at t = " + FormatNumber(t) + " s: lateral shift beyond the contact table ";
      if (e.exit == TableExit::kFlangeSide) return {stopped + "(derailment)", false};
      // the other wheel in flange contact, this one past the table's field
      // side: the table is too narrow for the track, nothing has climbed
      return {stopped + "(not a derailment: wheelset " + std::to_string(k + 1) + "'s " +
                  (e.side == 0 ? "left" : "right") + " wheel at dy = " + FormatNumber(e.table_dy * 1e3, 3) +
                  " mm, past the table's " + FormatNumber(e.reach * 1e3, 3) +
                  " mm; a table with a wider --dy-min/--dy-max reaches it)",
              false};
    }
    if (s.settle_energy <= 0.0) return {};
    if (v.KineticEnergy(x.data()) >= s.settle_energy) {
      calm_since = -1.0;
      return {};
    }
    if (calm_since < 0.0) calm_since = t;
    if (t - calm_since < s.settle_time - 1e-9) return {};
    return {"settled at t = " + FormatNumber(t) + " s (kinetic energy below " + FormatNumber(s.settle_energy) +
                " J for " + FormatNumber(s.settle_time) + " s)",
            true};
  };
  RunLoop(
      s.duration, s.output_step, in, x.data(),
      [&](double t) {
        file.Record(t, x.data(), &sum);
        if (keep_in_train) in_train.Record(t, x.data());
      },
      check, v.profile(), progress, &sum);
  if (!s.save_state.empty() && sum.ok)
    WriteStateFile(s.save_state, {v.model().name, sum.simulated, x, static_cast<int>(v.model().bodies.size())}, s.text);
  if (keep_in_train) in_train.Write(s.in_train_forces);
  file.Finish(sum);
  return sum;
}

}  // namespace flange::runtime
