// Time integration of x' = f(t, x) with SUNDIALS: CVODE (BDF with a
// difference-quotient Jacobian, dense, banded or block-diagonal, for stiff
// runs; Adams for non-stiff ones) or
// an explicit adaptive Runge-Kutta method (ARKODE ERKStep, the default
// embedded pair of order 4), error-controlled; the integer flag checks live
// here, at one boundary.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace flange::runtime {

// Right-hand side: writes xdot from (t, x); returns 0, or > 0 for a
// recoverable failure (CVODE retries with a smaller step), < 0 to stop.
using RhsFunction = std::function<int(double t, const double* x, double* xdot)>;

// Optional Jacobian of f by difference quotients that know the model's
// structure: fills jac (column-major n x n) at (t, x) with fx = f(t, x),
// perturbing state j by inc[j] (CVODE's own increments); work holds 3n
// doubles. Returns 0, or like RhsFunction.
using JacobianFunction =
    std::function<int(double t, const double* x, const double* fx, const double* inc, double* jac, double* work)>;

struct IntegratorOptions {
  enum Method { kBdf, kAdams, kExplicit } method = kBdf;
  double rtol = 1e-6;
  double atol = 1e-9;
  // per-state absolute tolerances (size n) instead of atol, e.g. looser on
  // velocities than on displacements
  std::vector<double> atol_per_state;
  // velocity_of[p]: the state that is displacement p's rate (x_p' = x_v
  // exactly), -1 for the others. When given, the Newton systems are solved
  // on the velocities alone (kinematic_solver.h); empty: plain dense LU.
  std::vector<int> velocity_of;
  // empty: CVODE's difference quotients (dense: one f per column; banded:
  // one per 2 half_bandwidth + 1 columns)
  JacobianFunction jacobian;
  // BDF/Adams: the Newton matrix I - gamma J
  //   kDense: dense (with velocity_of, solved on the velocities);
  //   kBanded: only entries with |i - j| <= half_bandwidth, band LU of
  //     SUNDIALS (the states should be ordered so that coupled ones are near);
  //   kBlockDiagonal: only entries within the blocks of block_of (per body,
  //     §1.4.4.1), each block factored alone: the coupling between blocks is
  //     left to the Newton iteration
  enum Layout { kDense, kBanded, kBlockDiagonal } layout = kDense;
  int half_bandwidth = -1;    // kBanded: >= 0
  std::vector<int> block_of;  // kBlockDiagonal: one block id per state
  double max_step = 0.0;      // 0: no limit
  // BDF/Adams: the highest order (BDF 1-5, Adams 1-12; 0: CVODE's own).
  // BDF 1 and 2 are A-stable; 3-5 are not, and can amplify lightly damped
  // stiff modes (flange contact on a laterally elastic rail).
  int max_order = 0;
  // BDF: CVODE's stability limit detection (Hindmarsh et al., SUNDIALS,
  // ACM TOMS 31 (2005) 363; CVodeSetStabLimDet), which lowers the order
  // where a step is limited by BDF 3-5's stability rather than by
  // accuracy: a lightly damped stiff mode (a gear or rack mesh at 10 % of
  // critical, 200-350 Hz) otherwise rings at orders 3-5 and holds the steps
  // small (a rack railcar: 26 291 steps in 30 s, 1 329 with it)
  bool stability_limit_detection = true;
  // BDF/Adams: at most this many steps between Jacobian evaluations
  // (CVODE's own default is 51). Flange contact switches the wheelsets'
  // stiffness within a few steps; with a Jacobian 51 steps old the modified
  // Newton iteration let a flanging wheelset run away (rising exponentially
  // off its rails within 20 ms) in some runs, which 20 (and 10, 30) cured in every case
  // tried (docs/commands/run.md).
  long jacobian_every = 20;
  long max_steps = 500000;  // between outputs

  // for a system of n states: tolerances positive and finite, rtol <= 1,
  // per-state tolerances, velocity_of and block_of of n entries (velocities
  // within [-1, n)), a banded layout's half bandwidth given, max_step
  // finite and >= 0, max_order within the method's (BDF 5, Adams 12),
  // jacobian_every >= 0 and max_steps > 0; false with the reason otherwise
  bool IsValid(std::size_t n, std::string* why) const;
};

// A mechanical layout: velocity_of[p] is the velocity of displacement p
// (-1 for velocities). Sets the kinematic solver, atol on displacements and
// atol_rate on velocities.
void UseMechanicalLayout(IntegratorOptions* o, std::vector<int> velocity_of, double atol_rate);

struct IntegratorStats {
  long steps = 0, rhs_evaluations = 0, jacobian_evaluations = 0, nonlinear_iterations = 0, error_test_failures = 0;
  double last_step = 0;
};

// A solver's steps are taken in chunks of kStepChunk: a chunk whose mean
// step is below kCollapsedStep (a wheelset at 50 m/s moving 50 nm a step)
// ends the run with CollapsedStepMessage's one line instead of crawling on
// for the rest of max_steps (a body of a milligram did).
inline constexpr long kStepChunk = 2000;
inline constexpr double kCollapsedStep = 1e-9;
std::string CollapsedStepMessage(double t, double mean_step);

// What a run steps from output to output: one integrator, or one per
// vehicle of a train (partitioned_integrator.h).
class Stepper {
 public:
  virtual ~Stepper() = default;
  // Advances to t_out; x receives the state. Returns false with a message
  // in error() when the solver fails (the state then is the last good one).
  virtual bool Advance(double t_out, double* x) = 0;
  virtual const std::string& error() const = 0;
  virtual IntegratorStats Stats() const = 0;
};

class Integrator : public Stepper {
 public:
  Integrator(std::size_t n, RhsFunction rhs, const IntegratorOptions& options, double t0, const double* x0);
  ~Integrator() override;
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  bool Advance(double t_out, double* x) override;
  const std::string& error() const override { return error_; }
  IntegratorStats Stats() const override;
  // One step of the solver's own, toward t_toward (which it may pass);
  // false with a message in error() when it fails.
  bool Step(double t_toward);
  double Time() const;  // where the last step ended (s)
  // The k-th derivative (0: the state) at t of the solver's interpolating
  // polynomial, t within its last step (k up to its order); false outside.
  bool Interpolate(double t, int k, double* out) const;

  struct Impl;  // CVODE handles (integrator.cc)

 private:
  std::unique_ptr<Impl> impl_;
  std::string error_;
};

}  // namespace flange::runtime
