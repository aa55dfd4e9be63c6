#pragma once
// Symmetric positive definite sparse systems K x = b: the matrix is the upper triangle in
// compressed columns (sorted rows), the solvers are
//   - Direct: CHOLMOD's supernodal Cholesky L L^T with a METIS nested-dissection ordering. The
//     symbolic analysis predicts the factor's memory before anything numerical is allocated, so
//     a model too big for the machine is refused with the estimate instead of running out.
//   - Iterative: conjugate gradients preconditioned by an incomplete Cholesky factor (Eigen),
//     for models whose factor does not fit.
// Both are deterministic: the same bits for the same matrix and number of threads, and for any
// number of threads below `threaded_flops` (see there).
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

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

enum class LinearSolver { Automatic, Direct, Iterative };

struct FactorEstimate {
  double factor_bytes = 0;  // numerical factor and its integer structure
  double work_bytes = 0;    // workspace of the numerical factorisation
  double nnz = 0;           // entries of L
  double flops = 0;         // floating-point operations of the factorisation
};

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
  bool factorise(const UpperCsc& k, LinearSolver method);
  // x = K^-1 b with the last factorisation. Iterative: CG to `cg_tolerance` relative residual.
  void solve(const std::vector<double>& b, std::vector<double>& x);
  int failed_column() const { return failed_column_; }
  LinearSolver method() const { return method_; }
  int cg_iterations() const { return cg_iterations_; }
  double cg_error() const { return cg_error_; }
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
  double cg_tolerance = 1e-10;
  int cg_max_iterations = 20000;
  const FactorEstimate& estimate() const { return estimate_; }
  // Peak bytes CHOLMOD held (direct), or the preconditioner's bytes (iterative).
  double peak_bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  LinearSolver method_ = LinearSolver::Direct;
  FactorEstimate estimate_;
  int failed_column_ = -1, cg_iterations_ = 0, negative_pivots_ = 0;
  bool threaded_ = false;  // the last factorisation ran the BLAS on the OpenMP team
  double cg_error_ = 0;
};

}  // namespace shellsph::solve
