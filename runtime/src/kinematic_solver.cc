#include "kinematic_solver.h"

#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>

namespace flange::runtime {
namespace {

struct Content {
  std::vector<int> reduced;        // states solved for: all that are not displacements
  std::vector<int> position_of;    // per reduced state: its displacement, or -1
  std::vector<int> displacement;   // displacement states
  std::vector<int> velocity_slot;  // per displacement: the reduced index of its velocity
  Eigen::MatrixXd s;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd r;
  double gamma = 0.0;
};

Content* Of(SUNLinearSolver s) { return static_cast<Content*>(s->content); }

SUNLinearSolver_Type Type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID Id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

int Setup(SUNLinearSolver ls, SUNMatrix m) {
  Content& c = *Of(ls);
  auto M = [&](int i, int j) { return SM_ELEMENT_D(m, i, j); };
  // M(p, v(p)) = -gamma
  c.gamma = c.displacement.empty() ? 0.0 : -M(c.displacement[0], c.reduced[static_cast<std::size_t>(c.velocity_slot[0])]);
  const int n = static_cast<int>(c.reduced.size());
  for (int j = 0; j < n; ++j) {
    const int vj = c.reduced[static_cast<std::size_t>(j)], pj = c.position_of[static_cast<std::size_t>(j)];
    for (int i = 0; i < n; ++i) {
      const int vi = c.reduced[static_cast<std::size_t>(i)];
      c.s(i, j) = M(vi, vj) + (pj >= 0 ? c.gamma * M(vi, pj) : 0.0);
    }
  }
  c.lu.compute(c.s);
  return 0;
}

int Solve(SUNLinearSolver ls, SUNMatrix m, N_Vector x, N_Vector b, sunrealtype) {
  Content& c = *Of(ls);
  const double* bd = N_VGetArrayPointer(b);
  double* xd = N_VGetArrayPointer(x);
  const int n = static_cast<int>(c.reduced.size());
  for (int i = 0; i < n; ++i) {
    const int vi = c.reduced[static_cast<std::size_t>(i)];
    double r = bd[vi];
    for (int p : c.displacement) r -= SM_ELEMENT_D(m, vi, p) * bd[p];
    c.r(i) = r;
  }
  c.r = c.lu.solve(c.r);
  for (int i = 0; i < n; ++i) xd[c.reduced[static_cast<std::size_t>(i)]] = c.r(i);
  for (std::size_t k = 0; k < c.displacement.size(); ++k) {
    const int p = c.displacement[k];
    xd[p] = bd[p] + c.gamma * c.r(c.velocity_slot[k]);
  }
  return 0;
}

int Free(SUNLinearSolver ls) {
  if (!ls) return 0;
  delete Of(ls);
  ls->content = nullptr;
  SUNLinSolFreeEmpty(ls);
  return 0;
}

}  // namespace

SUNLinearSolver NewKinematicSolver(const std::vector<int>& velocity_of, SUNContext ctx) {
  auto* c = new Content;
  const int n = static_cast<int>(velocity_of.size());
  std::vector<int> slot(static_cast<std::size_t>(n), -1);
  std::vector<int> pos_of_vel(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i)
    if (velocity_of[static_cast<std::size_t>(i)] >= 0) pos_of_vel[static_cast<std::size_t>(velocity_of[static_cast<std::size_t>(i)])] = i;
  for (int i = 0; i < n; ++i) {
    if (velocity_of[static_cast<std::size_t>(i)] >= 0) continue;
    slot[static_cast<std::size_t>(i)] = static_cast<int>(c->reduced.size());
    c->reduced.push_back(i);
    c->position_of.push_back(pos_of_vel[static_cast<std::size_t>(i)]);
  }
  for (int i = 0; i < n; ++i) {
    const int v = velocity_of[static_cast<std::size_t>(i)];
    if (v < 0) continue;
    c->displacement.push_back(i);
    c->velocity_slot.push_back(slot[static_cast<std::size_t>(v)]);
  }
  const Eigen::Index r = static_cast<Eigen::Index>(c->reduced.size());
  c->s.resize(r, r);
  c->lu = Eigen::PartialPivLU<Eigen::MatrixXd>(r);
  c->r.resize(r);
  SUNLinearSolver ls = SUNLinSolNewEmpty(ctx);
  ls->content = c;
  ls->ops->gettype = Type;
  ls->ops->getid = Id;
  ls->ops->setup = Setup;
  ls->ops->solve = Solve;
  ls->ops->free = Free;
  return ls;
}

}  // namespace flange::runtime
