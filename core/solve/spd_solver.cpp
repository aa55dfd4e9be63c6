#include "core/solve/spd_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <omp.h>
#include <sstream>
#include <stdexcept>
#include <suitesparse/cholmod.h>

namespace shellsph::solve {

double available_memory() {
  if (const char* env = std::getenv("SHELLSPH_MEMORY_LIMIT")) {
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end != env && v > 0) return v;
  }
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024.0;
  return 1e15;  // unknown: no limit
}

namespace {

// What identifies a pattern for reusing its symbolic analysis: size, entries and a 64-bit hash
// (FNV-1a) of the column pointers and rows, instead of a copy of them (4 bytes per entry).
struct Fingerprint {
  int n = -1;
  std::size_t nnz = 0;
  std::uint64_t hash = 0;
  bool operator==(const Fingerprint& o) const { return n == o.n && nnz == o.nnz && hash == o.hash; }
};

Fingerprint fingerprint(const UpperCsc& k) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const std::vector<int>& v) {
    for (int x : v) h = (h ^ static_cast<std::uint32_t>(x)) * 1099511628211ull;
  };
  mix(k.colptr), mix(k.row);
  return {k.n, k.row.size(), h};
}

// While it lives, the BLAS runs on one thread unless `threaded` (an OpenMP OpenBLAS takes its
// team size from omp_get_max_threads at every call; other BLAS builds ignore this).
class BlasTeam {
 public:
  explicit BlasTeam(bool threaded) : team_(omp_get_max_threads()), one_(!threaded && team_ > 1) {
    if (one_) omp_set_num_threads(1);
  }
  ~BlasTeam() {
    if (one_) omp_set_num_threads(team_);
  }
  BlasTeam(const BlasTeam&) = delete;
  BlasTeam& operator=(const BlasTeam&) = delete;

 private:
  int team_;
  bool one_;
};

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// y = A x, A symmetric given by its upper triangle (UpperCsc): each stored entry acts twice
// except the diagonal. One thread, in column order: the same bits for any team.
void symmetric_product(const UpperCsc& a, const double* x, double* y) {
  std::fill(y, y + a.n, 0.0);
  for (int j = 0; j < a.n; ++j) {
    const int end = a.colptr[j + 1] - 1;  // the diagonal
    const double xj = x[j];
    double yj = a.value[end] * xj;
    for (int p = a.colptr[j]; p < end; ++p) {
      const int i = a.row[p];
      y[i] += a.value[p] * xj;
      yj += a.value[p] * x[i];
    }
    y[j] += yj;
  }
}

// Incomplete Cholesky without fill of the scaled matrix S A S (S = diag(A)^-1/2, unit
// diagonal) plus shift x I: U^T U on A's upper pattern, U's values in u (rounded to single
// precision as they are computed, and used rounded: M = S^-1 U^T U S^-1 is then exactly SPD;
// only the preconditioner is single, the products with K and CG's vectors are double). Column j of
// U from U_ij = (a_ij - sum_{k<i} U_ki U_kj) / U_ii over the pattern (w holds column j as it is
// computed, zero elsewhere). Returns the first column whose pivot is not positive, or -1.
int incomplete_cholesky(const UpperCsc& a, const std::vector<double>& s, double shift,
                        std::vector<float>& u, std::vector<double>& w) {
  u.resize(a.value.size());
  w.assign(a.n, 0.0);
  for (int j = 0; j < a.n; ++j) {
    const int begin = a.colptr[j], end = a.colptr[j + 1] - 1;
    double d = a.value[end] * s[j] * s[j] + shift;
    for (int p = begin; p < end; ++p) {
      const int i = a.row[p];
      double v = a.value[p] * s[i] * s[j];
      const int ie = a.colptr[i + 1] - 1;
      for (int q = a.colptr[i]; q < ie; ++q) v -= u[q] * w[a.row[q]];
      v /= u[ie];
      u[p] = static_cast<float>(v), w[i] = u[p];
      d -= w[i] * w[i];
    }
    for (int p = begin; p < end; ++p) w[a.row[p]] = 0.0;
    if (!(d > 1e-12)) return j;  // also NaN
    u[end] = static_cast<float>(std::sqrt(d));
  }
  return -1;
}

}  // namespace

struct SpdSolver::Impl {
  cholmod_common cm;
  cholmod_factor* L = nullptr;
  Fingerprint pattern;  // of the last analysis
  // Indefinite matrices (allow_indefinite): simplicial L D L^T without pivoting, same ordering.
  cholmod_common cm_ldl;
  cholmod_factor* Ld = nullptr;
  Fingerprint ld_pattern;
  bool use_ldl = false;
  // Iterative: the matrix (the caller's), S = diag(K)^-1/2, U (IC(0) of S K S), CG's vectors
  const UpperCsc* K = nullptr;
  std::vector<double> scale, r, z, p, q;
  std::vector<float> u;  // in single precision: half the bytes to stream per iteration
  // z = M^-1 r with M = S^-1 U^T U S^-1: z = S U^-1 U^-T S r (z also holds y in between).
  void precondition(const double* rv, double* zv) {
    const UpperCsc& a = *K;
    const int n = a.n;
    for (int j = 0; j < n; ++j) {  // U^T y = S r, column j of U is row j of U^T
      double v = rv[j] * scale[j];
      const int end = a.colptr[j + 1] - 1;
      for (int k = a.colptr[j]; k < end; ++k) v -= u[k] * zv[a.row[k]];
      zv[j] = v / u[end];
    }
    for (int j = n - 1; j >= 0; --j) {  // U x = y, by columns from the last
      const int end = a.colptr[j + 1] - 1;
      const double xj = zv[j] / u[end];
      zv[j] = xj;
      for (int k = a.colptr[j]; k < end; ++k) zv[a.row[k]] -= u[k] * xj;
    }
    for (int j = 0; j < n; ++j) zv[j] *= scale[j];
  }
  Impl() {
    cholmod_start(&cm);
    cm.nmethods = 1;
    cm.method[0].ordering = CHOLMOD_METIS;  // nested dissection
    if (const char* o =
            std::getenv("SHELLSPH_CHOLMOD_ORDERING")) {  // experiments: amd, nesdis, best
      const std::string v = o;
      if (v == "amd") cm.method[0].ordering = CHOLMOD_AMD;
      if (v == "nesdis") cm.method[0].ordering = CHOLMOD_NESDIS;
      if (v == "best") cm.nmethods = 0;
    }
    cm.postorder = 1;
    cm.supernodal = CHOLMOD_SUPERNODAL;
    cm.final_asis = 1;
    cm.print = 0;
    cm.error_handler = nullptr;
    cm.quick_return_if_not_posdef = 1;
    cholmod_start(&cm_ldl);
    cm_ldl.nmethods = 1;
    cm_ldl.method[0].ordering = cm.method[0].ordering;
    cm_ldl.postorder = 1;
    cm_ldl.supernodal = CHOLMOD_SIMPLICIAL;
    cm_ldl.final_asis = 1;
    cm_ldl.print = 0;
    cm_ldl.error_handler = nullptr;
  }
  ~Impl() {
    if (L) cholmod_free_factor(&L, &cm);
    if (Ld) cholmod_free_factor(&Ld, &cm_ldl);
    cholmod_finish(&cm);
    cholmod_finish(&cm_ldl);
  }
  // L D L^T of an indefinite matrix; returns the number of negative pivots, or -1 (zero pivot).
  int factorise_ldl(const UpperCsc& k) {
    cholmod_sparse a = header(k);
    const Fingerprint fp = fingerprint(k);
    if (!Ld || !(ld_pattern == fp)) {
      if (Ld) cholmod_free_factor(&Ld, &cm_ldl);
      cholmod_sparse p = a;
      p.xtype = CHOLMOD_PATTERN, p.x = nullptr;
      Ld = cholmod_analyze(&p, &cm_ldl);
      if (!Ld)
        throw std::runtime_error("CHOLMOD symbolic analysis (LDL) failed (status " +
                                 std::to_string(cm_ldl.status) + ")");
      ld_pattern = fp;
    }
    cholmod_factorize(&a, Ld, &cm_ldl);
    if (cm_ldl.status != CHOLMOD_OK || Ld->minor < Ld->n || Ld->is_ll) return -1;
    const int* lp = static_cast<const int*>(Ld->p);
    const double* lx = static_cast<const double*>(Ld->x);
    int negative = 0;
    for (std::size_t j = 0; j < Ld->n; ++j) {
      const double d = lx[lp[j]];  // simplicial L D L^T: D(j) first in column j
      if (!(std::abs(d) > 0) || !std::isfinite(d)) return -1;
      negative += d < 0;
    }
    return negative;
  }
  // A CHOLMOD header over our arrays (no copy).
  cholmod_sparse header(const UpperCsc& k) const {
    cholmod_sparse a{};
    a.nrow = a.ncol = static_cast<std::size_t>(k.n);
    a.nzmax = k.row.size();
    a.p = const_cast<int*>(k.colptr.data());
    a.i = const_cast<int*>(k.row.data());
    a.x = k.value.empty() ? nullptr : const_cast<double*>(k.value.data());
    a.stype = 1;
    a.itype = CHOLMOD_INT;
    a.xtype = k.value.empty() ? CHOLMOD_PATTERN : CHOLMOD_REAL;
    a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = 1;
    return a;
  }
};

SpdSolver::SpdSolver() : impl_(std::make_unique<Impl>()) {}
SpdSolver::~SpdSolver() = default;

FactorEstimate SpdSolver::analyse(const UpperCsc& k) {
  Impl& m = *impl_;
  const Fingerprint fp = fingerprint(k);
  if (m.L && m.pattern == fp) return estimate_;
  if (m.L) cholmod_free_factor(&m.L, &m.cm);
  cholmod_sparse a = m.header(k);
  a.xtype = CHOLMOD_PATTERN, a.x = nullptr;
  m.L = cholmod_analyze(&a, &m.cm);
  if (!m.L)
    throw std::runtime_error("CHOLMOD symbolic analysis failed (status " +
                             std::to_string(m.cm.status) + ")");
  m.pattern = fp;
  const cholmod_factor* L = m.L;
  estimate_.nnz = m.cm.lnz;
  estimate_.flops = m.cm.fl;
  // Supernodal: xsize reals, ssize integers of row structure, a few n-sized integer arrays.
  estimate_.factor_bytes = static_cast<double>(L->xsize) * sizeof(double) +
                           static_cast<double>(L->ssize + 4 * L->nsuper + 4 * L->n) * sizeof(int);
  // Workspace of the numerical factorisation: the largest update matrix and integer work.
  estimate_.work_bytes =
      static_cast<double>(L->maxcsize) * sizeof(double) + 6.0 * L->n * sizeof(int);
  return estimate_;
}

bool SpdSolver::factorise(const UpperCsc& k, LinearSolver method) {
  Impl& m = *impl_;
  method_ = method == LinearSolver::Iterative ? LinearSolver::Iterative : LinearSolver::Direct;
  failed_column_ = -1, negative_pivots_ = 0, m.use_ldl = false;
  if (method_ == LinearSolver::Direct) {
    analyse(k);
    threaded_ = estimate_.flops >= threaded_flops;
    const BlasTeam team(threaded_);
    cholmod_sparse a = m.header(k);
    cholmod_factorize(&a, m.L, &m.cm);
    if (m.cm.status == CHOLMOD_NOT_POSDEF || m.L->minor < m.L->n) {
      failed_column_ = static_cast<int>(m.L->minor);
      if (!allow_indefinite) return false;
      const int neg = m.factorise_ldl(k);
      if (neg < 0) return false;
      negative_pivots_ = neg, m.use_ldl = true;
      return true;
    }
    if (m.cm.status != CHOLMOD_OK)
      throw std::runtime_error("CHOLMOD factorisation failed (status " +
                               std::to_string(m.cm.status) + ")");
    return true;
  }
  // Iterative: IC(0) of the scaled matrix, the shift raised from zero (1e-3, doubling, up to 1)
  // while a pivot breaks down; a matrix with a non-positive diagonal is not positive definite.
  m.K = &k;
  m.scale.resize(k.n);
  for (int j = 0; j < k.n; ++j) {
    const double d = k.value[k.colptr[j + 1] - 1];
    if (!(d > 0)) {
      failed_column_ = j;
      return false;
    }
    m.scale[j] = 1.0 / std::sqrt(d);
  }
  cg_shift_ = 0;
  for (;;) {
    const int bad = incomplete_cholesky(k, m.scale, cg_shift_, m.u, m.z);
    if (bad < 0) break;
    if (cg_shift_ >= 1.0) {
      failed_column_ = bad;
      return false;
    }
    cg_shift_ = cg_shift_ == 0 ? 1e-3 : 2 * cg_shift_;
  }
  return true;
}

double SpdSolver::iterative_bytes(const UpperCsc& k) {
  return static_cast<double>(k.value.size()) * sizeof(float) + 7.0 * k.n * sizeof(double);
}

void SpdSolver::solve(const std::vector<double>& b, std::vector<double>& x, bool warm_start,
                      double tolerance) {
  Impl& m = *impl_;
  const int n = static_cast<int>(b.size());
  x.resize(n);
  if (method_ == LinearSolver::Direct) {
    cholmod_dense B{};
    B.nrow = n, B.ncol = 1, B.nzmax = n, B.d = n;
    B.x = const_cast<double*>(b.data());
    B.xtype = CHOLMOD_REAL, B.dtype = CHOLMOD_DOUBLE;
    const BlasTeam team(threaded_ && !m.use_ldl);
    cholmod_dense* X = m.use_ldl ? cholmod_solve(CHOLMOD_A, m.Ld, &B, &m.cm_ldl)
                                 : cholmod_solve(CHOLMOD_A, m.L, &B, &m.cm);
    if (!X)
      throw std::runtime_error("CHOLMOD solve failed (status " + std::to_string(m.cm.status) + ")");
    const double* xv = static_cast<const double*>(X->x);
    std::copy(xv, xv + n, x.begin());
    cholmod_free_dense(&X, &m.cm);
    return;
  }
  // Preconditioned conjugate gradients, residual recomputed from x every 50 iterations (the
  // recurrence drifts from the true residual over thousands of steps).
  std::vector<double>& r = m.r;
  std::vector<double>&z = m.z, &p = m.p, &q = m.q;
  r.resize(n), z.resize(n), p.resize(n), q.resize(n);
  const double bnorm = std::sqrt(dot(b, b));
  cg_iterations_ = 0, cg_error_ = 0;
  if (!warm_start || static_cast<int>(x.size()) != n || !(bnorm > 0)) x.assign(n, 0.0);
  if (!(bnorm > 0)) return;
  for (double v : x)
    if (!std::isfinite(v)) {
      x.assign(n, 0.0);
      break;
    }
  auto residual = [&] {
    symmetric_product(*m.K, x.data(), q.data());
    double rr = 0;
    for (int i = 0; i < n; ++i) r[i] = b[i] - q[i], rr += r[i] * r[i];
    return std::sqrt(rr);
  };
  double rnorm = residual();
  m.precondition(r.data(), z.data());
  p = z;
  double rz = dot(r, z);
  const double tol = tolerance > 0 ? tolerance : cg_tolerance;
  cg_target_ = tol;
  while (rnorm > tol * bnorm && cg_iterations_ < cg_max_iterations) {
    symmetric_product(*m.K, p.data(), q.data());
    const double pq = dot(p, q);
    if (!(pq > 0)) break;  // not positive definite along p (or NaN): stop, reported by the error
    const double alpha = rz / pq;
    for (int i = 0; i < n; ++i) x[i] += alpha * p[i];
    ++cg_iterations_;
    if (cg_iterations_ % 50 == 0) {
      rnorm = residual();
    } else {
      double rr = 0;
      for (int i = 0; i < n; ++i) r[i] -= alpha * q[i], rr += r[i] * r[i];
      rnorm = std::sqrt(rr);
    }
    m.precondition(r.data(), z.data());
    const double rz_new = dot(r, z);
    const double beta = rz_new / rz;
    rz = rz_new;
    for (int i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
  }
  cg_error_ = rnorm / bnorm;
}

double SpdSolver::peak_bytes() const {
  if (method_ == LinearSolver::Direct) return static_cast<double>(impl_->cm.memory_usage);
  const Impl& m = *impl_;
  return static_cast<double>(m.u.capacity()) * sizeof(float) +
         static_cast<double>(m.scale.capacity() + m.r.capacity() + m.z.capacity() + m.p.capacity() +
                             m.q.capacity()) *
             sizeof(double);
}

}  // namespace shellsph::solve
