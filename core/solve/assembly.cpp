#include "core/solve/assembly.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/model/clones.hpp"

namespace shellsph::solve {

Assembler::Assembler(const std::vector<int>& support_offset, const std::vector<int>& support_index,
                     std::vector<int> first)
    : so_(support_offset), si_(support_index), first_(std::move(first)) {}

void Assembler::set_elimination(const Elimination& e) {
  e_ = &e;
  const int ns = static_cast<int>(so_.size()) - 1, np = static_cast<int>(first_.size()) - 1;
  const std::vector<int>& rf = e.reduced_first();
  red_particle_.resize(e.reduced_size());
  for (int a = 0; a < np; ++a)
    for (int m = rf[a]; m < rf[a + 1]; ++m) red_particle_[m] = a;
  // Extended sets E_s.
  ext_offset_.assign(1, 0), ext_.clear(), has_slave_.assign(ns, 0);
  std::vector<int> set;
  for (int s = 0; s < ns; ++s) {
    set.clear();
    bool ordered = true;  // the support alone, in increasing order: nothing to sort
    for (int k = so_[s]; k < so_[s + 1]; ++k) {
      const int j = si_[k];
      bool own = false;  // j itself is in E_s (one of its dofs is a master)
      for (int d = first_[j]; d < first_[j + 1]; ++d) {
        if (e.master(d) >= 0) {
          own = true;
          continue;
        }
        has_slave_[s] = 1, ordered = false;
        for (int q = e.expansion_begin(d); q < e.expansion_end(d); ++q)
          set.push_back(red_particle_[e.expansion_dof(q)]);
      }
      if (own) {
        ordered = ordered && (set.empty() || set.back() < j);
        set.push_back(j);
      }
    }
    if (!ordered) {
      std::sort(set.begin(), set.end());
      set.erase(std::unique(set.begin(), set.end()), set.end());
    }
    ext_.insert(ext_.end(), set.begin(), set.end());
    ext_offset_.push_back(static_cast<int>(ext_.size()));
  }
  // Stress points of each particle (transpose of E).
  std::vector<int> sp_offset(np + 1, 0), sp_index(ext_.size());
  for (int a : ext_) ++sp_offset[a + 1];
  for (int a = 0; a < np; ++a) sp_offset[a + 1] += sp_offset[a];
  {
    std::vector<int> fill(sp_offset.begin(), sp_offset.end() - 1);
    for (int s = 0; s < ns; ++s)
      for (int k = ext_offset_[s]; k < ext_offset_[s + 1]; ++k) sp_index[fill[ext_[k]]++] = s;
  }
  // Block columns: particles a <= b sharing a stress point with b.
  block_offset_.assign(1, 0), block_row_.clear(), block_start_.clear();
  std::vector<int> stamp(np, -1);
  auto nm = [&rf](int a) { return rf[a + 1] - rf[a]; };
  k_ = UpperCsc{};
  k_.n = e.reduced_size();
  k_.colptr.assign(1, 0);
  std::size_t entries = 0;
  for (int b = 0; b < np; ++b) {
    set.clear();
    if (nm(b) > 0)
      for (int k = sp_offset[b]; k < sp_offset[b + 1]; ++k) {
        const int s = sp_index[k];
        for (int q = ext_offset_[s]; q < ext_offset_[s + 1]; ++q) {
          const int a = ext_[q];
          if (a <= b && stamp[a] != b) stamp[a] = b, set.push_back(a);
        }
      }
    std::sort(set.begin(), set.end());
    int start = 0;
    for (int a : set) {
      block_row_.push_back(a), block_start_.push_back(start), start += nm(a);
      entries += static_cast<std::size_t>(a < b ? nm(a) * nm(b) : nm(b) * (nm(b) + 1) / 2);
    }
    block_offset_.push_back(static_cast<int>(block_row_.size()));
  }
  // Columns of b: every row of the blocks before it, the diagonal block's upper part. Counted
  // first: the rows are K's largest integer array (growing it by doubling left up to half of
  // it unused: 30 MB at 10,000 particles).
  k_.row.reserve(entries);
  fill_rows();
  for (int b = 0; b < np; ++b)
    for (int cb = 0; cb < nm(b); ++cb) {
      std::size_t end = k_.colptr.back();
      for (int q = block_offset_[b]; q < block_offset_[b + 1]; ++q)
        end += block_row_[q] < b ? nm(block_row_[q]) : cb + 1;
      k_.colptr.push_back(static_cast<int>(end));
    }
  k_.value.assign(k_.row.size(), 0.0);
  // Colouring: a stress point takes the lowest colour none of its particles has yet.
  std::vector<std::vector<std::uint64_t>> used(np);
  std::vector<std::vector<int>> classes;
  std::vector<std::uint64_t> forbid;
  for (int s = 0; s < ns; ++s) {
    forbid.assign(classes.size() / 64 + 1, 0);
    for (int q = ext_offset_[s]; q < ext_offset_[s + 1]; ++q) {
      const auto& u = used[ext_[q]];
      for (std::size_t w = 0; w < u.size(); ++w) forbid[w] |= u[w];
    }
    int c = 0;
    while (forbid[c / 64] >> (c % 64) & 1) ++c;
    if (c == static_cast<int>(classes.size())) classes.emplace_back();
    classes[c].push_back(s);
    for (int q = ext_offset_[s]; q < ext_offset_[s + 1]; ++q) {
      auto& u = used[ext_[q]];
      if (u.size() <= static_cast<std::size_t>(c / 64)) u.resize(c / 64 + 1, 0);
      u[c / 64] |= std::uint64_t{1} << (c % 64);
    }
  }
  colour_offset_.assign(1, 0), colour_sp_.clear();
  for (const auto& cl : classes) {
    colour_sp_.insert(colour_sp_.end(), cl.begin(), cl.end());
    colour_offset_.push_back(static_cast<int>(colour_sp_.size()));
  }
}

// A stress point none of whose particles has a slave: each particle's reduced dofs are its full
// dofs (consecutive), so in every column the rows of one particle block are one contiguous run
// of K's values. The additions come in the order of the general path (local columns, then local
// rows), so every entry sums bitwise the same. Only kf's upper triangle is read (LocalMatrix): a
// block whose rows come after its column in the local order is read from its transpose.
namespace {
constexpr int kMaxParticleDofs = 6;  // 3 translations and at most 3 rotations

// K's pattern by blocks and its values, as add_sorted reads them.
struct BlockPattern {
  const int *rf, *colptr, *block_offset, *block_row, *block_start;
  double* value;
};

// add_plain for a support listed in increasing particle order without repeats (the neighbour
// search's order: every stress point's), so that block (a, b), a <= b, is in kf's upper triangle
// and the support's particles a <= b come in the order of b's block rows: a merge finds the
// blocks. Each run of a block's column is added four values at a time (GCC's vector extension:
// the same additions, one per entry). Cloned for AVX2.
// to[0 .. 3] += from[0 .. 3], four lanes at once (GCC's vector extension).
__attribute__((always_inline)) inline void add_lanes4(double* to, const double* from) {
  typedef double Lanes4 __attribute__((vector_size(32)));
  Lanes4 x, y;
  std::memcpy(&x, from, sizeof x), std::memcpy(&y, to, sizeof y);
  y += x;
  std::memcpy(to, &y, sizeof y);
}

SHELLSPH_CLONES void add_sorted(const double* kf, std::ptrdiff_t ld, const int* sp, int m,
                                const BlockPattern& k) {
  int ob = 0;
  for (int kb = 0; kb < m; ++kb) {
    const int b = sp[kb], nb = k.rf[b + 1] - k.rf[b];
    const int* rows_b = k.block_row + k.block_offset[b];
    const int* start_b = k.block_start + k.block_offset[b];
    double* col[kMaxParticleDofs];
    const double* kc[kMaxParticleDofs];
    for (int cb = 0; cb < nb; ++cb)
      col[cb] = k.value + k.colptr[k.rf[b] + cb], kc[cb] = kf + (ob + cb) * ld;
    int p = 0, oa = 0, t = 0;
    if (nb == 5) {  // 3 translations and 2 rotations: the common block, unrolled
      auto add5 = [](double* to, const double* from) { add_lanes4(to, from), to[4] += from[4]; };
      double *const c0 = col[0], *const c1 = col[1], *const c2 = col[2], *const c3 = col[3],
                    *const c4 = col[4];
      const double *const k0 = kc[0], *const k1 = kc[1], *const k2 = kc[2], *const k3 = kc[3],
                          *const k4 = kc[4];
      for (; t < kb; ++t) {
        const int a = sp[t];
        if (k.rf[a + 1] - k.rf[a] != 5) break;
        while (rows_b[p] < a) ++p;
        const int st = start_b[p];
        add5(c0 + st, k0 + oa), add5(c1 + st, k1 + oa), add5(c2 + st, k2 + oa);
        add5(c3 + st, k3 + oa), add5(c4 + st, k4 + oa);
        oa += 5;
      }
    }
    for (; t < kb; ++t) {  // the particles a < b: whole blocks
      const int a = sp[t], na = k.rf[a + 1] - k.rf[a];
      while (rows_b[p] < a) ++p;
      const int st = start_b[p];
      for (int cb = 0; cb < nb; ++cb) {
        double* to = col[cb] + st;
        const double* from = kc[cb] + oa;
        int r = 0;
        for (; r + 4 <= na; r += 4) add_lanes4(to + r, from + r);
        for (; r < na; ++r) to[r] += from[r];
      }
      oa += na;
    }
    while (rows_b[p] < b) ++p;
    const int st = start_b[p];  // b's own block: its upper triangle
    for (int cb = 0; cb < nb; ++cb)
      for (int r = 0; r <= cb; ++r) col[cb][st + r] += kc[cb][oa + r];
    ob += nb;
  }
}

}  // namespace

void Assembler::add_plain(int s, const Eigen::MatrixXd& kf, std::vector<Block>& blk) {
  const std::vector<int>& rf = e_->reduced_first();
  {
    const int* sp = si_.data() + so_[s];
    const int m = so_[s + 1] - so_[s];
    bool sorted = true;
    for (int t = 1; t < m && sorted; ++t) sorted = sp[t - 1] < sp[t];
    for (int t = 0; t < m && sorted; ++t) sorted = rf[sp[t] + 1] - rf[sp[t]] <= kMaxParticleDofs;
    if (sorted) {
      const BlockPattern k{rf.data(),         k_.colptr.data(),    block_offset_.data(),
                           block_row_.data(), block_start_.data(), k_.value.data()};
      add_sorted(kf.data(), kf.rows(), sp, m, k);
      return;
    }
  }
  int ob = 0;
  for (int kb = so_[s]; kb < so_[s + 1]; ++kb) {
    const int b = si_[kb], nb = rf[b + 1] - rf[b];
    const int* rows_b = block_row_.data() + block_offset_[b];
    const int nrows_b = block_offset_[b + 1] - block_offset_[b];
    blk.clear();
    int oa = 0;
    for (int ka = so_[s]; ka < so_[s + 1]; ++ka) {
      const int a = si_[ka], na = rf[a + 1] - rf[a];
      if (a <= b) {
        const int at = static_cast<int>(std::lower_bound(rows_b, rows_b + nrows_b, a) - rows_b);
        blk.push_back({oa, na, a, block_start_[block_offset_[b] + at]});
      }
      oa += na;
    }
    // Block by block, its columns in turn (one block's columns are runs at the same offset in
    // consecutive columns of K).
    if (nb > kMaxParticleDofs) throw std::logic_error("Assembler: a particle of more than 6 dofs");
    double* col[kMaxParticleDofs];
    const double* kc[kMaxParticleDofs];
    for (int cb = 0; cb < nb; ++cb)
      col[cb] = k_.value.data() + k_.colptr[rf[b] + cb],
      kc[cb] = kf.data() + static_cast<std::ptrdiff_t>(ob + cb) * kf.rows();
    for (const Block& bl : blk) {
      if (bl.offset > ob) {  // below the diagonal: kf(ob + cb, offset + r) instead
        for (int cb = 0; cb < nb; ++cb) {
          const int rows = bl.a < b ? bl.n : cb + 1;
          const double* from =
              kf.data() + static_cast<std::ptrdiff_t>(bl.offset) * kf.rows() + ob + cb;
          for (int r = 0; r < rows; ++r)
            col[cb][bl.start + r] += from[static_cast<std::ptrdiff_t>(r) * kf.rows()];
        }
        continue;
      }
      if (bl.a < b && bl.n == 5 && nb == 5) {  // 3 translations and 2 rotations: the common block
        for (int cb = 0; cb < 5; ++cb) {
          double* to = col[cb] + bl.start;
          const double* from = kc[cb] + bl.offset;
          to[0] += from[0], to[1] += from[1], to[2] += from[2], to[3] += from[3], to[4] += from[4];
        }
        continue;
      }
      for (int cb = 0; cb < nb; ++cb) {
        const int rows = bl.a < b ? bl.n : cb + 1;
        double* to = col[cb] + bl.start;
        const double* from = kc[cb] + bl.offset;
        for (int r = 0; r < rows; ++r) to[r] += from[r];
      }
    }
    ob += nb;
  }
}

void mirror_upper(Eigen::MatrixXd& k) {
  const Eigen::Index n = k.rows();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 1; i < n; ++i) k(i, j) = k(j, i);
}

void Assembler::add(int first, int last, const LocalMatrix& local) {
  Eigen::MatrixXd k;
  std::vector<Block> blk;
  for (int s = first; s < last; ++s) {
    if (has_slave_[s])
      throw std::logic_error("Assembler::add: element " + std::to_string(s) +
                             " couples an eliminated dof");
    local(s, k);
    add_plain(s, k, blk);
  }
}

std::size_t Assembler::pattern_bytes() const {
  std::size_t n = 0;
  for (const std::vector<int>* v : {&first_, &ext_offset_, &ext_, &block_offset_, &block_row_,
                                    &block_start_, &colour_offset_, &colour_sp_, &red_particle_})
    n += v->capacity() * sizeof(int);
  return n + has_slave_.capacity();
}

// Columns of b: every row of the blocks before it, the diagonal block's upper part.
void Assembler::fill_rows() {
  const std::vector<int>& rf = e_->reduced_first();
  const int np = static_cast<int>(block_offset_.size()) - 1;
  std::size_t count = 0;
  for (int b = 0; b < np; ++b)
    for (int cb = 0; cb < rf[b + 1] - rf[b]; ++cb)
      for (int q = block_offset_[b]; q < block_offset_[b + 1]; ++q) {
        const int a = block_row_[q];
        count += a < b ? rf[a + 1] - rf[a] : cb + 1;
      }
  k_.row.resize(count);
  int* row = k_.row.data();
  for (int b = 0; b < np; ++b)
    for (int cb = 0; cb < rf[b + 1] - rf[b]; ++cb)
      for (int q = block_offset_[b]; q < block_offset_[b + 1]; ++q) {
        const int a = block_row_[q];
        const int rows = a < b ? rf[a + 1] - rf[a] : cb + 1;
        for (int ra = 0; ra < rows; ++ra) *row++ = rf[a] + ra;
      }
}

void Assembler::release_rows() {
  k_.row = std::vector<int>();
}

void Assembler::restore_rows() {
  if (!k_.row.empty() || k_.value.empty()) return;
  k_.row.reserve(k_.value.size());
  fill_rows();
}

const UpperCsc& Assembler::assemble(const LocalMatrix& local) {
  const Elimination& e = *e_;
  const std::vector<int>& rf = e.reduced_first();
  std::fill(k_.value.begin(), k_.value.end(), 0.0);
  const int ncol = colours();
#pragma omp parallel
  {
    Eigen::MatrixXd kf, kr, ts;
    std::vector<int> red, red_part, full;  // local reduced dofs, their index in E_s, full dofs
    std::vector<int> loc(e.reduced_size(), -1);
    std::vector<int> start;  // block start of (ia, ib) pairs, |E_s|^2
    std::vector<Block> blk;
    for (int c = 0; c < ncol; ++c) {
#pragma omp for schedule(dynamic, 8)
      for (int q = colour_offset_[c]; q < colour_offset_[c + 1]; ++q) {
        const int s = colour_sp_[q];
        local(s, kf);
        if (kf.size() == 0) continue;  // a zero matrix
        if (!has_slave_[s]) {
          add_plain(s, kf, blk);
          continue;
        }
        full.clear();
        for (int k = so_[s]; k < so_[s + 1]; ++k)
          for (int d = first_[si_[k]]; d < first_[si_[k] + 1]; ++d) full.push_back(d);
        red.clear();
        const Eigen::MatrixXd* km = &kf;
        {
          for (int d : full) {
            if (e.master(d) >= 0) {
              if (loc[e.master(d)] < 0)
                loc[e.master(d)] = static_cast<int>(red.size()), red.push_back(e.master(d));
              continue;
            }
            for (int k = e.expansion_begin(d); k < e.expansion_end(d); ++k) {
              const int m = e.expansion_dof(k);
              if (loc[m] < 0) loc[m] = static_cast<int>(red.size()), red.push_back(m);
            }
          }
          ts.setZero(static_cast<int>(full.size()), static_cast<int>(red.size()));
          for (std::size_t i = 0; i < full.size(); ++i) {
            const int d = full[i];
            if (e.master(d) >= 0) {
              ts(static_cast<int>(i), loc[e.master(d)]) = 1.0;
              continue;
            }
            for (int k = e.expansion_begin(d); k < e.expansion_end(d); ++k)
              ts(static_cast<int>(i), loc[e.expansion_dof(k)]) += e.expansion_coef(k);
          }
          for (int m : red) loc[m] = -1;
          mirror_upper(kf);
          kr.noalias() = ts.transpose() * (kf * ts);
          km = &kr;
        }
        // Block positions of the particle pairs of E_s.
        const int e0 = ext_offset_[s], ne = ext_offset_[s + 1] - e0;
        red_part.resize(red.size());
        for (std::size_t i = 0; i < red.size(); ++i)
          red_part[i] = static_cast<int>(
              std::lower_bound(ext_.begin() + e0, ext_.begin() + e0 + ne, red_particle_[red[i]]) -
              (ext_.begin() + e0));
        start.assign(static_cast<std::size_t>(ne) * ne, -1);
        const int nred = static_cast<int>(red.size());
        for (int j = 0; j < nred; ++j) {
          const int gj = red[j], b = red_particle_[gj], ib = red_part[j];
          for (int i = 0; i < nred; ++i) {
            const int gi = red[i];
            if (gi > gj) continue;
            const int a = red_particle_[gi], ia = red_part[i];
            int& st = start[static_cast<std::size_t>(ia) * ne + ib];
            if (st < 0) {
              const auto it = std::lower_bound(block_row_.begin() + block_offset_[b],
                                               block_row_.begin() + block_offset_[b + 1], a);
              st = block_start_[it - block_row_.begin()];
            }
            k_.value[k_.colptr[gj] + st + (gi - rf[a])] += (*km)(i, j);
          }
        }
      }
    }
  }
  return k_;
}

}  // namespace shellsph::solve
