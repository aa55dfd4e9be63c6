#include "core/solve/envelope.hpp"

#include <algorithm>
#include <dlfcn.h>
#include <string>

#include "core/io/module_loader.hpp"
#include "core/model/clones.hpp"
#include "core/solve/envelope_kernel.hpp"

namespace shellsph::solve {
namespace {

// Columns per block step: the roof's 700 equations factorised in 3.5 ms with 16, 2.9 with 32
// and 5.3 with 64 (a prototype of this loop).
constexpr int kBlock = 32;

// A graph in compressed rows (both directions, no loops).
struct Graph {
  std::vector<int> offset, index;
  int degree(int v) const { return offset[v + 1] - offset[v]; }
};

// Breadth-first search from s over the unnumbered vertices (level < 0 on entry), appending them
// to `order` in Cuthill-McKee order (each vertex's new neighbours by increasing degree, ties by
// index). `level` gets the distances, which number the vertices.
void cuthill_mckee(const Graph& g, int s, std::vector<int>& level, std::vector<int>& order) {
  const std::size_t begin = order.size();
  level[s] = 0, order.push_back(s);
  std::vector<int> fresh;
  for (std::size_t h = begin; h < order.size(); ++h) {
    const int u = order[h];
    fresh.clear();
    for (int p = g.offset[u]; p < g.offset[u + 1]; ++p)
      if (level[g.index[p]] < 0) level[g.index[p]] = level[u] + 1, fresh.push_back(g.index[p]);
    std::sort(fresh.begin(), fresh.end(), [&g](int a, int b) {
      return g.degree(a) != g.degree(b) ? g.degree(a) < g.degree(b) : a < b;
    });
    order.insert(order.end(), fresh.begin(), fresh.end());
  }
}

// Distances from s over the vertices not yet numbered (numbered[v] < 0): `level` (-1 for the
// rest of the graph; the previous search's `seen` are reset), the vertices reached in `seen` in
// the order found.
void levels_from(const Graph& g, int s, const std::vector<int>& numbered, std::vector<int>& level,
                 std::vector<int>& seen) {
  for (int v : seen) level[v] = -1;
  seen.clear();
  level[s] = 0, seen.push_back(s);
  for (std::size_t h = 0; h < seen.size(); ++h) {
    const int u = seen[h];
    for (int p = g.offset[u]; p < g.offset[u + 1]; ++p) {
      const int w = g.index[p];
      if (level[w] < 0 && numbered[w] < 0) level[w] = level[u] + 1, seen.push_back(w);
    }
  }
}

}  // namespace

namespace {

// Reverse Cuthill-McKee order of a graph's vertices (see reverse_cuthill_mckee).
std::vector<int> rcm_of(const Graph& g) {
  const int n = static_cast<int>(g.offset.size()) - 1;
  std::vector<int> order, level(n, -1), trial_level(n, -1), seen;
  order.reserve(n);
  for (int v0 = 0; v0 < n; ++v0) {
    if (level[v0] >= 0) continue;
    // Pseudo-peripheral start of this part: from its vertex of least degree (the first such),
    // move to a least-degree vertex of the deepest level while the depth grows.
    levels_from(g, v0, level, trial_level, seen);
    int s = v0;
    for (int v : seen)
      if (g.degree(v) < g.degree(s)) s = v;
    int depth = -1;
    for (int round = 0; round < 3; ++round) {
      levels_from(g, s, level, trial_level, seen);
      const int d = trial_level[seen.back()];
      if (d <= depth) break;
      depth = d;
      int next = seen.back();
      for (int v : seen)
        if (trial_level[v] == d && g.degree(v) < g.degree(next)) next = v;
      if (next == s) break;
      s = next;
    }
    cuthill_mckee(g, s, level, order);
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace

std::vector<int> reverse_cuthill_mckee(const UpperCsc& k) {
  const int n = k.n;
  // Supervariables: runs of consecutive equations with the same couplings (a particle's dofs
  // in the assembler's stiffness). Column j joins column j - 1 when its rows above the diagonal
  // are j - 1's and j - 1 itself, and when rows j - 1 and j appear in the same later columns
  // (compared by count and a sum of hashed column numbers: a collision can only merge two
  // equations that are not alike, which costs envelope, never correctness, the envelope being
  // taken from the true pattern). The graph of supervariables is some 25 times smaller.
  std::vector<int> count(n, 0);
  std::vector<std::uint64_t> hash(n, 0);
  auto mix = [](int c) {
    std::uint64_t x = static_cast<std::uint64_t>(c) * 0x9E3779B97F4A7C15ull;
    return x ^ (x >> 29);
  };
  for (int c = 0; c < n; ++c)
    for (int p = k.colptr[c]; p < k.colptr[c + 1]; ++p)
      if (k.row[p] != c) ++count[k.row[p]], hash[k.row[p]] += mix(c);
  std::vector<int> sv(n), sv_first{0};
  for (int j = 0; j < n; ++j) {
    bool join = j > 0;
    if (join) {
      const int a0 = k.colptr[j - 1], a1 = k.colptr[j], b0 = k.colptr[j], b1 = k.colptr[j + 1];
      join = b1 - b0 == a1 - a0 + 1 && k.row[b1 - 1] == j &&
             std::equal(k.row.begin() + a0, k.row.begin() + a1, k.row.begin() + b0) &&
             count[j - 1] == count[j] + 1 && hash[j - 1] - mix(j) == hash[j];
    }
    if (!join && j > 0) sv_first.push_back(j);
    sv[j] = static_cast<int>(sv_first.size()) - 1;
  }
  const int ns = static_cast<int>(sv_first.size());
  sv_first.push_back(n);
  // The supervariables' graph from each one's last column (the others' patterns are in it):
  // each coupling u < t once from t's column (rows are sorted: a supervariable's rows come
  // together), both directions, every vertex's neighbours then sorted and made unique.
  auto couplings = [&](int t, auto&& visit) {
    const int c = sv_first[t + 1] - 1;
    int previous = t;
    for (int p = k.colptr[c]; p < k.colptr[c + 1]; ++p) {
      const int u = sv[k.row[p]];
      if (u != t && u != previous) visit(u);
      previous = u;
    }
  };
  std::vector<int> fill(ns + 1, 0);
  for (int t = 0; t < ns; ++t) couplings(t, [&](int u) { ++fill[u + 1], ++fill[t + 1]; });
  for (int t = 0; t < ns; ++t) fill[t + 1] += fill[t];
  std::vector<int> adjacent(fill[ns]);
  {
    std::vector<int> at(fill.begin(), fill.end() - 1);
    for (int t = 0; t < ns; ++t)
      couplings(t, [&](int u) { adjacent[at[u]++] = t, adjacent[at[t]++] = u; });
  }
  Graph g;
  g.offset.assign(ns + 1, 0);
  g.index.reserve(adjacent.size());
  for (int t = 0; t < ns; ++t) {
    const auto first = adjacent.begin() + fill[t], last = adjacent.begin() + fill[t + 1];
    std::sort(first, last);
    g.index.insert(g.index.end(), first, std::unique(first, last));
    g.offset[t + 1] = static_cast<int>(g.index.size());
  }
  std::vector<int> order;
  order.reserve(n);
  for (int t : rcm_of(g))
    for (int j = sv_first[t]; j < sv_first[t + 1]; ++j) order.push_back(j);
  return order;
}

void EnvelopeCholesky::analyse(const UpperCsc& k) {
  const PatternFingerprint fp = pattern_fingerprint(k);
  if (fp == pattern_) return;
  pattern_ = fp, n_ = k.n;
  order_ = reverse_cuthill_mckee(k);
  pos_.assign(n_, 0);
  for (int p = 0; p < n_; ++p) pos_[order_[p]] = p;
  // first[i]: the first column of row i (permuted) with an entry; last[j]: the last row whose
  // first column is at most j (rows past it have no entry in columns <= j, nor has L there).
  std::vector<int> first(n_);
  for (int i = 0; i < n_; ++i) first[i] = i;
  for (int j = 0; j < n_; ++j)
    for (int p = k.colptr[j]; p < k.colptr[j + 1]; ++p) {
      const int a = pos_[k.row[p]], b = pos_[j];
      const int r = std::max(a, b), c = std::min(a, b);
      first[r] = std::min(first[r], c);
    }
  std::vector<int> reach(n_, 0);
  for (int i = 0; i < n_; ++i) reach[first[i]] = std::max(reach[first[i]], i);
  last_.assign(n_, 0);
  entries_ = 0;
  for (int j = 0, m = 0; j < n_; ++j) {
    m = std::max({m, reach[j], j});
    last_[j] = m;
    entries_ += j - first[j] + 1;
  }
  flops_ = 0, ld_ = 1;
  for (int c = 0; c < n_; c += kBlock) {
    const int b = std::min(kBlock, n_ - c), e = envelope_block_end(last_.data(), c, b);
    const double m = e - (c + b - 1);
    flops_ += 1.0 * b * b * b / 3 + m * b * b + m * m * b;
    ld_ = std::max(ld_, e - c + 1);  // the band of envelope_factor_blocks
  }
  ld_ = std::min(ld_, std::max(n_, 1));
}

void EnvelopeCholesky::permuted_matrix(const UpperCsc& k, Eigen::MatrixXd& m) const {
  m.setZero(n_, n_);
  for (int j = 0; j < n_; ++j)
    for (int p = k.colptr[j]; p < k.colptr[j + 1]; ++p) {
      const int a = pos_[k.row[p]], b = pos_[j];
      m(std::max(a, b), std::min(a, b)) = k.value[p];
    }
}

namespace {

// The factorisation's arithmetic: the AVX2 and FMA build of the module when the processor has
// both and the module loads (once per process), else the core's own.
using Factor = int (*)(double*, int, int, const int*, int);
Factor envelope_factor() {
  static const Factor f = [] {
#if defined(__x86_64__) && defined(__GNUC__)
    if (cpu_has_avx2_fma()) {
#ifdef SHELLSPH_ENVELOPE_MODULE_DIR
      const char* build_dir = SHELLSPH_ENVELOPE_MODULE_DIR;
#else
      const char* build_dir = nullptr;
#endif
      std::string why;
      const EnvelopeModuleApi* api = io::open_module_api<EnvelopeModuleApi>(
          SHELLSPH_ENVELOPE_MODULE_FILE, build_dir, RTLD_NOW | RTLD_LOCAL,
          SHELLSPH_ENVELOPE_MODULE_ENTRY, "envelope module",
          [](const EnvelopeModuleApi& a) { return a.version == kEnvelopeModuleVersion; }, why);
      if (api) return api->factor;
    }
#endif
    return &envelope_factor_blocks;
  }();
  return f;
}

}  // namespace

bool EnvelopeCholesky::factorise(const UpperCsc& k, int& failed) {
  analyse(k);
  l_.assign(band_size(), 0.0);
  for (int j = 0; j < n_; ++j)
    for (int p = k.colptr[j]; p < k.colptr[j + 1]; ++p) {
      const int a = pos_[k.row[p]], b = pos_[j];
      l_[std::max(a, b) + static_cast<std::size_t>(std::min(a, b)) * ld_] = k.value[p];
    }
  const int bad = envelope_factor()(l_.data(), n_, ld_, last_.data(), kBlock);
  failed = bad >= 0 ? order_[bad] : -1;
  return bad < 0;
}

// L y = P b, then L^T z = y, block by block of the factorisation's columns: the diagonal
// block's triangle and the rows below it that have entries (all within the band).
void EnvelopeCholesky::solve(const double* b, double* x) const {
  y_.resize(n_);
  for (int i = 0; i < n_; ++i) y_[pos_[i]] = b[i];
  const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> l(l_.data(), n_, n_,
                                                                     Eigen::OuterStride<>(ld_));
  auto below = [this](int c, int w) {  // rows with entries below the block of columns c ..
    return envelope_block_end(last_.data(), c, w) - (c + w - 1);
  };
  for (int c = 0; c < n_; c += kBlock) {
    const int w = std::min(kBlock, n_ - c), m = below(c, w);
    auto yc = y_.segment(c, w);
    l.block(c, c, w, w).triangularView<Eigen::Lower>().solveInPlace(yc);
    if (m > 0) y_.segment(c + w, m).noalias() -= l.block(c + w, c, m, w) * yc;
  }
  for (int c = (n_ - 1) / kBlock * kBlock; c >= 0; c -= kBlock) {
    const int w = std::min(kBlock, n_ - c), m = below(c, w);
    auto yc = y_.segment(c, w);
    if (m > 0) yc.noalias() -= l.block(c + w, c, m, w).transpose() * y_.segment(c + w, m);
    l.block(c, c, w, w).triangularView<Eigen::Lower>().transpose().solveInPlace(yc);
  }
  for (int i = 0; i < n_; ++i) x[i] = y_[pos_[i]];
}

}  // namespace shellsph::solve
