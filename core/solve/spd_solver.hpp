#pragma once
// Symmetric positive definite sparse systems K x = b: the matrix is the upper triangle in
// compressed columns (sorted rows), the solvers are
//   - Direct: CHOLMOD's supernodal Cholesky L L^T with a METIS nested-dissection ordering. The
//     symbolic analysis predicts the factor's memory before anything numerical is allocated, so
//     a model too big for the machine is refused with the estimate instead of running out.
//     Systems of at most envelope_size equations are factorised in their envelope instead
//     (envelope.hpp: reverse Cuthill-McKee, a blocked Cholesky on an n x n array): there
//     CHOLMOD's loading (a module of its own, cholmod_module.hpp), its ordering and its first
//     call cost more than the whole factorisation.
//   - Iterative: conjugate gradients with a two-level preconditioner, for models whose factor
//     does not fit: an incomplete Cholesky factor without fill (IC(0) of the Jacobi-scaled
//     matrix on K's own pattern, in single precision, a diagonal shift where a pivot breaks
//     down) plus a coarse correction P (P^T K P)^-1 P^T on patches of particles
//     (coarse_space.hpp). It needs K's values once more in single precision and eight vectors
//     (iterative_bytes), and the coarse factor (a few MB), against the factor's several times K.
// Both are deterministic: the same bits for the same matrix and number of threads, and for any
// number of threads below `threaded_flops` (see there); CG's work is split in two fixed halves
// (spd_solver.cpp, Halves), the same bits for any team.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/solve/coarse_space.hpp"
#include "core/solve/linear_solver.hpp"

namespace shellsph::solve {

// Upper triangle of a symmetric matrix, compressed sparse columns, rows sorted in each column,
// the diagonal last in its column.
struct UpperCsc {
  int n = 0;
  std::vector<int> colptr;  // n + 1
  std::vector<int> row;     // colptr[n]
  std::vector<double> value;
  std::size_t bytes() const {
    return colptr.capacity() * sizeof(int) + row.capacity() * sizeof(int) +
           value.capacity() * sizeof(double);
  }
};

// What identifies a pattern for reusing an analysis of it (CHOLMOD's symbolic one, the
// envelope's ordering): size, entries and a 64-bit hash (FNV-1a) of the column pointers and
// rows, instead of a copy of them (4 bytes per entry).
struct PatternFingerprint {
  int n = -1;
  std::size_t nnz = 0;
  std::uint64_t hash = 0;
  bool operator==(const PatternFingerprint& o) const {
    return n == o.n && nnz == o.nnz && hash == o.hash;
  }
};
PatternFingerprint pattern_fingerprint(const UpperCsc& k);

struct FactorEstimate {
  double factor_bytes = 0;  // numerical factor and its integer structure
  double work_bytes = 0;    // workspace of the numerical factorisation
  double nnz = 0;           // entries of L
  double flops = 0;         // floating-point operations of the factorisation
};

// The default of SpdSolver::envelope_size: 2,000 equations, or SHELLSPH_ENVELOPE_EQUATIONS (for
// tests and measurements; 0: every direct factorisation by CHOLMOD).
int default_envelope_size();

// Memory this process may still use (bytes): MemAvailable of /proc/meminfo, or
// SHELLSPH_MEMORY_LIMIT (bytes, for tests and for sharing a machine) when it is set.
double available_memory();

class SpdSolver {
 public:
  SpdSolver();
  ~SpdSolver();
  SpdSolver(const SpdSolver&) = delete;
  SpdSolver& operator=(const SpdSolver&) = delete;

  // Symbolic analysis of the pattern (values not read). Reuses the previous analysis when the
  // pattern is the same. Direct only.
  FactorEstimate analyse(const UpperCsc& k);
  // Numerical factorisation (direct) or preconditioner set-up (iterative). Returns false when
  // the matrix is not positive definite; `failed_column` is then the first bad column.
  // Iterative keeps a pointer to `k` for its products: k must stay unchanged while it solves.
  bool factorise(const UpperCsc& k, LinearSolver method);
  // x = K^-1 b with the last factorisation. Iterative: CG to the relative residual `tolerance`
  // (0: cg_tolerance), from zero, or with `warm_start` from x as given (the multiplier
  // iteration's right-hand sides differ little from one solve to the next); cg_converged()
  // tells whether it got there. Direct ignores both.
  void solve(const std::vector<double>& b, std::vector<double>& x, bool warm_start = false,
             double tolerance = 0);
  // Bytes the iterative solver allocates for k beyond k itself (the preconditioner's values
  // and the vectors of CG), known before it is set up; the coarse level's come on top, within
  // `coarse_budget`.
  static double iterative_bytes(const UpperCsc& k);
  // Iterative: the coarse level of the preconditioner (coarse_space.hpp), for the next
  // factorise; empty: IC(0) alone. Its factor is used only when its estimate fits in
  // `coarse_budget` bytes (else IC(0) alone, said by coarse_note()).
  void set_coarse_space(CoarseSpace c);
  // Iterative: takes k's pattern now (by runs of consecutive rows, spd_solver.cpp), so that the
  // caller may let go of k's rows before factorise, which then reads the runs (a matrix of
  // the same size and entries).
  void keep_pattern(const UpperCsc& k);
  double coarse_budget = 1e15;
  int coarse_size() const;  // unknowns of the coarse level in use (0: none)
  const std::string& coarse_note() const { return coarse_note_; }
  int failed_column() const { return failed_column_; }
  LinearSolver method() const { return method_; }
  int cg_iterations() const { return cg_iterations_; }
  double cg_error() const { return cg_error_; }
  bool cg_converged() const { return cg_error_ <= cg_target_; }
  double cg_shift() const { return cg_shift_; }  // the preconditioner's diagonal shift
  // Direct: a matrix that is not positive definite is factorised L D L^T (simplicial, no
  // pivoting, same ordering) instead of refused; negative_pivots() then counts the negative
  // entries of D (Sylvester: the number of negative eigenvalues). For path following through
  // limit points (arc length) and stability checks.
  bool allow_indefinite = false;
  int negative_pivots() const { return negative_pivots_; }
  // Factorisations of at least this many floating-point operations (the symbolic analysis's
  // count) run the BLAS under CHOLMOD on the OpenMP team (OpenBLAS built for OpenMP follows
  // omp_get_max_threads at each call; Debian libopenblas0-openmp); smaller ones, and the solves
  // with them, on one thread. A team sums some products in another order than one thread, so a
  // threaded factor agrees with one thread's to round-off, not to the bit; below about a GFlop
  // (about 40 ms of one core here) a second thread would save too little to give that up.
  double threaded_flops = 1e9;
  // Direct systems of at most this many equations are factorised in their envelope (one
  // thread; n^2 reals, 32 MB at 2,000); larger ones by CHOLMOD.
  int envelope_size = default_envelope_size();
  bool envelope(int n) const { return n <= envelope_size; }
  // "envelope Cholesky (reverse Cuthill-McKee)" or "CHOLMOD supernodal Cholesky (METIS)": the
  // last direct factorisation.
  std::string direct_name() const;
  // The last factorisation's solver: "envelope", "cholmod" or "cg".
  const char* kind() const;
  double cg_tolerance = 1e-10;
  int cg_max_iterations = 20000;
  const FactorEstimate& estimate() const { return estimate_; }
  // Peak bytes CHOLMOD held or the envelope's array (direct), or the preconditioner's bytes
  // (iterative).
  double peak_bytes() const;

 private:
  struct Impl;
  void factorise_coarse(const UpperCsc& k);
  bool factorise_envelope(const UpperCsc& k);
  std::unique_ptr<Impl> impl_;
  LinearSolver method_ = LinearSolver::Direct;
  FactorEstimate estimate_;
  int failed_column_ = -1, cg_iterations_ = 0, negative_pivots_ = 0;
  bool threaded_ = false;  // the last factorisation ran the BLAS on the OpenMP team
  double cg_error_ = 0, cg_shift_ = 0, cg_target_ = 0;
  std::string coarse_note_;
};

}  // namespace shellsph::solve
