#include "core/geometry/mesh_discretise.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace shellsph::geometry {
namespace {

// A frame whose first tangent is global x projected on the tangent plane (global y where the
// normal is within about 30 degrees of x).
void frame(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 ref = std::abs(n[0]) < 0.866 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  t1 = normalized(ref - dot(ref, n) * n);
  t2 = cross(n, t1);
}

// The side of the square cell of the same area, but not below 3/4 of the longest side: a
// triangle split from a square cell of side h gives h, an equilateral triangle of side s gives
// 0.93 s, and a slender triangle is measured by its length so its supports still reach across.
double cell_side(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double area = 0.5 * norm(cross(b - a, c - a));
  const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
  return std::max(std::sqrt(2.0 * area), 0.75 * longest);
}

// Supports of a mesh (issue 18, docs/method.md "Supports follow the spacing in each
// direction"): H^2 of a triangle is (2/3) sum s s^T over its three sides (mls::element_spacing),
// a node takes the mean over its triangles, a stress point the barycentric mix of its corners'
// tensors (a smooth field: the supports do not jump from element to element). In the tangent
// plane the smaller eigenvalue is kept at least kMinAxisRatio^2 times the larger, so that a
// sliver triangle (or a node whose triangles are all slivers in one direction) still has a
// support that reaches across: the ellipse's axes are at most 1 / kMinAxisRatio to 1.
constexpr double kMinAxisRatio = 1.0 / 8;

mls::SpacingTensor bounded_anisotropy(const mls::SpacingTensor& t) {
  Eigen::Matrix3d m;
  m << t.m[0], t.m[3], t.m[4], t.m[3], t.m[1], t.m[5], t.m[4], t.m[5], t.m[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
  Eigen::Vector3d l = es.eigenvalues();  // ascending: l(0) ~ 0 across the surface
  l(1) = std::max(l(1), kMinAxisRatio * kMinAxisRatio * l(2));
  const Eigen::Matrix3d r = es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
  mls::SpacingTensor out;
  out.m = {r(0, 0), r(1, 1), r(2, 2), r(0, 1), r(0, 2), r(1, 2)};
  return out;
}

}  // namespace

Discretised discretise_mesh(const PreparedMesh& pm, double thickness, const DiscretisationSpec& d) {
  const TriangleMesh& mesh = pm.mesh;
  Discretised out;
  ShellModel& m = out.model;
  ParticleSet& P = m.particles;
  const std::size_t np = mesh.nodes.size();
  P.position = mesh.nodes;
  P.normal = pm.normals;
  P.tangent1.resize(np), P.tangent2.resize(np);
  P.area.assign(np, 0.0), P.thickness.assign(np, thickness), P.surface_coords.resize(np);
  for (std::size_t a = 0; a < np; ++a) {
    frame(P.normal[a], P.tangent1[a], P.tangent2[a]);
    P.surface_coords[a] = {P.position[a][0], P.position[a][1]};
  }

  // Nodal spacing: mean equivalent cell side of the node's triangles.
  std::vector<double> sum(np, 0.0);
  std::vector<int> count(np, 0);
  out.particle_spacing.assign(np, mls::SpacingTensor{});
  for (const auto& t : mesh.triangles) {
    const Vec3 &p0 = P.position[t[0]], &p1 = P.position[t[1]], &p2 = P.position[t[2]];
    const double h = cell_side(p0, p1, p2);
    const mls::SpacingTensor e = mls::element_spacing({p1 - p0, p2 - p1, p0 - p2});
    for (int k = 0; k < 3; ++k) sum[t[k]] += h, ++count[t[k]], out.particle_spacing[t[k]] += e;
  }
  out.particle_h.resize(np);
  for (std::size_t a = 0; a < np; ++a) {
    out.particle_h[a] = sum[a] / count[a];
    out.particle_spacing[a] = bounded_anisotropy(out.particle_spacing[a].scaled(1.0 / count[a]));
  }

  StressPointSet& Q = m.stress_points;
  const bool one_point = d.stress_points == StressPointLayout::CellCentres;
  for (std::size_t ti = 0; ti < mesh.triangles.size(); ++ti) {
    const auto& t = mesh.triangles[ti];
    const double area =
        0.5 * norm(cross(P.position[t[1]] - P.position[t[0]], P.position[t[2]] - P.position[t[0]]));
    for (int k = 0; k < 3; ++k) P.area[t[k]] += area / 3.0;
    m.triangles.push_back(t);
    auto add = [&](double l0, double l1, double l2, double w) {
      const double l[3] = {l0, l1, l2};
      Vec3 x{0, 0, 0}, n{0, 0, 0};
      double h = 0;
      mls::SpacingTensor H2;
      for (int k = 0; k < 3; ++k) {
        x = x + l[k] * P.position[t[k]];
        n = n + l[k] * P.normal[t[k]];
        h += l[k] * out.particle_h[t[k]];
        H2 += out.particle_spacing[t[k]].scaled(l[k]);
      }
      n = normalized(n);
      Vec3 t1, t2;
      frame(n, t1, t2);
      Q.position.push_back(x), Q.normal.push_back(n), Q.tangent1.push_back(t1),
          Q.tangent2.push_back(t2);
      Q.weight.push_back(w), Q.thickness.push_back(thickness);
      out.stress_h.push_back(h);
      out.stress_spacing.push_back(H2);
    };
    if (one_point) {
      add(1.0 / 3, 1.0 / 3, 1.0 / 3, area);
    } else {
      add(2.0 / 3, 1.0 / 6, 1.0 / 6, area / 3);
      add(1.0 / 6, 2.0 / 3, 1.0 / 6, area / 3);
      add(1.0 / 6, 1.0 / 6, 2.0 / 3, area / 3);
    }
  }

  for (const auto& [name, nodes] : pm.edges) {
    const bool closed = pm.edge_closed.at(name);
    auto& list = out.edge_nodes[name];
    const int n = static_cast<int>(nodes.size());
    for (int k = 0; k < n; ++k) {
      const int prev = k > 0 ? nodes[k - 1] : (closed ? nodes[n - 1] : nodes[k]);
      const int next = k < n - 1 ? nodes[k + 1] : (closed ? nodes[0] : nodes[k]);
      list.push_back({nodes[k], normalized(P.position[next] - P.position[prev])});
    }
    m.edges[name] = nodes;
  }
  // Named regions: the stress points of their triangles (region pressures, core/boundary/loads).
  const int per_triangle = one_point ? 1 : 3;
  for (const auto& [name, tris] : pm.regions) {
    auto& list = out.regions[name];
    m.regions[name] = tris;  // model.triangles are the mesh's triangles, in order
    for (int ti : tris)
      for (int k = 0; k < per_triangle; ++k) list.push_back(per_triangle * ti + k);
  }
  m.spacing = pm.mean_edge;
  m.flat = std::all_of(P.normal.begin(), P.normal.end(),
                       [&](const Vec3& n) { return norm(n - P.normal[0]) < 1e-9; });
  return out;
}

}  // namespace shellsph::geometry
