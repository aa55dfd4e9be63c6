#pragma once
// Assembly of the reduced stiffness T^T K T (upper triangle, compressed columns) from local
// matrices of the stress points, in parallel and deterministically.
//
// Each stress point s couples the degrees of freedom of its support particles; through the
// elimination (elimination.hpp) a slave is replaced by its masters, so s couples the particles
// of its extended set E_s. The pattern is by particle blocks. Stress points are coloured so
// that two of one colour share no particle: within a colour they write disjoint entries (no
// atomics), colours follow one another, so every entry sums its contributions in the same order
// for any number of threads.
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "core/solve/elimination.hpp"
#include "core/solve/spd_solver.hpp"

namespace shellsph::solve {

// The local matrix of stress point s on the full dofs of its support particles, in the order
// of `particles` (each particle's dofs consecutive, as in `first`). Symmetric: only its upper
// triangle is read (the stiffness's own leaves the lower one zero); mirror_upper completes it
// where the whole matrix is needed. Assembler::assemble takes a 0 x 0 matrix for a zero one
// (nothing to add).
using LocalMatrix = std::function<void(int s, Eigen::MatrixXd& k)>;

// k's lower triangle from its upper one.
void mirror_upper(Eigen::MatrixXd& k);

class Assembler {
 public:
  // support: particles of each stress point (CSR offsets and indices; the caller's, not copied:
  // they must outlive the assembler); first: full dofs.
  Assembler(const std::vector<int>& support_offset, const std::vector<int>& support_index,
            std::vector<int> first);
  // Pattern for an elimination (recomputed when the particle-level pattern changes).
  void set_elimination(const Elimination& e);
  // K (pattern from set_elimination, values from the local matrices).
  const UpperCsc& assemble(const LocalMatrix& local);
  // Adds the local matrices of elements first .. last - 1 to the matrix of the last assemble,
  // one after the other in element order; for elements whose support holds no slave (throws
  // std::logic_error otherwise).
  void add(int first, int last, const LocalMatrix& local);
  int colours() const { return static_cast<int>(colour_offset_.size()) - 1; }
  const UpperCsc& matrix() const { return k_; }
  // Release the matrix's memory (after the factorisation, which keeps its own copy).
  void release() { k_ = UpperCsc{}; }
  // Let go of the matrix's rows (CG keeps them by runs, spd_solver.cpp: 37 MB at 10,000
  // particles) and make them again (a direct factorisation reads them); the values and column
  // pointers stay, and assemble and add need neither.
  void release_rows();
  void restore_rows();
  // Bytes of the assembler's own index arrays (pattern by blocks, extended sets, colouring),
  // without the matrix (UpperCsc::bytes).
  std::size_t pattern_bytes() const;

 private:
  struct Block {
    int offset, n, a, start;  // local rows, particle, start of its rows in a column of K
  };
  void add_plain(int s, const Eigen::MatrixXd& kf, std::vector<Block>& blk);
  void fill_rows();
  const std::vector<int>&so_, &si_;
  std::vector<int> first_;
  const Elimination* e_ = nullptr;
  std::vector<int> ext_offset_, ext_;          // E_s per stress point (sorted particles)
  std::vector<char> has_slave_;                // stress point's support holds a slave
  std::vector<int> block_offset_, block_row_;  // per particle b: particles a <= b coupled to b
  std::vector<int> block_start_;               // position of block a within b's columns
  std::vector<int> colour_offset_, colour_sp_;
  std::vector<int> red_particle_;  // particle of each reduced dof
  UpperCsc k_;
};

}  // namespace shellsph::solve
