#include "core/solve/envelope.hpp"

#include <algorithm>

namespace shellsph::solve {
namespace {

// Columns per block step: the roof's 700 equations factorised in 3.5 ms with 16, 2.9 with 32
// and 5.3 with 64 (a prototype of this loop).
constexpr int kBlock = 32;

// The pattern's graph in compressed rows, both triangles, no diagonal.
struct Graph {
  std::vector<int> offset, index;
  int degree(int v) const { return offset[v + 1] - offset[v]; }
};

Graph graph_of(const UpperCsc& k) {
  Graph g;
  g.offset.assign(k.n + 1, 0);
  for (int j = 0; j < k.n; ++j)
    for (int p = k.colptr[j]; p < k.colptr[j + 1]; ++p)
      if (k.row[p] != j) ++g.offset[k.row[p] + 1], ++g.offset[j + 1];
  for (int v = 0; v < k.n; ++v) g.offset[v + 1] += g.offset[v];
  g.index.resize(g.offset[k.n]);
  std::vector<int> fill(g.offset.begin(), g.offset.end() - 1);
  for (int j = 0; j < k.n; ++j)
    for (int p = k.colptr[j]; p < k.colptr[j + 1]; ++p)
      if (k.row[p] != j) g.index[fill[k.row[p]]++] = j, g.index[fill[j]++] = k.row[p];
  return g;
}

// Breadth-first search from s over the unnumbered vertices (level < 0 on entry), appending them
// to `order` in Cuthill-McKee order (each vertex's new neighbours by increasing degree, ties by
// index); returns the index in `order` where this search began. `level` gets the distances.
std::size_t cuthill_mckee(const Graph& g, int s, std::vector<int>& level, std::vector<int>& order) {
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
  return begin;
}

// Distances from s over the vertices not yet numbered (numbered[v] false): `level` (-1 for
// the rest of the graph), the vertices reached in `seen` in the order found.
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

std::vector<int> reverse_cuthill_mckee(const UpperCsc& k) {
  const Graph g = graph_of(k);
  const int n = k.n;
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

void EnvelopeCholesky::analyse(const UpperCsc& k) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::vector<int>* v : {&k.colptr, &k.row})
    for (int x : *v) h = (h ^ static_cast<std::uint32_t>(x)) * 1099511628211ull;
  if (n_ == k.n && nnz_ == k.row.size() && hash_ == h) return;
  n_ = k.n, nnz_ = k.row.size(), hash_ = h;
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
  flops_ = 0;
  for (int c = 0; c < n_; c += kBlock) {
    const double b = std::min(kBlock, n_ - c);
    const double m =
        std::max(last_[c + static_cast<int>(b) - 1] + 1, c + static_cast<int>(b)) - (c + b);
    flops_ += b * b * b / 3 + m * b * b + m * m * b;
  }
}

void EnvelopeCholesky::permuted_matrix(const UpperCsc& k, Eigen::MatrixXd& m) const {
  m.setZero(n_, n_);
  for (int j = 0; j < n_; ++j)
    for (int p = k.colptr[j]; p < k.colptr[j + 1]; ++p) {
      const int a = pos_[k.row[p]], b = pos_[j];
      m(std::max(a, b), std::min(a, b)) = k.value[p];
    }
}

bool EnvelopeCholesky::factorise(const UpperCsc& k, int& failed) {
  analyse(k);
  permuted_matrix(k, l_);
  failed = -1;
  for (int c = 0; c < n_; c += kBlock) {
    const int b = std::min(kBlock, n_ - c);
    const int m = std::max(last_[c + b - 1] + 1, c + b) - (c + b);
    auto a11 = l_.block(c, c, b, b);
    const Eigen::Index bad = Eigen::internal::llt_inplace<double, Eigen::Lower>::unblocked(a11);
    if (bad >= 0) {
      failed = order_[c + static_cast<int>(bad)];
      return false;
    }
    if (m == 0) continue;
    auto a21 = l_.block(c + b, c, m, b);
    a11.adjoint().triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(a21);
    l_.block(c + b, c + b, m, m).selfadjointView<Eigen::Lower>().rankUpdate(a21, -1.0);
  }
  return true;
}

void EnvelopeCholesky::solve(const double* b, double* x) const {
  y_.resize(n_);
  for (int i = 0; i < n_; ++i) y_[pos_[i]] = b[i];
  l_.triangularView<Eigen::Lower>().solveInPlace(y_);
  l_.triangularView<Eigen::Lower>().transpose().solveInPlace(y_);
  for (int i = 0; i < n_; ++i) x[i] = y_[pos_[i]];
}

}  // namespace shellsph::solve
