#include "core/solve/spd_solver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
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
  // Iterative
  Eigen::SparseMatrix<double> A;
  std::unique_ptr<Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Upper,
                                           Eigen::IncompleteCholesky<double, Eigen::Upper>>>
      cg;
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
  m.A = Eigen::Map<const Eigen::SparseMatrix<double>>(
      k.n, k.n, static_cast<int>(k.row.size()), k.colptr.data(), k.row.data(), k.value.data());
  m.cg = std::make_unique<std::remove_reference_t<decltype(*m.cg)>>();
  m.cg->setTolerance(cg_tolerance);
  m.cg->setMaxIterations(cg_max_iterations);
  m.cg->compute(m.A);
  if (m.cg->info() != Eigen::Success) {
    failed_column_ = 0;
    return false;
  }
  return true;
}

void SpdSolver::solve(const std::vector<double>& b, std::vector<double>& x) {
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
  const Eigen::Map<const Eigen::VectorXd> bv(b.data(), n);
  Eigen::VectorXd xv = m.cg->solve(bv);
  cg_iterations_ = static_cast<int>(m.cg->iterations());
  cg_error_ = m.cg->error();
  std::copy(xv.data(), xv.data() + n, x.begin());
}

double SpdSolver::peak_bytes() const {
  if (method_ == LinearSolver::Direct) return static_cast<double>(impl_->cm.memory_usage);
  return static_cast<double>(impl_->A.nonZeros()) * 12.0 * 2;
}

}  // namespace shellsph::solve
