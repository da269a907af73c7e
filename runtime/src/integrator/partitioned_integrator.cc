#include "flange/runtime/integrator/partitioned_integrator.h"

#include <algorithm>
#include <stdexcept>

namespace flange::runtime {

struct PartitionedIntegrator::Part {
  std::vector<int> states;      // indices into the whole state
  double t = 0.0;               // where its last step ended
  std::vector<double> x, rate;  // its state and rate there
  std::vector<int> velocity;    // per state: its velocity's place in the part, or -1
  long chunk_steps = 0;         // steps since chunk_start (the collapse check)
  double chunk_start = 0.0;
  std::vector<double> buffer;  // an interpolated state
  std::unique_ptr<Integrator> in;
};

namespace {

// part p's options: the whole system's with its tolerances and velocities
// taken apart; its Newton matrix dense
IntegratorOptions PartOptions(const IntegratorOptions& o, const std::vector<int>& states, const std::vector<int>& local,
                              const std::vector<int>& part_of) {
  IntegratorOptions p = o;
  p.layout = IntegratorOptions::kDense;
  p.block_of.clear();
  p.half_bandwidth = -1;
  p.jacobian = nullptr;
  if (!o.atol_per_state.empty()) {
    p.atol_per_state.resize(states.size());
    for (std::size_t k = 0; k < states.size(); ++k)
      p.atol_per_state[k] = o.atol_per_state[static_cast<std::size_t>(states[k])];
  }
  if (!o.velocity_of.empty()) {
    p.velocity_of.resize(states.size());
    for (std::size_t k = 0; k < states.size(); ++k) {
      const int v = o.velocity_of[static_cast<std::size_t>(states[k])];
      p.velocity_of[k] = v < 0 ? -1 : local[static_cast<std::size_t>(v)];
      if (v >= 0 && part_of[static_cast<std::size_t>(v)] != part_of[static_cast<std::size_t>(states[k])])
        throw std::invalid_argument("partitioned integrator: state " + std::to_string(states[k]) +
                                    "'s velocity lies in another part");
    }
  }
  return p;
}

}  // namespace

PartitionedIntegrator::PartitionedIntegrator(std::size_t n, Partition partition, PartRhsFunction rhs,
                                             PartJacobianFunction jacobian, const IntegratorOptions& o, double t0,
                                             const double* x0)
    : reads_(std::move(partition.reads)),
      names_(std::move(partition.names)),
      rhs_(std::move(rhs)),
      jacobian_(std::move(jacobian)),
      max_steps_(o.max_steps),
      whole_(x0, x0 + n),
      whole_dot_(n),
      whole_inc_(n),
      whole_work_(3 * n) {
  std::vector<std::vector<int>>& parts = partition.parts;
  std::vector<int> local(n, -1), part_of(n, -1);
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (std::size_t k = 0; k < parts[p].size(); ++k) {
      const int i = parts[p][k];
      if (i < 0 || static_cast<std::size_t>(i) >= n || part_of[static_cast<std::size_t>(i)] >= 0)
        throw std::invalid_argument("partitioned integrator: state " + std::to_string(i) +
                                    " is outside the system or in two parts");
      part_of[static_cast<std::size_t>(i)] = static_cast<int>(p);
      local[static_cast<std::size_t>(i)] = static_cast<int>(k);
    }
  if (std::count(part_of.begin(), part_of.end(), -1) > 0)
    throw std::invalid_argument("partitioned integrator: every state must lie in a part");
  if (reads_.empty()) {
    reads_.resize(parts.size());
    for (std::size_t p = 0; p < parts.size(); ++p)
      for (std::size_t q = 0; q < parts.size(); ++q)
        if (q != p) reads_[p].push_back(static_cast<int>(q));
  }
  if (reads_.size() != parts.size() || (!names_.empty() && names_.size() != parts.size()))
    throw std::invalid_argument("partitioned integrator: one list of parts read and one name per part");
  for (std::size_t p = 0; p < parts.size(); ++p) {
    auto part = std::make_unique<Part>();
    part->states = std::move(parts[p]);
    const std::vector<int>& states = part->states;
    part->t = part->chunk_start = t0;
    part->x.resize(states.size());
    part->buffer.resize(states.size());
    for (std::size_t k = 0; k < states.size(); ++k) part->x[k] = x0[states[k]];
    // its rate at t0 with the others at x0: the first extrapolation's slope
    if (rhs_(p, t0, whole_.data(), whole_dot_.data()) != 0)
      throw std::invalid_argument("partitioned integrator: the right-hand side fails at the start");
    part->rate.resize(states.size());
    for (std::size_t k = 0; k < states.size(); ++k) part->rate[k] = whole_dot_[static_cast<std::size_t>(states[k])];
    IntegratorOptions po = PartOptions(o, states, local, part_of);
    part->velocity = po.velocity_of;
    if (jacobian_)
      po.jacobian = [this, p](double t, const double* xl, const double*, const double* inc, double* jac, double*) {
        Assemble(p, t, xl);
        const std::vector<int>& s = parts_[p]->states;
        for (std::size_t k = 0; k < s.size(); ++k) whole_inc_[static_cast<std::size_t>(s[k])] = inc[k];
        return jacobian_(p, t, whole_.data(), whole_inc_.data(), jac, whole_work_.data());
      };
    part->in = std::make_unique<Integrator>(
        states.size(),
        [this, p](double t, const double* xl, double* dl) {
          Assemble(p, t, xl);
          const int flag = rhs_(p, t, whole_.data(), whole_dot_.data());
          const std::vector<int>& s = parts_[p]->states;
          for (std::size_t k = 0; k < s.size(); ++k) dl[k] = whole_dot_[static_cast<std::size_t>(s[k])];
          return flag;
        },
        po, t0, part->x.data());
    parts_.push_back(std::move(part));
  }
  taken_.assign(parts_.size(), 0);
}

PartitionedIntegrator::~PartitionedIntegrator() = default;

void PartitionedIntegrator::Fetch(std::size_t q, double t) {
  Part& part = *parts_[q];
  const std::vector<int>& s = part.states;
  const double* from = part.x.data();
  if (t > part.t) {
    // beyond its last step: extrapolated from its end
    const double tau = t - part.t;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const int v = part.velocity.empty() ? -1 : part.velocity[k];
      part.buffer[k] =
          part.x[k] + tau * part.rate[k] + (v >= 0 ? 0.5 * tau * tau * part.rate[static_cast<std::size_t>(v)] : 0.0);
    }
    from = part.buffer.data();
  } else if (t < part.t) {
    if (part.in->Interpolate(t, 0, part.buffer.data())) from = part.buffer.data();
  }
  for (std::size_t k = 0; k < s.size(); ++k) whole_[static_cast<std::size_t>(s[k])] = from[k];
}

void PartitionedIntegrator::Assemble(std::size_t p, double t, const double* x_p) {
  for (int q : reads_[p]) Fetch(static_cast<std::size_t>(q), t);
  const std::vector<int>& s = parts_[p]->states;
  for (std::size_t k = 0; k < s.size(); ++k) whole_[static_cast<std::size_t>(s[k])] = x_p[k];
}

bool PartitionedIntegrator::Advance(double t_out, double* x) {
  std::fill(taken_.begin(), taken_.end(), 0);
  for (;;) {
    // the part furthest behind takes its next step
    std::size_t p = 0;
    for (std::size_t q = 1; q < parts_.size(); ++q)
      if (parts_[q]->t < parts_[p]->t) p = q;
    Part& part = *parts_[p];
    if (part.t >= t_out) break;
    auto name = [&] { return names_.empty() ? "part " + std::to_string(p + 1) : names_[p]; };
    if (++taken_[p] > max_steps_) {
      error_ = name() + ": more than " + std::to_string(max_steps_) + " steps to t = " + std::to_string(t_out) + " s";
      return false;
    }
    if (!part.in->Step(t_out)) {
      error_ = name() + ": " + part.in->error();
      return false;
    }
    part.t = part.in->Time();
    if (++part.chunk_steps == kStepChunk) {
      const double mean = (part.t - part.chunk_start) / static_cast<double>(kStepChunk);
      if (mean < kCollapsedStep) {
        error_ = name() + ": " + CollapsedStepMessage(part.t, mean);
        return false;
      }
      part.chunk_steps = 0;
      part.chunk_start = part.t;
    }
    if (!part.in->Interpolate(part.t, 0, part.x.data()) || !part.in->Interpolate(part.t, 1, part.rate.data())) {
      error_ = name() + ": no interpolation at t = " + std::to_string(part.t) + " s";
      return false;
    }
  }
  for (std::size_t q = 0; q < parts_.size(); ++q) Fetch(q, t_out);
  std::copy(whole_.begin(), whole_.end(), x);
  return true;
}

IntegratorStats PartitionedIntegrator::PartStats(std::size_t p) const { return parts_[p]->in->Stats(); }

IntegratorStats PartitionedIntegrator::Stats() const {
  IntegratorStats s;
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    const IntegratorStats q = PartStats(p);
    s.steps += q.steps;
    s.rhs_evaluations += q.rhs_evaluations;
    s.jacobian_evaluations += q.jacobian_evaluations;
    s.nonlinear_iterations += q.nonlinear_iterations;
    s.error_test_failures += q.error_test_failures;
    s.last_step = p == 0 ? q.last_step : std::min(s.last_step, q.last_step);
  }
  return s;
}

}  // namespace flange::runtime
