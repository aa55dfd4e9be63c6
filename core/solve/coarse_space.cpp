#include "core/solve/coarse_space.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/neighbors/search.hpp"

namespace shellsph::solve {
namespace {

// For each particle, the particles within its radius (itself included): radius_factor times
// its distance to its nearest particle (the local spacing, for graded models), at most `cell`:
// the candidates within `cell` by the project's neighbour search, then those within the radius.
std::vector<std::vector<int>> neighbours(const std::vector<Vec3>& x, double cell,
                                         double radius_factor) {
  const int n = static_cast<int>(x.size());
  std::vector<std::vector<int>> out(n);
  if (n == 0 || !(cell > 0)) return out;
  const NeighbourList near = neighbors::search(x, x, std::vector<double>(n, cell));
  for (int a = 0; a < n; ++a) {
    double nearest = INFINITY;
    for (int k = near.offset[a]; k < near.offset[a + 1]; ++k) {
      const Vec3 d = x[near.index[k]] - x[a];
      if (near.index[k] != a) nearest = std::min(nearest, dot(d, d));
    }
    const double r = std::min(cell, radius_factor * std::sqrt(nearest));
    for (int k = near.offset[a]; k < near.offset[a + 1]; ++k) {
      const Vec3 d = x[near.index[k]] - x[a];
      if (dot(d, d) <= r * r) out[a].push_back(near.index[k]);
    }
  }
  return out;
}

}  // namespace

CoarseSpace aggregate_coarse_space(const std::vector<Vec3>& position,
                                   const std::vector<Vec3>& normal,
                                   const std::vector<std::array<Vec3, 2>>& rotation_basis,
                                   const std::vector<int>& first, const std::vector<int>& dof_map,
                                   int solver_dofs, double spacing, double radius_factor) {
  const int np = static_cast<int>(position.size());
  const std::vector<std::vector<int>> nb =
      neighbours(position, radius_factor * spacing, radius_factor);
  // Patches: a particle whose whole neighbourhood is free seeds a patch of it; then each
  // particle left joins the patch of its nearest neighbour that has one (from the first pass,
  // so patches do not grow in chains), or seeds a patch of its own.
  std::vector<int> patch(np, -1);
  int patches = 0;
  for (int a = 0; a < np; ++a) {
    if (patch[a] >= 0) continue;
    bool free = true;
    for (int b : nb[a]) free = free && patch[b] < 0;
    if (!free) continue;
    for (int b : nb[a]) patch[b] = patches;
    ++patches;
  }
  const std::vector<int> seeded(patch);
  for (int a = 0; a < np; ++a) {
    if (patch[a] >= 0) continue;
    int best = -1;
    double best_d = INFINITY;
    for (int b : nb[a]) {
      if (seeded[b] < 0) continue;
      const Vec3 d = position[b] - position[a];
      if (dot(d, d) < best_d) best_d = dot(d, d), best = b;
    }
    patch[a] = best >= 0 ? seeded[best] : patches++;
  }
  std::vector<std::vector<int>> members(patches);
  for (int a = 0; a < np; ++a) members[patch[a]].push_back(a);

  CoarseSpace cs;
  cs.aggregate.assign(solver_dofs, -1);
  cs.coarse_first.assign(1, 0);
  // P's rows as the patches give them (dof, first value), put in dof order at the end.
  std::vector<std::pair<int, int>> row_start;
  std::vector<double> values;
  std::vector<int> width_of(solver_dofs, 0);
  auto solver_dof = [&](int d) { return dof_map.empty() ? d : dof_map[d]; };
  constexpr int kModes = 9;
  for (int g = 0; g < patches; ++g) {
    const std::vector<int>& m = members[g];
    Vec3 xc{0, 0, 0}, nc{0, 0, 0};
    for (int a : m) xc = xc + position[a], nc = nc + normal[a];
    xc = (1.0 / static_cast<double>(m.size())) * xc;
    nc = normalized(nc);
    // Tangent frame of the patch: t1 along the coordinate axis least aligned with the normal.
    int axis = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(nc[c]) < std::abs(nc[axis])) axis = c;
    Vec3 e{0, 0, 0};
    e[axis] = 1;
    const Vec3 t1 = normalized(e - dot(e, nc) * nc), t2 = cross(nc, t1);
    // Rows of the patch's basis: the solver's dofs of its particles.
    std::vector<int> dofs;
    int nloc = 0;
    for (int a : m)
      for (int d = first[a]; d < first[a + 1]; ++d)
        if (solver_dof(d) >= 0) ++nloc;
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nloc, kModes);
    int row = 0;
    for (int a : m) {
      const Vec3 r = position[a] - xc;
      const double s = dot(r, t1), t = dot(r, t2);
      // Mode k: translation u and rotation vector w of particle a.
      std::array<Vec3, kModes> u{}, w{};
      for (int c = 0; c < 3; ++c) {
        Vec3 ec{0, 0, 0};
        ec[c] = 1;
        u[c] = ec, w[c] = Vec3{0, 0, 0};
        u[3 + c] = cross(ec, r), w[3 + c] = ec;
      }
      // Bending: w_n = f(s, t) along nc; zero shear: rotation (df/dt) t1 - (df/ds) t2.
      const double f[3] = {0.5 * s * s, s * t, 0.5 * t * t};
      const double fs[3] = {s, t, 0}, ft[3] = {0, s, t};
      for (int k = 0; k < 3; ++k) u[6 + k] = f[k] * nc, w[6 + k] = ft[k] * t1 - fs[k] * t2;
      for (int d = first[a]; d < first[a + 1]; ++d) {
        if (solver_dof(d) < 0) continue;
        const int local = d - first[a];
        for (int k = 0; k < kModes; ++k)
          B(row, k) = local < 3 ? u[k][local] : dot(w[k], rotation_basis[a][local - 3]);
        dofs.push_back(solver_dof(d));
        ++row;
      }
    }
    // Orthonormal basis of the modes' span (columns scaled first: translations are of order
    // one, rotations of the patch size, bending of its square).
    for (int k = 0; k < kModes; ++k) {
      const double c = B.col(k).norm();
      if (c > 0) B.col(k) /= c;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeThinU);
    const Eigen::VectorXd& sv = svd.singularValues();
    int rank = 0;
    while (rank < sv.size() && sv[rank] > 1e-8 * sv[0]) ++rank;
    if (rank == 0) continue;
    const int g_out = cs.aggregates();
    for (int i = 0; i < nloc; ++i) {
      cs.aggregate[dofs[i]] = g_out, width_of[dofs[i]] = rank;
      row_start.emplace_back(dofs[i], static_cast<int>(values.size()));
      for (int k = 0; k < rank; ++k) values.push_back(svd.matrixU()(i, k));
    }
    cs.coarse_first.push_back(cs.coarse_first.back() + rank);
  }
  cs.row_offset.assign(solver_dofs + 1, 0);
  for (int d = 0; d < solver_dofs; ++d) cs.row_offset[d + 1] = cs.row_offset[d] + width_of[d];
  cs.value.resize(values.size());
  for (const auto& [d, start] : row_start)
    std::copy(values.begin() + start, values.begin() + start + width_of[d],
              cs.value.begin() + cs.row_offset[d]);
  return cs;
}

}  // namespace shellsph::solve
