// A direct linear solver for CVODE's Newton matrix M = I - gamma J of a
// mechanical system whose displacement rates are its velocities
// (x_p' = x_v(p) exactly). Those rows of M are e_p - gamma e_v(p), so
// z_p = b_p + gamma z_v and the velocities solve the reduced system
//   (M_vv + gamma M_vp) z_v = b_v - M_vp b_p,
// half the size: an eighth of the LU work (Eigen, partial pivoting).
// With blocks, M is taken block-diagonal (the entries between blocks as
// zero, the block-diagonal Jacobian of §1.4.4.1) and each block is reduced
// and factored alone. Internal to the integrator.
#pragma once
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include <utility>
#include <vector>

namespace flange::runtime {

// velocity_of[p] = index of the velocity of displacement p, -1 for states
// that are not displacements; block_of[i] = state i's block (empty: one
// block; a displacement shares its velocity's). Throws
// std::invalid_argument on a layout that breaks these.
SUNLinearSolver NewKinematicSolver(const std::vector<int>& velocity_of, const std::vector<int>& block_of,
                                   SUNContext ctx);

}  // namespace flange::runtime
