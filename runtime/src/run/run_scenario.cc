#include "flange/runtime/run/run_scenario.h"

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/runtime/contact/table_range.h"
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

RunSummary RunScenario(const Scenario& s, const std::filesystem::path& results, const ProgressFunction& progress) {
  CheckRunOutputs(s, results);
  const RunSetup setup = SetUpRun(s);
  const VehicleDynamics& v = *setup.dynamics;
  std::vector<double> x = setup.x0;
  Integrator in(
      x.size(), [&](double t, const double* a, double* d) { return v.Rhs(t, a, d); }, setup.solver, 0.0, x.data());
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
