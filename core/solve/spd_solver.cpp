#include "core/solve/spd_solver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <dlfcn.h>
#include <fstream>
#include <omp.h>
#include <sstream>
#include <stdexcept>

#include "core/io/module_loader.hpp"
#include "core/model/value_range.hpp"
#include "core/solve/cholmod_module.hpp"
#include "core/solve/envelope.hpp"

namespace shellsph::solve {

PatternFingerprint pattern_fingerprint(const UpperCsc& k) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const std::vector<int>& v) {
    for (int x : v) h = (h ^ static_cast<std::uint32_t>(x)) * 1099511628211ull;
  };
  mix(k.colptr), mix(k.row);
  return {k.n, k.row.size(), h};
}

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

int default_envelope_size() {
  if (const char* env = std::getenv("SHELLSPH_ENVELOPE_EQUATIONS")) {
    char* end = nullptr;
    const long v = std::strtol(env, &end, 10);
    if (end != env && v >= 0) return static_cast<int>(v);
  }
  return 2000;
}

namespace {
// The CHOLMOD module (cholmod_module.hpp), loaded once per process on first use and never
// unloaded; `why` says why when it could not be.
struct ModuleLoad {
  const CholmodApi* api = nullptr;
  std::string why;
};
const ModuleLoad& cholmod_load() {
  static const ModuleLoad load = [] {
#ifdef SHELLSPH_CHOLMOD_MODULE_DIR
    const char* build_dir = SHELLSPH_CHOLMOD_MODULE_DIR;
#else
    const char* build_dir = nullptr;
#endif
    ModuleLoad l;
    l.api = io::open_module_api<CholmodApi>(
        SHELLSPH_CHOLMOD_MODULE_FILE, build_dir, RTLD_LAZY | RTLD_LOCAL,
        SHELLSPH_CHOLMOD_MODULE_ENTRY, "CHOLMOD module",
        [](const CholmodApi& a) { return a.version == kCholmodModuleVersion; }, l.why);
    return l;
  }();
  return load;
}
}  // namespace

const CholmodApi& cholmod_module() {
  const ModuleLoad& l = cholmod_load();
  if (!l.api)
    throw std::runtime_error("the sparse direct solver (CHOLMOD) could not be loaded (" + l.why +
                             "): use analysis.linear_solver = iterative");
  return *l.api;
}

namespace {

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

// K's rows for CG by runs of consecutive rows, instead of one index per entry: column j's
// entries are, in order, the runs of its group (run t: rows run_row[t] .. + run_len[t] - 1)
// and then the diagonal run, rows diag_row[g] .. j. A group is a range of consecutive columns
// with the same runs whose diagonal runs start at the same row: the assembler's particle blocks
// (every row of each coupled particle; the diagonal block's upper part) give one group per
// particle and one run per coupled particle (10,000-particle thin plate: 2 MB against the 37 MB
// of K's rows, which CG then lets go). The products run along the runs: contiguous in both the
// values and the vector.
struct Runs {
  int n = 0;
  std::size_t entries = 0;
  std::vector<int> group_of;             // per column
  std::vector<int> group_run, diag_row;  // per group: first run (size groups + 1), diagonal run
  std::vector<int> run_row, run_len;     // per run
  std::size_t bytes() const {
    return (group_of.capacity() + group_run.capacity() + diag_row.capacity() + run_row.capacity() +
            run_len.capacity()) *
           sizeof(int);
  }
  // f(first entry, first row, length) for each run of column j but the diagonal entry, in
  // order; returns the position of the diagonal entry.
  template <typename F>
  int each(const std::vector<int>& colptr, int j, const F& f) const {
    const int g = group_of[j];
    int p = colptr[j];
    for (int t = group_run[g]; t < group_run[g + 1]; ++t)
      f(p, run_row[t], run_len[t]), p += run_len[t];
    if (j > diag_row[g]) f(p, diag_row[g], j - diag_row[g]), p += j - diag_row[g];
    return p;
  }
  // The same runs from the last to the first.
  template <typename F>
  int each_backward(const std::vector<int>& colptr, int j, const F& f) const {
    const int g = group_of[j];
    int p = colptr[j + 1] - 1;  // the diagonal
    if (j > diag_row[g]) f(p - (j - diag_row[g]), diag_row[g], j - diag_row[g]);
    p -= j - diag_row[g];
    for (int t = group_run[g + 1] - 1; t >= group_run[g]; --t)
      p -= run_len[t], f(p, run_row[t], run_len[t]);
    return colptr[j + 1] - 1;
  }
};

Runs runs_of(const UpperCsc& a) {
  Runs r;
  r.n = a.n, r.entries = a.row.size();
  r.group_of.resize(a.n);
  r.group_run.assign(1, 0);
  std::vector<int> row, len;  // runs of the column before, its diagonal run's start last
  std::vector<int> crow, clen;
  for (int j = 0; j < a.n; ++j) {
    crow.clear(), clen.clear();
    for (int p = a.colptr[j]; p < a.colptr[j + 1]; ++p) {
      const int i = a.row[p];
      if (!crow.empty() && crow.back() + clen.back() == i)
        ++clen.back();
      else
        crow.push_back(i), clen.push_back(1);
    }
    // Column j continues the group of j - 1 when its runs are the same but the last, which is
    // the last of j - 1's extended by one row (to j).
    const bool same = j > 0 && crow.size() == row.size() && !crow.empty() &&
                      std::equal(crow.begin(), crow.end() - 1, row.begin()) &&
                      std::equal(clen.begin(), clen.end() - 1, len.begin()) &&
                      crow.back() == row.back() && clen.back() == len.back() + 1;
    if (!same) {
      if (j > 0) r.group_run.push_back(static_cast<int>(r.run_row.size()));
      r.run_row.insert(r.run_row.end(), crow.begin(), crow.end() - 1);
      r.run_len.insert(r.run_len.end(), clen.begin(), clen.end() - 1);
      r.diag_row.push_back(crow.back());
    }
    r.group_of[j] = static_cast<int>(r.diag_row.size()) - 1;
    std::swap(row, crow), std::swap(len, clen);
  }
  r.group_run.push_back(static_cast<int>(r.run_row.size()));
  return r;
}

// sum of c[t] * x[t], t < n, in four partial sums (t mod 4) added at the end: four independent
// chains of additions instead of one, the same order on every run (the products below are
// latency-bound on one running sum otherwise).
template <typename T>
double run_dot(const T* c, const double* x, int n) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  int t = 0;
  for (; t + 3 < n; t += 4) {
    s0 += c[t] * x[t];
    s1 += c[t + 1] * x[t + 1];
    s2 += c[t + 2] * x[t + 2];
    s3 += c[t + 3] * x[t + 3];
  }
  for (; t < n; ++t) s0 += c[t] * x[t];
  return (s0 + s1) + (s2 + s3);
}

// The product's columns in two fixed halves, [0, s) and [s, n) with s = n / 2, on two threads
// when the team has them. The split depends on n alone: the same bits for any team, one thread
// doing both halves one after the other. `lowest`: the smallest row of the columns >= s.
struct Halves {
  int s = 0, lowest = 0;
  int first(int part) const { return part == 0 ? 0 : s; }
  int last(int part, int n) const { return part == 0 ? s : n; }
};

Halves split_halves(const UpperCsc& a, const Runs& r) {
  Halves h;
  h.s = a.n / 2, h.lowest = h.s;
  for (int j = h.s; j < a.n; ++j)
    r.each(a.colptr, j, [&](int, int row, int) { h.lowest = std::min(h.lowest, row); });
  return h;
}

template <typename F>
void on_halves(const F& f) {
  const int team = std::min(2, omp_get_max_threads());
#pragma omp parallel for num_threads(team) schedule(static, 1)
  for (int part = 0; part < 2; ++part) f(part);
}

// y = A x, A symmetric given by its upper triangle (UpperCsc): each stored entry acts twice
// except the diagonal. The halves' columns: the first writes rows < s of y, the second its own
// buffer y1 (rows from `lowest`), added after in a fixed order.
void symmetric_product(const UpperCsc& a, const Runs& r, const Halves& h, const double* x,
                       double* y, std::vector<double>& y1) {
  y1.resize(a.n);
  const double* v = a.value.data();
  on_halves([&](int part) {
    double* out = part == 0 ? y : y1.data();
    std::fill(out + (part == 0 ? 0 : h.lowest), out + h.last(part, a.n), 0.0);
    for (int j = h.first(part); j < h.last(part, a.n); ++j) {
      const double xj = x[j];
      double s = 0;
      const int d = r.each(a.colptr, j, [&](int p, int row, int len) {
        double* __restrict o = out + row;
        const double* __restrict c = v + p;
        for (int t = 0; t < len; ++t) o[t] += c[t] * xj;
        s += run_dot(c, x + row, len);
      });
      out[j] += v[d] * xj + s;
    }
  });
  for (int i = h.lowest; i < h.s; ++i) y[i] += y1[i];
  std::copy(y1.begin() + h.s, y1.end(), y + h.s);
}

// Incomplete Cholesky without fill of the scaled matrix S A S (S = diag(A)^-1/2, unit
// diagonal) plus shift x I: U^T U on A's upper pattern, U's values in u (rounded to single
// precision as they are computed, and used rounded: M = S^-1 U^T U S^-1 is then exactly SPD;
// only the preconditioner is single, the products with K and CG's vectors are double). Column j of
// U from U_ij = (a_ij - sum_{k<i} U_ki U_kj) / U_ii over the pattern (w holds column j as it is
// computed, zero elsewhere). Returns the first column whose pivot is not positive, or -1.
// (Split in two halves like the product, as a block Jacobi of the two diagonal blocks, the
// factorisation and the triangular solves ran on two threads but CG took three times the
// iterations: 240 against 80 on the 10,000-particle thin plate, the cut across the plate
// being left to the coarse level, which does not see such local errors.)
int incomplete_cholesky(const UpperCsc& a, const Runs& r, const std::vector<double>& s,
                        double shift, std::vector<float>& u, std::vector<double>& w) {
  u.resize(a.value.size());
  w.assign(a.n, 0.0);
  for (int j = 0; j < a.n; ++j) {
    double d = 0;
    const int dj = r.each(a.colptr, j, [&](int p0, int row0, int len) {
      for (int t = 0; t < len; ++t) {
        const int p = p0 + t, i = row0 + t;
        double v = a.value[p] * s[i] * s[j];
        double sum = 0;
        const int di = r.each(a.colptr, i, [&](int q, int row, int n) {
          sum += run_dot(u.data() + q, w.data() + row, n);
        });
        v = (v - sum) / u[di];
        u[p] = static_cast<float>(v), w[i] = u[p];
        d += w[i] * w[i];
      }
    });
    r.each(a.colptr, j,
           [&](int, int row, int len) { std::fill(w.data() + row, w.data() + row + len, 0.0); });
    d = a.value[dj] * s[j] * s[j] + shift - d;
    if (!(d > 1e-12)) return j;  // also NaN
    u[dj] = static_cast<float>(std::sqrt(d));
  }
  return -1;
}

// The coarse matrix P^T K P (upper triangle) for the prolongation of `c` (rows by dof, one
// aggregate's run of coarse unknowns each): dense blocks per pair of coupled aggregates
// G <= H, filled column by column of K. K's column j (aggregate H, row p_j of P) adds, for each
// aggregate G among its rows i != j, t_G = sum_i k_ij P_i: t_G p_j^T to block (G, H) when G <= H
// and p_j t_G^T to block (H, G) when H <= G (the mirror of the entry (j, i) K does not store),
// and k_jj p_j p_j^T to block (H, H).
UpperCsc coarse_matrix(const UpperCsc& k, const Runs& runs, const CoarseSpace& c) {
  const int na = c.aggregates();
  const std::vector<int>& agg = c.aggregate;
  auto width = [&](int g) { return c.coarse_first[g + 1] - c.coarse_first[g]; };
  // Pattern: for each aggregate H, the aggregates G <= H coupled to it.
  std::vector<std::vector<int>> coupled(na);
  std::vector<int> mark(na, -1);
  std::vector<int> touched;
  for (int j = 0; j < k.n; ++j) {  // each aggregate once per column (mark: last column seen)
    const int h = agg[j];
    if (h < 0) continue;
    auto add = [&](int i) {
      const int g = agg[i];
      if (g < 0 || mark[g] == j) return;
      mark[g] = j;
      coupled[std::max(g, h)].push_back(std::min(g, h));
    };
    runs.each(k.colptr, j, [&](int, int row, int len) {
      for (int t = 0; t < len; ++t) add(row + t);
    });
    add(j);
  }
  std::fill(mark.begin(), mark.end(), -1);
  std::vector<std::size_t> block_start;  // per (H, position in coupled[H])
  std::vector<int> list_start(na + 1, 0);
  std::size_t values = 0;
  for (int h = 0; h < na; ++h) {
    std::vector<int>& v = coupled[h];
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    list_start[h + 1] = list_start[h] + static_cast<int>(v.size());
    for (int g : v)
      block_start.push_back(values), values += static_cast<std::size_t>(width(g) * width(h));
  }
  std::vector<double> block(values, 0.0);  // block (G, H): width(G) x width(H), column-major
  auto at = [&](int g, int h) {
    const std::vector<int>& v = coupled[h];
    const int pos = static_cast<int>(std::lower_bound(v.begin(), v.end(), g) - v.begin());
    return block.data() + block_start[list_start[h] + pos];
  };
  std::vector<double> t(c.size(), 0.0);
  for (int j = 0; j < k.n; ++j) {
    const int h = agg[j];
    if (h < 0) continue;
    const double* pj = c.value.data() + c.row_offset[j];
    const int mh = width(h);
    touched.clear();
    const int diag = runs.each(k.colptr, j, [&](int p0, int row, int len) {
      for (int e = 0; e < len; ++e) {
        const int i = row + e, g = agg[i];
        if (g < 0) continue;
        if (mark[g] != j) mark[g] = j, touched.push_back(g);
        const double* pi = c.value.data() + c.row_offset[i];
        double* tg = t.data() + c.coarse_first[g];
        for (int a = 0; a < width(g); ++a) tg[a] += k.value[p0 + e] * pi[a];
      }
    });
    for (int g : touched) {
      double* tg = t.data() + c.coarse_first[g];
      const int mg = width(g);
      if (g <= h) {
        double* b = at(g, h);
        for (int bcol = 0; bcol < mh; ++bcol)
          for (int a = 0; a < mg; ++a) b[a + bcol * mg] += tg[a] * pj[bcol];
      }
      if (h <= g) {
        double* b = at(h, g);
        for (int bcol = 0; bcol < mg; ++bcol)
          for (int a = 0; a < mh; ++a) b[a + bcol * mh] += pj[a] * tg[bcol];
      }
      std::fill(tg, tg + mg, 0.0);
    }
    double* b = at(h, h);
    for (int bcol = 0; bcol < mh; ++bcol)
      for (int a = 0; a < mh; ++a) b[a + bcol * mh] += k.value[diag] * pj[a] * pj[bcol];
  }
  UpperCsc a;
  a.n = c.size();
  a.colptr.assign(1, 0);
  for (int h = 0; h < na; ++h) {
    const int mh = width(h);
    for (int bcol = 0; bcol < mh; ++bcol) {
      for (int q = list_start[h]; q < list_start[h + 1]; ++q) {
        const int g = coupled[h][q - list_start[h]], mg = width(g);
        const double* b = block.data() + block_start[q];
        const int rows = g == h ? bcol + 1 : mg;
        for (int r = 0; r < rows; ++r)
          a.row.push_back(c.coarse_first[g] + r), a.value.push_back(b[r + bcol * mg]);
      }
      a.colptr.push_back(static_cast<int>(a.row.size()));
    }
  }
  return a;
}

}  // namespace

struct SpdSolver::Impl {
  // Envelope path (n <= envelope_size, envelope.hpp), or, for an indefinite matrix that is
  // allowed, Eigen's dense L D L^T with symmetric pivoting of the same renumbered matrix.
  EnvelopeCholesky envelope;
  Eigen::LDLT<Eigen::MatrixXd> dense_ldl;
  bool use_envelope = false;
  // CHOLMOD, started on first use (start()): the module is loaded then.
  bool started = false;
  cholmod_common cm;
  cholmod_factor* L = nullptr;
  PatternFingerprint pattern;  // of the last analysis
  // Indefinite matrices (allow_indefinite): simplicial L D L^T without pivoting, same ordering.
  cholmod_common cm_ldl;
  cholmod_factor* Ld = nullptr;
  PatternFingerprint ld_pattern;
  bool use_ldl = false;
  // Iterative: the matrix (the caller's), S = diag(K)^-1/2, U (IC(0) of S K S), CG's vectors
  const UpperCsc* K = nullptr;
  std::vector<double> scale, r, z, p, q, q1;  // q1: the second half's product rows
  Runs runs;  // K's rows by runs (CG: K's own rows may be let go after factorise)
  Halves halves;
  std::vector<float> u;  // in single precision: half the bytes to stream per iteration
  // The coarse level: prolongation P, Cholesky factor of P^T K P, and its vectors.
  CoarseSpace coarse;
  cholmod_factor* Lc = nullptr;
  double coarse_bytes = 0;
  std::vector<double> rc;
  // z += P (P^T K P)^-1 P^T r
  void coarse_correction(const double* rv, double* zv) {
    if (!Lc) return;
    const CoarseSpace& c = coarse;
    rc.assign(c.size(), 0.0);
    const int n = static_cast<int>(c.aggregate.size());
    for (int d = 0; d < n; ++d) {
      if (c.aggregate[d] < 0) continue;
      double* out = rc.data() + c.coarse_first[c.aggregate[d]];
      for (int q = c.row_offset[d]; q < c.row_offset[d + 1]; ++q)
        out[q - c.row_offset[d]] += c.value[q] * rv[d];
    }
    cholmod_dense B{};
    B.nrow = rc.size(), B.ncol = 1, B.nzmax = rc.size(), B.d = rc.size();
    B.x = rc.data();
    B.xtype = CHOLMOD_REAL, B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* X = nullptr;
    {
      const BlasTeam team(false);  // one thread: the same bits for any team
      X = cholmod_module().solve(CHOLMOD_A, Lc, &B, &cm);
    }
    if (!X)
      throw std::runtime_error("CHOLMOD coarse solve failed (status " + std::to_string(cm.status) +
                               ")");
    const double* xc = static_cast<const double*>(X->x);
    for (int d = 0; d < n; ++d) {
      if (c.aggregate[d] < 0) continue;
      const double* in = xc + c.coarse_first[c.aggregate[d]];
      double v = 0;
      for (int q = c.row_offset[d]; q < c.row_offset[d + 1]; ++q)
        v += c.value[q] * in[q - c.row_offset[d]];
      zv[d] += v;
    }
    cholmod_module().free_dense(&X, &cm);
  }
  // z = M^-1 r with M^-1 = S U^-1 U^-T S + P (P^T K P)^-1 P^T: the triangular solves (z
  // holds y in between), then the coarse correction.
  void precondition(const double* rv, double* zv) {
    const UpperCsc& a = *K;
    const int n = a.n;
    const float* uv = u.data();
    for (int j = 0; j < n; ++j) {  // U^T y = S r, column j of U is row j of U^T
      double sum = 0;
      const int d = runs.each(
          a.colptr, j, [&](int p, int row, int len) { sum += run_dot(uv + p, zv + row, len); });
      zv[j] = (rv[j] * scale[j] - sum) / uv[d];
    }
    // U x = y, by columns from the last, each column's runs and each run's entries from the
    // last too: U is then read in one descending stream, which the hardware prefetches
    // (ascending within a column, the stream jumps back at every column: twice the time here).
    // A column updates each row once, so the order within it changes no bit.
    for (int j = n - 1; j >= 0; --j) {
      const double xj = zv[j] / uv[a.colptr[j + 1] - 1];
      zv[j] = xj;
      runs.each_backward(a.colptr, j, [&](int p, int row, int len) {
        for (int t = len - 1; t >= 0; --t) zv[row + t] -= uv[p + t] * xj;
      });
    }
    for (int j = 0; j < n; ++j) zv[j] *= scale[j];
    coarse_correction(rv, zv);
  }
  void start() {
    if (started) return;
    const CholmodApi& c = cholmod_module();
    c.start(&cm);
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
    c.start(&cm_ldl);
    cm_ldl.nmethods = 1;
    cm_ldl.method[0].ordering = cm.method[0].ordering;
    cm_ldl.postorder = 1;
    cm_ldl.supernodal = CHOLMOD_SIMPLICIAL;
    cm_ldl.final_asis = 1;
    cm_ldl.print = 0;
    cm_ldl.error_handler = nullptr;
    started = true;
  }
  ~Impl() {
    if (!started) return;
    const CholmodApi& c = cholmod_module();
    if (L) c.free_factor(&L, &cm);
    if (Lc) c.free_factor(&Lc, &cm);
    if (Ld) c.free_factor(&Ld, &cm_ldl);
    c.finish(&cm);
    c.finish(&cm_ldl);
  }
  // L D L^T of an indefinite matrix; returns the number of negative pivots, or -1 (zero pivot).
  int factorise_ldl(const UpperCsc& k) {
    cholmod_sparse a = header(k);
    const PatternFingerprint fp = pattern_fingerprint(k);
    if (!Ld || !(ld_pattern == fp)) {
      if (Ld) cholmod_module().free_factor(&Ld, &cm_ldl);
      cholmod_sparse p = a;
      p.xtype = CHOLMOD_PATTERN, p.x = nullptr;
      Ld = cholmod_module().analyze(&p, &cm_ldl);
      if (!Ld)
        throw std::runtime_error("CHOLMOD symbolic analysis (LDL) failed (status " +
                                 std::to_string(cm_ldl.status) + ")");
      ld_pattern = fp;
    }
    cholmod_module().factorize(&a, Ld, &cm_ldl);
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
  if (envelope(k.n)) {  // the envelope factor: its entries and flops, on its band of columns
    m.envelope.analyse(k);
    estimate_.nnz = m.envelope.entries(), estimate_.flops = m.envelope.flops();
    estimate_.factor_bytes = m.envelope.bytes(), estimate_.work_bytes = 0;
    return estimate_;
  }
  const PatternFingerprint fp = pattern_fingerprint(k);
  if (m.L && m.pattern == fp) return estimate_;
  m.start();
  if (m.L) cholmod_module().free_factor(&m.L, &m.cm);
  cholmod_sparse a = m.header(k);
  a.xtype = CHOLMOD_PATTERN, a.x = nullptr;
  m.L = cholmod_module().analyze(&a, &m.cm);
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
  failed_column_ = -1, negative_pivots_ = 0, m.use_ldl = false, m.use_envelope = false;
  if (method_ == LinearSolver::Direct && envelope(k.n)) {
    analyse(k);
    threaded_ = false, m.use_envelope = true;
    return factorise_envelope(k);
  }
  if (method_ == LinearSolver::Direct) {
    analyse(k);
    threaded_ = estimate_.flops >= threaded_flops;
    const BlasTeam team(threaded_);
    cholmod_sparse a = m.header(k);
    cholmod_module().factorize(&a, m.L, &m.cm);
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
  // K's rows by runs: from K's rows, or, when the caller let them go (keep_pattern), the runs
  // kept (the same shape: size and entries).
  if (!k.row.empty())
    m.runs = runs_of(k);
  else if (m.runs.n != k.n || m.runs.entries != k.value.size())
    throw std::logic_error("SpdSolver: a matrix without rows and no runs of its pattern");
  m.halves = split_halves(k, m.runs);
  for (;;) {
    const int bad = incomplete_cholesky(k, m.runs, m.scale, cg_shift_, m.u, m.z);
    if (bad < 0) break;
    if (cg_shift_ >= 1.0) {
      failed_column_ = bad;
      return false;
    }
    cg_shift_ = cg_shift_ == 0 ? 1e-3 : 2 * cg_shift_;
  }
  factorise_coarse(k);
  return true;
}

// The envelope path (envelope.hpp) on one thread (the same bits for any team). A failed pivot
// names the first equation that is not positive definite; with allow_indefinite the renumbered
// matrix is then factorised L D L^T with symmetric pivoting instead (the negative entries of D
// count the negative eigenvalues, Sylvester).
bool SpdSolver::factorise_envelope(const UpperCsc& k) {
  Impl& m = *impl_;
  const BlasTeam team(false);
  int bad = -1;
  if (m.envelope.factorise(k, bad)) return true;
  failed_column_ = bad;
  if (!allow_indefinite) return false;
  Eigen::MatrixXd a;
  m.envelope.permuted_matrix(k, a);
  m.dense_ldl.compute(a);
  if (m.dense_ldl.info() != Eigen::Success) return false;
  int negative = 0;
  for (Eigen::Index i = 0; i < k.n; ++i) {
    const double d = m.dense_ldl.vectorD()[i];
    if (!(std::abs(d) > 0) || !std::isfinite(d)) return false;
    negative += d < 0;
  }
  negative_pivots_ = negative, m.use_ldl = true;
  return true;
}

std::string SpdSolver::direct_name() const {
  if (impl_->use_envelope)
    return impl_->use_ldl ? "dense L D L^T (symmetric pivoting, reverse Cuthill-McKee)"
                          : "envelope Cholesky (reverse Cuthill-McKee)";
  return impl_->use_ldl ? "CHOLMOD simplicial L D L^T (METIS)"
                        : "CHOLMOD supernodal Cholesky (METIS)";
}

const char* SpdSolver::kind() const {
  if (method_ == LinearSolver::Iterative) return "cg";
  return impl_->use_envelope ? "envelope" : "cholmod";
}

void SpdSolver::set_coarse_space(CoarseSpace c) {
  impl_->coarse = std::move(c);
}

void SpdSolver::keep_pattern(const UpperCsc& k) {
  impl_->runs = runs_of(k);
}

int SpdSolver::coarse_size() const {
  return impl_->Lc ? impl_->coarse.size() : 0;
}

// The coarse level's factor, when there is a coarse space and its factor fits in the budget.
void SpdSolver::factorise_coarse(const UpperCsc& k) {
  Impl& m = *impl_;
  if (m.Lc) cholmod_module().free_factor(&m.Lc, &m.cm);
  m.coarse_bytes = 0, coarse_note_.clear();
  if (m.coarse.empty() || static_cast<int>(m.coarse.aggregate.size()) != k.n) return;
  if (!cholmod_load().api) {  // CG runs without its coarse level, and says why
    coarse_note_ = "coarse level left out (CHOLMOD, which factorises it, could not be loaded: " +
                   cholmod_load().why + ")";
    return;
  }
  m.start();
  const UpperCsc a = coarse_matrix(k, m.runs, m.coarse);
  const BlasTeam team(false);
  cholmod_sparse h = m.header(a);
  cholmod_sparse pattern = h;
  pattern.xtype = CHOLMOD_PATTERN, pattern.x = nullptr;
  cholmod_factor* L = cholmod_module().analyze(&pattern, &m.cm);
  if (!L) throw std::runtime_error("CHOLMOD symbolic analysis (coarse level) failed");
  const double bytes = static_cast<double>(L->xsize) * sizeof(double) +
                       static_cast<double>(L->ssize + 4 * L->nsuper + 4 * L->n) * sizeof(int) +
                       static_cast<double>(m.coarse.value.size()) * sizeof(double);
  if (bytes > coarse_budget) {
    cholmod_module().free_factor(&L, &m.cm);
    coarse_note_ = "coarse level left out (its factor needs " + format_number(bytes / 1e6) +
                   " MB, " + format_number(coarse_budget / 1e6) + " MB left)";
    return;
  }
  cholmod_module().factorize(&h, L, &m.cm);
  if (m.cm.status != CHOLMOD_OK || L->minor < L->n) {
    cholmod_module().free_factor(&L, &m.cm);
    coarse_note_ = "coarse level left out (its matrix is not positive definite)";
    return;
  }
  m.Lc = L, m.coarse_bytes = bytes;
}

double SpdSolver::iterative_bytes(const UpperCsc& k) {
  return static_cast<double>(k.value.size()) * sizeof(float) + 8.5 * k.n * sizeof(double);
}

void SpdSolver::solve(const std::vector<double>& b, std::vector<double>& x, bool warm_start,
                      double tolerance) {
  Impl& m = *impl_;
  const int n = static_cast<int>(b.size());
  x.resize(n);
  if (method_ == LinearSolver::Direct && m.use_envelope) {
    if (!m.use_ldl) return m.envelope.solve(b.data(), x.data());
    const std::vector<int>& pos = m.envelope.position();
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) y[pos[i]] = b[i];
    y = m.dense_ldl.solve(y);
    for (int i = 0; i < n; ++i) x[i] = y[pos[i]];
    return;
  }
  if (method_ == LinearSolver::Direct) {
    cholmod_dense B{};
    B.nrow = n, B.ncol = 1, B.nzmax = n, B.d = n;
    B.x = const_cast<double*>(b.data());
    B.xtype = CHOLMOD_REAL, B.dtype = CHOLMOD_DOUBLE;
    const BlasTeam team(threaded_ && !m.use_ldl);
    cholmod_dense* X = m.use_ldl ? cholmod_module().solve(CHOLMOD_A, m.Ld, &B, &m.cm_ldl)
                                 : cholmod_module().solve(CHOLMOD_A, m.L, &B, &m.cm);
    if (!X)
      throw std::runtime_error("CHOLMOD solve failed (status " + std::to_string(m.cm.status) + ")");
    const double* xv = static_cast<const double*>(X->x);
    std::copy(xv, xv + n, x.begin());
    cholmod_module().free_dense(&X, &m.cm);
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
    symmetric_product(*m.K, m.runs, m.halves, x.data(), q.data(), m.q1);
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
    symmetric_product(*m.K, m.runs, m.halves, p.data(), q.data(), m.q1);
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
  if (method_ == LinearSolver::Direct && impl_->use_envelope)
    return impl_->envelope.bytes() +  // the envelope's band, and the L D L^T's n x n array
           (impl_->use_ldl ? 8.0 * std::pow(double(impl_->envelope.order().size()), 2) : 0.0);
  if (method_ == LinearSolver::Direct)
    return impl_->started ? static_cast<double>(impl_->cm.memory_usage) : 0.0;
  const Impl& m = *impl_;
  return m.coarse_bytes + static_cast<double>(m.runs.bytes()) +
         static_cast<double>(m.u.capacity()) * sizeof(float) +
         static_cast<double>(m.scale.capacity() + m.r.capacity() + m.z.capacity() + m.p.capacity() +
                             m.q.capacity() + m.q1.capacity()) *
             sizeof(double);
}

}  // namespace shellsph::solve
