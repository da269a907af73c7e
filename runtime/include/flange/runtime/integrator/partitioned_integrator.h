// Time integration of x' = f(t, x) split into parts, each integrated by its
// own Integrator with its own steps and order: a train, one part per
// vehicle, where one system would take the smallest step and the lowest
// order any vehicle needs at every step (a coach in flange contact holds
// the whole train at BDF order 2).
//
// The parts advance one step at a time, always the one furthest behind
// (a multirate scheme with dense-output coupling; Guenther, Kvaernoe and
// Rentrop, BIT 41 (2001) 504, and Savcenco, Hundsdorfer and Verwer, BIT 47
// (2007) 137, for the idea of each part at its own step). A part's
// right-hand side reads the others' states from their solvers'
// interpolating polynomials where they have got to (every other part is
// at least as far), and beyond that extrapolates them from their last
// step's end: a displacement whose velocity is known (velocity_of) to
// second order, x + v tau + a tau^2 / 2, any other state linearly. So the
// coupling's error is the neighbours' own integration error inside their
// steps and an extrapolation over at most one step beyond. (The solvers'
// higher derivatives extrapolate a smooth system better but amplify a
// vehicle's contact and friction switches: a coupling's tension in a
// curve came out several times further from the converged run.) The
// parts are stepped in a fixed order, so a run is reproducible. Momentum
// passes between the parts exactly only as the extrapolation's error
// vanishes: a stiff coupling (a damper c with c h / m near 1 over a part's
// step h) costs steps and accuracy, most in the parts' common motion
// (partitioned_integrator_test.cc).
#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "flange/runtime/integrator/integrator.h"

namespace flange::runtime {

// Part p's rows of f: reads the whole state x (the other parts' as their
// solvers have them at t), writes part p's rows of xdot (the others' may
// be left as they were). Returns as RhsFunction.
using PartRhsFunction = std::function<int(std::size_t part, double t, const double* x, double* xdot)>;
// Part p's Jacobian block by difference quotients: jac column-major over
// its states in their order, from x and the increments inc over the whole
// state; work holds 3 n doubles (n: the whole state's size).
using PartJacobianFunction =
    std::function<int(std::size_t part, double t, const double* x, const double* inc, double* jac, double* work)>;

struct Partition {
  std::vector<std::vector<int>> parts;  // each part's states (indices into x), every state in exactly one
  // per part, the parts whose states its rows read (a coach: the coaches
  // coupled to it); empty: every other part
  std::vector<std::vector<int>> reads;
  std::vector<std::string> names;  // per part, for messages (empty: "part k")
};

class PartitionedIntegrator : public Stepper {
 public:
  // options as for one Integrator over x: their per-state tolerances and
  // velocity_of taken apart (a velocity in its displacement's part), each
  // part's Newton matrix dense (on its velocities when velocity_of is
  // given), max_steps per part between outputs; jacobian may be empty
  // (CVODE's difference quotients). Throws std::invalid_argument on a bad
  // partition.
  PartitionedIntegrator(std::size_t n, Partition partition, PartRhsFunction rhs, PartJacobianFunction jacobian,
                        const IntegratorOptions& options, double t0, const double* x0);
  ~PartitionedIntegrator() override;
  PartitionedIntegrator(const PartitionedIntegrator&) = delete;  // its parts call back into it
  PartitionedIntegrator& operator=(const PartitionedIntegrator&) = delete;

  bool Advance(double t_out, double* x) override;
  const std::string& error() const override { return error_; }
  // the parts' counts summed (steps: every part's), last_step the smallest
  IntegratorStats Stats() const override;
  std::size_t Parts() const { return parts_.size(); }
  IntegratorStats PartStats(std::size_t p) const;

 private:
  struct Part;
  // the whole state at t as part p's rows see it: the parts it reads at t,
  // its own x_p
  void Assemble(std::size_t p, double t, const double* x_p);
  // part q's states at t into whole_
  void Fetch(std::size_t q, double t);

  std::vector<std::unique_ptr<Part>> parts_;
  std::vector<std::vector<int>> reads_;
  std::vector<std::string> names_;
  PartRhsFunction rhs_;
  PartJacobianFunction jacobian_;
  long max_steps_;
  std::vector<long> taken_;                                         // per part, steps in the current Advance
  std::vector<double> whole_, whole_dot_, whole_inc_, whole_work_;  // scratch over the whole state
  std::string error_;
};

}  // namespace flange::runtime
