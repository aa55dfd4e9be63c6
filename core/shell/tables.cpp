#include "core/shell/tables.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

#include "core/model/errors.hpp"
#include "core/neighbors/search.hpp"

namespace shellsph::shell {

double default_support_factor(int mls_order) {
  static const double f[] = {
      2.0, 2.0, 2.6, 3.2,
      4.3};  // 4.3: the corner Gauss point of a square patch keeps a full fifth column
  return f[std::clamp(mls_order, 0, 4)];
}

PointShape shape_at(const ParticleSet& P, const std::vector<int>& nbrs, const Vec3& where,
                    const Vec3& t1, const Vec3& t2, const mls::Support& support, int order,
                    const std::string& name) {
  std::vector<mls::Point2> y(nbrs.size());
  for (std::size_t k = 0; k < nbrs.size(); ++k) {
    const Vec3 r = P.position[nbrs[k]] - where;
    y[k] = {dot(r, t1), dot(r, t2)};
  }
  mls::Settings ms;
  ms.order = order;
  const mls::ShapeValues v = mls::evaluate(y, support, ms, name);
  return {nbrs, v.n, v.dx, v.dy, v.condition};
}

namespace {
// "stress point q (x, y, z)", for messages.
std::string stress_point_name(const StressPointSet& Q, int q) {
  std::ostringstream name;
  name << "stress point " << q << " (" << Q.position[q][0] << ", " << Q.position[q][1] << ", "
       << Q.position[q][2] << ")";
  return name.str();
}
}  // namespace

mls::Support stress_point_support(const geometry::Discretised& disc, int q, double factor) {
  const StressPointSet& Q = disc.model.stress_points;
  if (disc.stress_spacing.empty()) return mls::isotropic_support(factor * disc.stress_h[q]);
  return mls::support_of(disc.stress_spacing[q], Q.tangent1[q], Q.tangent2[q], factor);
}

mls::Support particle_support_in(const geometry::Discretised& disc, int a, const Vec3& t1,
                                 const Vec3& t2, double factor) {
  if (disc.particle_spacing.empty()) return mls::isotropic_support(factor * disc.particle_h[a]);
  return mls::support_of(disc.particle_spacing[a], t1, t2, factor);
}

mls::Support particle_support(const geometry::Discretised& disc, int a, double factor) {
  const ParticleSet& P = disc.model.particles;
  return particle_support_in(disc, a, P.tangent1[a], P.tangent2[a], factor);
}

NeighbourList support_search(const std::vector<Vec3>& particles, const std::vector<Vec3>& where,
                             const std::vector<Vec3>& t1, const std::vector<Vec3>& t2,
                             const std::vector<mls::Support>& supports) {
  std::vector<double> reach(where.size());
  for (std::size_t q = 0; q < where.size(); ++q) reach[q] = supports[q].reach;
  const NeighbourList ball = neighbors::search(particles, where, reach);
  NeighbourList out;
  out.offset.assign(where.size() + 1, 0);
  out.index.reserve(ball.index.size());
  for (std::size_t q = 0; q < where.size(); ++q) {
    for (int k = ball.offset[q]; k < ball.offset[q + 1]; ++k) {
      const Vec3 r = particles[ball.index[k]] - where[q];
      if (supports[q].r({dot(r, t1[q]), dot(r, t2[q])}) <= 1.0) out.index.push_back(ball.index[k]);
    }
    out.offset[q + 1] = static_cast<int>(out.index.size());
  }
  return out;
}

void drop_across_cut(NeighbourList& nb, const std::vector<double>& query_u,
                     const geometry::Discretised& disc) {
  if (disc.cut_range <= 0) return;
  std::size_t kept = 0;
  int begin = 0;
  for (std::size_t q = 0; q + 1 < nb.offset.size(); ++q) {
    const int end = nb.offset[q + 1];
    for (int k = begin; k < end; ++k)
      if (!geometry::across_cut(disc, query_u[q], nb.index[k])) nb.index[kept++] = nb.index[k];
    begin = end;
    nb.offset[q + 1] = static_cast<int>(kept);
  }
  nb.index.resize(kept);
}

NeighbourList slots_of_particles(const NeighbourList& nb, std::size_t particles) {
  NeighbourList out;
  out.offset.assign(particles + 1, 0);
  for (int idx : nb.index) ++out.offset[idx + 1];
  for (std::size_t a = 0; a < particles; ++a) out.offset[a + 1] += out.offset[a];
  out.index.resize(nb.index.size());
  std::vector<int> fill(out.offset.begin(), out.offset.end() - 1);
  for (std::size_t k = 0; k < nb.index.size(); ++k)
    out.index[fill[nb.index[k]]++] = static_cast<int>(k);
  return out;
}

Tables build_tables(const geometry::Discretised& disc, const MaterialSpec& mat,
                    const TableSettings& s) {
  const ParticleSet& P = disc.model.particles;
  const StressPointSet& Q = disc.model.stress_points;
  const int ns = static_cast<int>(Q.size());
  std::vector<mls::Support> support(ns);
  for (int q = 0; q < ns; ++q) support[q] = stress_point_support(disc, q, s.support_factor);
  Tables t;
  t.nb = support_search(P.position, Q.position, Q.tangent1, Q.tangent2, support);
  drop_across_cut(t.nb, disc.stress_u, disc);
  const std::size_t slots = t.nb.index.size();
  t.N.resize(slots), t.N1.resize(slots), t.N2.resize(slots);
  t.A1.resize(ns), t.A2.resize(ns), t.D.resize(ns), t.D1.resize(ns), t.D2.resize(ns);
  t.reference_curvature = !disc.model.flat;  // a flat model has D_alpha = 0 exactly
  // The stress points' shape functions one by one on the OpenMP team: each writes only its own
  // slots, and the first stress point (in order) whose moment matrix is singular is reported,
  // whatever the team, so the tables and the message are the same for any number of threads.
  int failed = ns;
  std::exception_ptr failure;
  double cmin = INFINITY, cmax = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(min : cmin) reduction(max : cmax)
  for (int q = 0; q < ns; ++q) {
    const std::vector<int> nbrs(t.nb.index.begin() + t.nb.offset[q],
                                t.nb.index.begin() + t.nb.offset[q + 1]);
    PointShape sh;
    try {
      sh = shape_at(P, nbrs, Q.position[q], Q.tangent1[q], Q.tangent2[q], support[q], s.mls_order,
                    std::string());  // named below, and only if it fails
    } catch (...) {
#pragma omp critical(shellsph_build_tables_failure)
      if (q < failed) failed = q, failure = std::current_exception();
      continue;
    }
    cmin = std::min(cmin, sh.condition);
    cmax = std::max(cmax, sh.condition);
    Vec3 A1{0, 0, 0}, A2{0, 0, 0}, D{0, 0, 0}, D1{0, 0, 0}, D2{0, 0, 0};
    for (std::size_t k = 0; k < nbrs.size(); ++k) {
      const std::size_t slot = t.nb.offset[q] + k;
      t.N[slot] = sh.N[k], t.N1[slot] = sh.N1[k], t.N2[slot] = sh.N2[k];
      A1 = A1 + sh.N1[k] * P.position[nbrs[k]], A2 = A2 + sh.N2[k] * P.position[nbrs[k]];
      D = D + sh.N[k] * P.normal[nbrs[k]];
      if (t.reference_curvature)
        D1 = D1 + sh.N1[k] * P.normal[nbrs[k]], D2 = D2 + sh.N2[k] * P.normal[nbrs[k]];
    }
    t.A1[q] = A1, t.A2[q] = A2, t.D[q] = D, t.D1[q] = D1, t.D2[q] = D2;
  }
  if (failure) {
    try {
      const std::vector<int> nbrs(t.nb.index.begin() + t.nb.offset[failed],
                                  t.nb.index.begin() + t.nb.offset[failed + 1]);
      shape_at(P, nbrs, Q.position[failed], Q.tangent1[failed], Q.tangent2[failed], support[failed],
               s.mls_order, stress_point_name(Q, failed));  // the same failure
      std::rethrow_exception(failure);
    } catch (const InputError& e) {
      std::ostringstream msg;
      msg << "support factor " << s.support_factor << " (radius " << support[failed].reach
          << " m) is too small for MLS order " << s.mls_order << ": " << e.what()
          << "; allowed: a support factor giving a regular moment matrix"
          << " everywhere, e.g. the default " << default_support_factor(s.mls_order);
      throw InputError("discretisation.support_factor", msg.str());
    }
  }
  t.min_condition = cmin, t.max_condition = cmax;
  // Material constants (eq. 25-26).
  const double E = mat.youngs_modulus, nu = mat.poisson_ratio, G = E / (2 * (1 + nu));
  t.weight = Q.weight;
  t.Cm.resize(ns), t.Cb.resize(ns), t.Cs.resize(ns), t.nu.assign(ns, nu);
  for (int q = 0; q < ns; ++q) {
    const double h = Q.thickness[q];
    t.Cm[q] = E * h / (1 - nu * nu);
    t.Cb[q] = E * h * h * h / (12 * (1 - nu * nu));
    const double hs = disc.stress_h[q];  // shear stabilisation (case.hpp): d^2 / (d^2 + alpha h^2)
    t.Cs[q] = mat.shear_factor * G * h * (h * h / (h * h + s.shear_stabilization * hs * hs));
  }
  const int np = static_cast<int>(P.size());
  t.slots_of_particle = slots_of_particles(t.nb, P.size());
  for (int a = 0; a < np; ++a)
    require(
        t.slots_of_particle.count(a) > 0, "discretisation.support_factor",
        "particle " + std::to_string(a) + " supports no stress point: increase the support factor");
  return t;
}

}  // namespace shellsph::shell
