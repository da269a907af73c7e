#include "flange/runtime/integrator/integrator.h"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "block_matrix.h"
#include "kinematic_solver.h"

namespace flange::runtime {

struct Integrator::Impl {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  SUNMatrix a = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  bool explicit_rk = false;  // ERKStep instead of CVODE
  long max_steps = 0;        // between outputs (IntegratorOptions::max_steps)
  std::size_t n = 0;
  RhsFunction rhs;
  JacobianFunction jacobian;
  N_Vector ewt = nullptr;         // error weights, for the increments
  N_Vector dky = nullptr;         // Derivative's, made at its first call
  std::vector<double> inc, work;  // increments (n) and the model's scratch (3n)
  std::vector<double> full;       // banded: the model's Jacobian, dense (n x n)
  // the SUNDIALS handles are released here, so that also a constructor
  // that throws half way (a bad option) leaks none
  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (mem) {
      if (explicit_rk) ERKStepFree(&mem);
      else CVodeFree(&mem);
    }
    if (ls) SUNLinSolFree(ls);
    if (a) SUNMatDestroy(a);
    if (y) N_VDestroy(y);
    if (atol) N_VDestroy(atol);
    if (ewt) N_VDestroy(ewt);
    if (dky) N_VDestroy(dky);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {

int CvodeRhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* impl = static_cast<Integrator::Impl*>(user);
  return impl->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

// CVODE's dense difference-quotient increments (cvLsDenseDQJac):
// inc_j = max(sqrt(u) |y_j|, min_inc / w_j), min_inc = 1000 |h| u n |f|_wrms,
// handed to the model's structured Jacobian.
int CvodeJacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user, N_Vector, N_Vector, N_Vector) {
  auto* impl = static_cast<Integrator::Impl*>(user);
  const double u = SUN_UNIT_ROUNDOFF, srur = std::sqrt(u);
  CVodeGetErrWeights(impl->mem, impl->ewt);
  double h = 0.0;
  CVodeGetCurrentStep(impl->mem, &h);
  const double fnorm = N_VWrmsNorm(fy, impl->ewt);
  const double n = static_cast<double>(impl->n);
  const double min_inc = fnorm != 0.0 ? 1000.0 * std::abs(h) * u * n * fnorm : 1.0;
  const double* yv = N_VGetArrayPointer(y);
  const double* w = N_VGetArrayPointer(impl->ewt);
  for (std::size_t j = 0; j < impl->n; ++j) impl->inc[j] = std::max(srur * std::abs(yv[j]), min_inc / w[j]);
  if (double* columns = MatrixColumns(jac))
    return impl->jacobian(t, yv, N_VGetArrayPointer(fy), impl->inc.data(), columns, impl->work.data());
  // banded: the model's columns, kept within the band
  const int flag =
      impl->jacobian(t, yv, N_VGetArrayPointer(fy), impl->inc.data(), impl->full.data(), impl->work.data());
  if (flag != 0) return flag;
  const sunindextype n_s = static_cast<sunindextype>(impl->n), mu = SUNBandMatrix_UpperBandwidth(jac),
                     ml = SUNBandMatrix_LowerBandwidth(jac);
  for (sunindextype j = 0; j < n_s; ++j)
    for (sunindextype i = std::max<sunindextype>(0, j - mu); i <= std::min(n_s - 1, j + ml); ++i)
      SM_ELEMENT_B(jac, i, j) = impl->full[static_cast<std::size_t>(j * n_s + i)];
  return 0;
}

// per-state absolute tolerances into m.atol; false when there are none
bool PerStateTolerances(const IntegratorOptions& o, Integrator::Impl* m) {
  if (o.atol_per_state.empty()) return false;
  m->atol = N_VNew_Serial(static_cast<sunindextype>(m->n), m->ctx);
  for (std::size_t i = 0; i < m->n; ++i) N_VGetArrayPointer(m->atol)[i] = o.atol_per_state[i];
  return true;
}

void Check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + what + " failed (flag " + std::to_string(flag) + ")");
}

// the solvers' messages stay off stderr: a chunk's end is no error, and a
// real failure comes back as a flag that Advance names in one line
void QuietSolver(int, const char*, const char*, char*, void*) {}

}  // namespace

std::string CollapsedStepMessage(double t, double mean_step) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "the solver's step collapsed at t = %.6g s: %ld steps of %.3g s on average (below %.0e s); a "
                "body too light or an element too stiff for the run? (check the masses, inertias and stiffnesses)",
                t, kStepChunk, mean_step, kCollapsedStep);
  return buf;
}

bool IntegratorOptions::IsValid(std::size_t n, std::string* why) const {
  const auto fail = [why](std::string w) {
    *why = std::move(w);
    return false;
  };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(rtol) || rtol > 1.0) return fail("rtol must be in (0, 1]");
  if (!positive(atol)) return fail("atol must be positive and finite");
  if (!atol_per_state.empty()) {
    if (atol_per_state.size() != n) return fail("one absolute tolerance per state");
    for (double a : atol_per_state)
      if (!positive(a)) return fail("every per-state absolute tolerance must be positive and finite");
  }
  if (!velocity_of.empty()) {
    if (velocity_of.size() != n) return fail("velocity_of needs one entry per state");
    for (int v : velocity_of)
      if (v < -1 || v >= static_cast<long>(n)) return fail("velocity_of names a state beyond the system's");
  }
  if (layout == kBanded && half_bandwidth < 0) return fail("a banded Jacobian needs its half bandwidth");
  if (layout == kBlockDiagonal && block_of.size() != n)
    return fail("a block-diagonal Jacobian needs one block per state");
  if (!std::isfinite(max_step) || max_step < 0.0) return fail("max_step must be finite and >= 0");
  const int order_limit = method == kAdams ? 12 : 5;
  if (method != kExplicit && (max_order < 0 || max_order > order_limit))
    return fail("max_order must be 0 (the solver's own) to " + std::to_string(order_limit));
  if (jacobian_every < 0) return fail("jacobian_every must be >= 0");
  if (max_steps <= 0) return fail("max_steps must be positive");
  return true;
}

void UseMechanicalLayout(IntegratorOptions* o, std::vector<int> velocity_of, double atol_rate) {
  o->atol_per_state.resize(velocity_of.size());
  for (std::size_t i = 0; i < velocity_of.size(); ++i) o->atol_per_state[i] = velocity_of[i] >= 0 ? o->atol : atol_rate;
  o->velocity_of = std::move(velocity_of);
}

Integrator::Integrator(std::size_t n, RhsFunction rhs, const IntegratorOptions& o, double t0, const double* x0)
    : impl_(std::make_unique<Impl>()) {
  if (std::string why; !o.IsValid(n, &why)) throw std::invalid_argument("integrator: " + why);
  Impl& m = *impl_;
  m.n = n;
  m.max_steps = o.max_steps;
  m.rhs = std::move(rhs);
  Check(SUNContext_Create(nullptr, &m.ctx), "context");
  m.y = N_VNew_Serial(static_cast<sunindextype>(n), m.ctx);
  for (std::size_t i = 0; i < n; ++i) N_VGetArrayPointer(m.y)[i] = x0[i];
  if (o.method == IntegratorOptions::kExplicit) {
    // explicit Runge-Kutta: no Newton systems, so no Jacobian or linear solver
    m.explicit_rk = true;
    m.mem = ERKStepCreate(CvodeRhs, t0, m.y, m.ctx);
    if (!m.mem) throw std::runtime_error("ERKStep: create failed");
    Check(ERKStepSetUserData(m.mem, &m), "user data");
    Check(ERKStepSetErrHandlerFn(m.mem, QuietSolver, nullptr), "error handler");
    if (PerStateTolerances(o, &m)) Check(ERKStepSVtolerances(m.mem, o.rtol, m.atol), "tolerances");
    else Check(ERKStepSStolerances(m.mem, o.rtol, o.atol), "tolerances");
    Check(ERKStepSetMaxNumSteps(m.mem, kStepChunk), "max steps");
    if (o.max_step > 0.0) Check(ERKStepSetMaxStep(m.mem, o.max_step), "max step");
    return;
  }
  m.mem = CVodeCreate(o.method == IntegratorOptions::kBdf ? CV_BDF : CV_ADAMS, m.ctx);
  if (!m.mem) throw std::runtime_error("CVODE: create failed");
  Check(CVodeInit(m.mem, CvodeRhs, t0, m.y), "init");
  Check(CVodeSetUserData(m.mem, &m), "user data");
  Check(CVodeSetErrHandlerFn(m.mem, QuietSolver, nullptr), "error handler");
  if (PerStateTolerances(o, &m)) Check(CVodeSVtolerances(m.mem, o.rtol, m.atol), "tolerances");
  else Check(CVodeSStolerances(m.mem, o.rtol, o.atol), "tolerances");
  Check(CVodeSetMaxNumSteps(m.mem, kStepChunk), "max steps");
  if (o.max_order > 0) Check(CVodeSetMaxOrd(m.mem, o.max_order), "max order");
  if (o.method == IntegratorOptions::kBdf && o.stability_limit_detection)
    Check(CVodeSetStabLimDet(m.mem, SUNTRUE), "stability limit detection");
  if (o.max_step > 0.0) Check(CVodeSetMaxStep(m.mem, o.max_step), "max step");
  // the Newton matrix: dense, banded or block-diagonal
  const sunindextype ns = static_cast<sunindextype>(n);
  switch (o.layout) {
    case IntegratorOptions::kDense:
      m.a = SUNDenseMatrix(ns, ns, m.ctx);
      m.ls = o.velocity_of.empty() ? SUNLinSol_Dense(m.y, m.a, m.ctx) : NewKinematicSolver(o.velocity_of, {}, m.ctx);
      break;
    case IntegratorOptions::kBanded:
      m.a = SUNBandMatrix(ns, std::min<sunindextype>(o.half_bandwidth, ns - 1),
                          std::min<sunindextype>(o.half_bandwidth, ns - 1), m.ctx);
      m.ls = SUNLinSol_Band(m.y, m.a, m.ctx);
      if (o.jacobian) m.full.assign(n * n, 0.0);
      break;
    case IntegratorOptions::kBlockDiagonal:
      // with the model's Jacobian, copied and scaled on its blocks alone
      // (CVODE's own difference quotients need a dense matrix)
      m.a = o.block_of.empty() || !o.jacobian ? SUNDenseMatrix(ns, ns, m.ctx) : NewBlockMatrix(o.block_of, m.ctx);
      m.ls = NewKinematicSolver(o.velocity_of.empty() ? std::vector<int>(n, -1) : o.velocity_of, o.block_of, m.ctx);
      break;
  }
  Check(CVodeSetLinearSolver(m.mem, m.ls, m.a), "linear solver");
  if (o.jacobian_every > 0) Check(CVodeSetJacEvalFrequency(m.mem, o.jacobian_every), "Jacobian frequency");
  if (o.jacobian) {
    m.jacobian = o.jacobian;
    m.ewt = N_VNew_Serial(static_cast<sunindextype>(n), m.ctx);
    m.inc.assign(n, 0.0);
    m.work.assign(3 * n, 0.0);
    Check(CVodeSetJacFn(m.mem, CvodeJacobian), "Jacobian");
  }
}

Integrator::~Integrator() = default;

bool Integrator::Advance(double t_out, double* x) {
  double t = 0.0;
  const bool rk = impl_->explicit_rk;
  // the steps in chunks of kStepChunk (the solvers' own limit per call, so
  // that they return and the loop goes on where they stopped): a chunk whose
  // mean step is below kCollapsedStep ends the run with one line instead of
  // crawling on for the rest of max_steps (a body of a milligram did)
  int flag = 0;
  for (long taken = 0;;) {
    double t_before = 0.0;
    if (rk) ERKStepGetCurrentTime(impl_->mem, &t_before);
    else CVodeGetCurrentTime(impl_->mem, &t_before);
    flag = rk ? ERKStepEvolve(impl_->mem, t_out, impl_->y, &t, ARK_NORMAL)
              : CVode(impl_->mem, t_out, impl_->y, &t, CV_NORMAL);
    if (flag != (rk ? ARK_TOO_MUCH_WORK : CV_TOO_MUCH_WORK)) break;
    taken += kStepChunk;
    const double mean = (t - t_before) / static_cast<double>(kStepChunk);
    if (mean < kCollapsedStep) {
      for (std::size_t i = 0; i < impl_->n; ++i) x[i] = N_VGetArrayPointer(impl_->y)[i];
      error_ = CollapsedStepMessage(t, mean);
      return false;
    }
    if (taken >= impl_->max_steps) break;
  }
  for (std::size_t i = 0; i < impl_->n; ++i) x[i] = N_VGetArrayPointer(impl_->y)[i];
  if (flag < 0) {
    char* name = rk ? ERKStepGetReturnFlagName(flag) : CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS
    error_ =
        std::string(rk ? "ERKStep" : "CVODE") + " stopped at t = " + std::to_string(t) + " s: " + (name ? name : "?");
    std::free(name);
    return false;
  }
  return true;
}

bool Integrator::Step(double t_toward) {
  Impl& m = *impl_;
  double t = 0.0;
  const int flag = m.explicit_rk ? ERKStepEvolve(m.mem, t_toward, m.y, &t, ARK_ONE_STEP)
                                 : CVode(m.mem, t_toward, m.y, &t, CV_ONE_STEP);
  if (flag >= 0) return true;
  char* name = m.explicit_rk ? ERKStepGetReturnFlagName(flag) : CVodeGetReturnFlagName(flag);  // malloc'd
  error_ = std::string(m.explicit_rk ? "ERKStep" : "CVODE") + " stopped at t = " + std::to_string(t) +
           " s: " + (name ? name : "?");
  std::free(name);
  return false;
}

double Integrator::Time() const {
  double t = 0.0;
  if (impl_->explicit_rk) ERKStepGetCurrentTime(impl_->mem, &t);
  else CVodeGetCurrentTime(impl_->mem, &t);
  return t;
}

bool Integrator::Interpolate(double t, int k, double* out) const {
  Impl& m = *impl_;
  if (!m.dky) m.dky = N_VNew_Serial(static_cast<sunindextype>(m.n), m.ctx);
  const int flag = m.explicit_rk ? ERKStepGetDky(m.mem, t, k, m.dky) : CVodeGetDky(m.mem, t, k, m.dky);
  if (flag < 0) return false;
  std::copy(N_VGetArrayPointer(m.dky), N_VGetArrayPointer(m.dky) + m.n, out);
  return true;
}

IntegratorStats Integrator::Stats() const {
  IntegratorStats s;
  if (impl_->explicit_rk) {
    ERKStepGetNumSteps(impl_->mem, &s.steps);
    ERKStepGetNumRhsEvals(impl_->mem, &s.rhs_evaluations);
    ERKStepGetNumErrTestFails(impl_->mem, &s.error_test_failures);
    ERKStepGetLastStep(impl_->mem, &s.last_step);
    return s;
  }
  CVodeGetNumSteps(impl_->mem, &s.steps);
  CVodeGetNumRhsEvals(impl_->mem, &s.rhs_evaluations);
  CVodeGetNumJacEvals(impl_->mem, &s.jacobian_evaluations);
  CVodeGetNumNonlinSolvIters(impl_->mem, &s.nonlinear_iterations);
  CVodeGetNumErrTestFails(impl_->mem, &s.error_test_failures);
  CVodeGetLastStep(impl_->mem, &s.last_step);
  return s;
}

}  // namespace flange::runtime
