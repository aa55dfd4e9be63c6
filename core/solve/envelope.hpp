#pragma once
// Envelope (profile) Cholesky for small symmetric positive definite systems: the equations
// renumbered by reverse Cuthill-McKee so that every row's nonzeros lie close to the diagonal,
// then a blocked right-looking L L^T that touches only the envelope (a row's entries from its
// first nonzero to the diagonal; Cholesky's fill stays inside it), on a band of columns that
// holds every block the factorisation works on (envelope_kernel.hpp): the roof's 700 equations
// in 1.9 MB instead of the 3.9 MB of an n x n array, memory each run must clear. For a
// few thousand equations this needs no sparse library: the ordering is a breadth-first search,
// the arithmetic Eigen's blocked triangular solve and rank update. On the Scordelis-Lo roof at
// spacing 0.6 m (700 equations) the envelope holds 139,675 entries against 145,500 in CHOLMOD's
// METIS-ordered supernodal factor and 245,350 in the dense one.
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "core/solve/spd_solver.hpp"

namespace shellsph::solve {

class EnvelopeCholesky {
 public:
  // The ordering and the envelope of k's pattern (kept while the pattern is the same).
  void analyse(const UpperCsc& k);
  // Entries of L and floating-point operations of the factorisation (after analyse).
  double entries() const { return entries_; }
  double flops() const { return flops_; }
  double bytes() const { return 8.0 * band_size(); }
  // L L^T = P K P^T; false when K is not positive definite, `failed` then being the first
  // equation (in K's numbering) whose pivot is not positive.
  bool factorise(const UpperCsc& k, int& failed);
  // x = K^-1 b with the last factorisation.
  void solve(const double* b, double* x) const;
  // P K P^T in full (lower triangle), for a factorisation with pivoting when K is indefinite.
  void permuted_matrix(const UpperCsc& k, Eigen::MatrixXd& m) const;
  const std::vector<int>& order() const { return order_; }   // position -> equation
  const std::vector<int>& position() const { return pos_; }  // equation -> position
  const std::vector<int>& last() const { return last_; }     // see envelope_factor_blocks
  int band() const { return ld_; }  // the leading dimension of the factor's columns

 private:
  int n_ = -1;
  PatternFingerprint pattern_;  // of the last analysis
  std::vector<int> order_, pos_;
  std::vector<int> last_;  // last_[j]: the last row (permuted) with an entry in columns <= j
  int ld_ = 0;             // L(i, j) at l_[i + j * ld_]
  double entries_ = 0, flops_ = 0;
  std::size_t band_size() const {
    return static_cast<std::size_t>(n_ > 0 ? n_ : 0) * (static_cast<std::size_t>(ld_) + 1);
  }
  std::vector<double> l_;
  mutable Eigen::VectorXd y_;
};

// Reverse Cuthill-McKee order of the graph of k's pattern (order[position] = equation), every
// connected part from a pseudo-peripheral start (George and Liu), neighbours by degree.
std::vector<int> reverse_cuthill_mckee(const UpperCsc& k);

}  // namespace shellsph::solve
