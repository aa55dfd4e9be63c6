#pragma once
// A constrained SPD step: K dq = r on the dofs of the particles, with the support rows
// C dq = g (elimination.hpp) imposed exactly, K = sum of local matrices of the stress points.
//
// Two ways to an SPD system, chosen by what they cost:
//   - master-slave elimination (elimination.hpp): T^T K T, exact, used when the expansions of
//     the slaves stay short (supports on a few particles);
//   - augmented Lagrangian: K + C^T W C (W per row: weight_factor times the stiffness of the
//     row's own dofs over |c_r|^2) is SPD with K's sparsity, and the multiplier iteration
//       x = (K + C^T W C)^-1 (r - C^T mu + C^T W g),   mu += W (C x - g)
//     drives C x - g to round-off with the one factorisation (a few solves). Used for edge
//     supports, where the MLS rows of neighbouring edge particles share particles and the slave
//     block C_s is banded: C_s^-1 is then full along an edge in practice (slow decay)
//     and T couples every near-edge dof of an edge (measured on the 41 x 41 quarter thin plate,
//     linear: elimination 7,840 equations, 11.4 M entries of L, 20 GFlop; augmented Lagrangian
//     8,405 equations, 6.1 M entries, 5.2 GFlop, the same deflection to 6 digits).
// Either way the factorisation is CHOLMOD's (or CG, spd_solver.hpp), never a saddle point.
#include <optional>
#include <string>
#include <vector>

#include "core/solve/assembly.hpp"
#include "core/solve/elimination.hpp"
#include "core/solve/spd_solver.hpp"

namespace shellsph::solve {

class ConstrainedSolve {
 public:
  enum class Mode { Elimination, AugmentedLagrangian };
  // Augmented Lagrangian row weights over the row's own stiffness. For the direct solver large
  // (the multiplier iteration converges in two or three solves with the one factor); for CG
  // small, since the weight enters K's condition number: on the 32 x 32 thin plate (1,024
  // particles, 620 rows) 1e4 left CG at a residual of 27 after 20,000 iterations, 10 needed 139
  // iterations over twelve warm-started multiplier solves (100: 385, 1: 420).
  double weight_factor = 1e4, iterative_weight_factor = 10;
  std::optional<Mode> force_mode;   // tests: this mode whatever the cost
  double available_fraction = 0.9;  // share of the available memory the factor may take
  ConstrainedSolve() = default;
  // Not copied or moved: the assembler refers to this object's element lists.
  ConstrainedSolve(const ConstrainedSolve&) = delete;
  ConstrainedSolve& operator=(const ConstrainedSolve&) = delete;

  // Layout and constraints of this step. Rebuilds the pattern only when they change shape.
  // Returns false with a message when the rows are contradictory.
  bool setup(const std::vector<int>& sp_offset, const std::vector<int>& sp_index,
             const std::vector<int>& first, const ConstraintRows& rows, std::string* message);
  // The particles' geometry, for the coarse level of the iterative solver's preconditioner
  // (coarse_space.hpp: patches of particles within coarse_radius x spacing); without it CG is
  // preconditioned by IC(0) alone. rotation_basis: the axes of each particle's rotation dofs.
  void set_geometry(std::vector<Vec3> position, std::vector<Vec3> normal,
                    std::vector<std::array<Vec3, 2>> rotation_basis);
  // Patch radius over the spacing. On the clamped thin plate d/a = 0.01 at 10,000 particles
  // (two threads): 1.5 (1,156 patches, 10,404 coarse unknowns) 61 CG iterations in all, 7.1 s,
  // a coarse factor of 49 MB; 2.0: 68, 6.9 s, 28 MB; 2.5 (416 patches, 3,744 unknowns): 80,
  // 5.7 s, 9 MB; 3.0: 84, 7.0 s; without the coarse level 511 iterations, 26 s. 0: no coarse level.
  double coarse_radius = 2.5;
  // Assembles and factorises. Returns false with a message (not SPD, or the factor would not
  // fit and `method` is Direct: the message gives the estimate and what to use instead).
  bool factorise(const LocalMatrix& local, LinearSolver method, double spacing,
                 std::string* message);
  // dq with K dq = r + C^T mu, C dq = g (right after factorise: it uses its local matrices).
  void solve(const std::vector<double>& r, const std::vector<double>& g, std::vector<double>& dq);

  Mode mode() const { return mode_; }
  const SpdSolver& spd() const { return spd_; }
  SpdSolver& spd() { return spd_; }
  const Elimination& elimination() const { return elim_; }
  const UpperCsc& matrix() const { return asm_->matrix(); }
  int equations() const { return asm_ ? asm_->matrix().n : 0; }
  int colours() const { return asm_ ? asm_->colours() : 0; }
  int multiplier_iterations() const { return al_iterations_; }
  int cg_iterations() const { return cg_iterations_; }  // CG: over the last solve's solves
  double constraint_error() const { return al_error_; }
  std::vector<std::string> notes;  // one-line description of the last factorisation

 private:
  void apply_c(const std::vector<double>& q, std::vector<double>& cq) const;
  void apply_ct(const std::vector<double>& v, std::vector<double>& ctv) const;
  Mode mode_ = Mode::AugmentedLagrangian;
  std::vector<Vec3> position_, normal_;
  std::vector<std::array<Vec3, 2>> rotation_basis_;
  ConstraintRows rows_;
  std::vector<int> first_, elem_offset_, elem_index_, row_particles_offset_, row_particles_;
  std::vector<double> weight_;
  Elimination elim_, identity_;
  std::unique_ptr<Assembler> asm_;
  int stress_points_ = 0;
  SpdSolver spd_;
  int al_iterations_ = 0, cg_iterations_ = 0;
  double al_error_ = 0;
  std::vector<double> rm_, xm_, mu_, cx_, ctv_, rhs_, p_;
  LocalMatrix local_;  // of the last factorisation (the particular part's K p)
};

}  // namespace shellsph::solve
