#include "kinematic_solver.h"

#include "block_matrix.h"

#include <Eigen/Dense>
#include <map>
#include <stdexcept>

namespace flange::runtime {
namespace {

// one diagonal block of the Newton matrix, reduced to its velocities
struct Block {
  std::vector<int> reduced;        // states solved for: all that are not displacements
  std::vector<int> position_of;    // per reduced state: its displacement, or -1
  std::vector<int> displacement;   // displacement states
  std::vector<int> velocity_slot;  // per displacement: the reduced index of its velocity
  Eigen::MatrixXd s;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd r, x;  // right-hand side and solution (apart: an in-place solve allocates)
  // the Newton matrix's velocity rows at the displacement columns, copied
  // at each setup row by row: a solve reads them contiguously, not across
  // n columns of the whole matrix (a train's ten solvers' matrices do not
  // stay in cache between their solves)
  std::vector<double> rows_at_displacements;
};

struct Content {
  std::vector<Block> blocks;
  int n = 0;  // states
  double gamma = 0.0;
};

Content* Of(SUNLinearSolver s) { return static_cast<Content*>(s->content); }

SUNLinearSolver_Type Type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID Id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

int Setup(SUNLinearSolver ls, SUNMatrix m) {
  Content& c = *Of(ls);
  const double* a = MatrixColumns(m);
  auto M = [&](int i, int j) { return a[static_cast<std::size_t>(j) * static_cast<std::size_t>(c.n) + i]; };
  // M(p, v(p)) = -gamma
  for (const Block& b : c.blocks)
    if (!b.displacement.empty()) {
      c.gamma = -M(b.displacement[0], b.reduced[static_cast<std::size_t>(b.velocity_slot[0])]);
      break;
    }
  for (Block& b : c.blocks) {
    const int n = static_cast<int>(b.reduced.size());
    for (int j = 0; j < n; ++j) {
      const int vj = b.reduced[static_cast<std::size_t>(j)], pj = b.position_of[static_cast<std::size_t>(j)];
      for (int i = 0; i < n; ++i) {
        const int vi = b.reduced[static_cast<std::size_t>(i)];
        b.s(i, j) = M(vi, vj) + (pj >= 0 ? c.gamma * M(vi, pj) : 0.0);
      }
    }
    b.lu.compute(b.s);
    const std::size_t d = b.displacement.size();
    for (int i = 0; i < n; ++i)
      for (std::size_t k = 0; k < d; ++k)
        b.rows_at_displacements[static_cast<std::size_t>(i) * d + k] =
            M(b.reduced[static_cast<std::size_t>(i)], b.displacement[k]);
  }
  return 0;
}

int Solve(SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector bv, sunrealtype) {
  Content& c = *Of(ls);
  const double* bd = N_VGetArrayPointer(bv);
  double* xd = N_VGetArrayPointer(x);
  for (Block& b : c.blocks) {
    const int n = static_cast<int>(b.reduced.size());
    const std::size_t d = b.displacement.size();
    for (int i = 0; i < n; ++i) {
      const int vi = b.reduced[static_cast<std::size_t>(i)];
      const double* row = b.rows_at_displacements.data() + static_cast<std::size_t>(i) * d;
      double r = bd[vi];
      for (std::size_t k = 0; k < d; ++k) r -= row[k] * bd[b.displacement[k]];
      b.r(i) = r;
    }
    b.x = b.lu.solve(b.r);
    for (int i = 0; i < n; ++i) xd[b.reduced[static_cast<std::size_t>(i)]] = b.x(i);
    for (std::size_t k = 0; k < b.displacement.size(); ++k) {
      const int p = b.displacement[k];
      xd[p] = bd[p] + c.gamma * b.x(b.velocity_slot[k]);
    }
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

SUNLinearSolver NewKinematicSolver(const std::vector<int>& velocity_of, const std::vector<int>& block_of,
                                   SUNContext ctx) {
  const int n = static_cast<int>(velocity_of.size());
  if (!block_of.empty() && block_of.size() != velocity_of.size())
    throw std::invalid_argument("kinematic solver: one block per state");
  auto block = [&](int i) { return block_of.empty() ? 0 : block_of[static_cast<std::size_t>(i)]; };
  for (int i = 0; i < n; ++i)
    if (const int v = velocity_of[static_cast<std::size_t>(i)]; v >= 0 && block(v) != block(i))
      throw std::invalid_argument("kinematic solver: a displacement and its velocity must share a block");
  auto* c = new Content;
  c->n = n;
  std::map<int, std::size_t> index;  // block id -> position in c->blocks
  for (int i = 0; i < n; ++i)
    if (!index.count(block(i))) {
      index[block(i)] = c->blocks.size();
      c->blocks.emplace_back();
    }
  std::vector<int> slot(static_cast<std::size_t>(n), -1);
  std::vector<int> pos_of_vel(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i)
    if (velocity_of[static_cast<std::size_t>(i)] >= 0)
      pos_of_vel[static_cast<std::size_t>(velocity_of[static_cast<std::size_t>(i)])] = i;
  for (int i = 0; i < n; ++i) {
    if (velocity_of[static_cast<std::size_t>(i)] >= 0) continue;
    Block& b = c->blocks[index[block(i)]];
    slot[static_cast<std::size_t>(i)] = static_cast<int>(b.reduced.size());
    b.reduced.push_back(i);
    b.position_of.push_back(pos_of_vel[static_cast<std::size_t>(i)]);
  }
  for (int i = 0; i < n; ++i) {
    const int v = velocity_of[static_cast<std::size_t>(i)];
    if (v < 0) continue;
    Block& b = c->blocks[index[block(i)]];
    b.displacement.push_back(i);
    b.velocity_slot.push_back(slot[static_cast<std::size_t>(v)]);
  }
  for (Block& b : c->blocks) {
    const Eigen::Index r = static_cast<Eigen::Index>(b.reduced.size());
    b.s.resize(r, r);
    b.lu = Eigen::PartialPivLU<Eigen::MatrixXd>(r);
    b.r.resize(r);
    b.x.resize(r);
    b.rows_at_displacements.assign(b.reduced.size() * b.displacement.size(), 0.0);
  }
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
