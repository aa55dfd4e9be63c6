#pragma once
// The coarse level of the iterative solver's two-level preconditioner (spd_solver.hpp).
//
// IC(0) alone damps what varies from particle to particle, but the smooth, low-energy motions
// of a thin shell (bending over many spacings) take it hundreds of iterations, more the finer
// the model (a clamped thin plate d/a = 0.01, one solve to 1e-10: 58 iterations at 2,500
// particles, 234 at 10,000). A coarse space that holds those motions removes them in one step.
// It is built by aggregation: the particles are grouped into patches of about three spacings
// across, and each patch carries the motions a shell patch has at low energy:
//   - the six rigid motions (three translations, three rotations about the patch centre),
//   - three bending modes: the normal deflection w = s^2/2, s t, t^2/2 in the patch's tangent
//     coordinates (s, t), with the rotation that keeps the transverse shear zero (the director
//     follows the slope of w). Without them the coarse space misses the curvature of a bent
//     plate and the preconditioner stalls on thin plates (measured: no convergence to 1e-10
//     at 10,000 particles with the six rigid motions alone).
// The patch's basis is orthonormalised (singular value decomposition; directions a patch cannot
// carry, such as bending of a patch of one particle, are dropped), which gives the columns of
// the prolongation P; the coarse matrix is P^T K P (spd_solver.cpp).
#include <array>
#include <vector>

#include "core/model/vec.hpp"

namespace shellsph::solve {

// P by rows: degree of freedom d (of the system the solver takes) has the coefficients
// value[row_offset[d] .. row_offset[d+1]) on the coarse unknowns coarse_first[aggregate[d]] ..
// (one run of consecutive coarse unknowns: the basis of its own patch).
struct CoarseSpace {
  std::vector<int> aggregate;     // per dof, -1 for a dof the coarse level leaves out
  std::vector<int> coarse_first;  // per aggregate, its first coarse unknown; size aggregates + 1
  std::vector<int> row_offset;    // per dof (n + 1)
  std::vector<double> value;
  int aggregates() const {
    return coarse_first.empty() ? 0 : static_cast<int>(coarse_first.size()) - 1;
  }
  int size() const { return coarse_first.empty() ? 0 : coarse_first.back(); }
  bool empty() const { return size() == 0; }
};

// The particles' geometry and dofs: particle a has the full dofs first[a] .. first[a+1]-1, three
// translations then first[a+1] - first[a] - 3 rotations about the axes rotation_basis[a][k] (the
// rotation vector of its director is the sum of the rotation dofs times those axes). `dof_map` maps
// a full dof to the solver's dof (-1: not one of the solver's, e.g. the slave of an elimination);
// empty for the identity. Patches: greedy aggregation of the particles within radius_factor local
// spacings (distance in space; a particle's local spacing: the distance to its nearest particle,
// at most `spacing`, so that graded models get patches of their local size) of a seed particle,
// the rest joined to their nearest patch.
CoarseSpace aggregate_coarse_space(const std::vector<Vec3>& position,
                                   const std::vector<Vec3>& normal,
                                   const std::vector<std::array<Vec3, 2>>& rotation_basis,
                                   const std::vector<int>& first, const std::vector<int>& dof_map,
                                   int solver_dofs, double spacing, double radius_factor);

}  // namespace shellsph::solve
