#include "core/simulation/particle_average.hpp"

#include <cmath>

namespace shellsph {
namespace {

// The in-plane rotation from a stress point's frame to a particle's: cos and sin of the angle
// of the stress point's tangent1 in the particle's (tangent1, tangent2), its projection on the
// particle's tangent plane normalised (the tangent planes of neighbours on a curved shell differ
// a little; both frames are right-handed about normals on the same side of the surface).
struct InPlaneRotation {
  double c = 1, s = 0;
  // A symmetric tensor (t11, t22, t12): R T R^T.
  Vec3 tensor(const Vec3& t) const {
    const double cc = c * c, ss = s * s, cs = c * s;
    return {cc * t[0] + ss * t[1] - 2 * cs * t[2], ss * t[0] + cc * t[1] + 2 * cs * t[2],
            cs * (t[0] - t[1]) + (cc - ss) * t[2]};
  }
  std::array<double, 2> vector(const std::array<double, 2>& v) const {
    return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
  }
};

InPlaneRotation rotation_into(const Vec3& sp_t1, const Vec3& p_t1, const Vec3& p_t2) {
  const double c = dot(sp_t1, p_t1), s = dot(sp_t1, p_t2), len = std::hypot(c, s);
  if (!(len > 1e-12)) return {};  // tangent1 along the particle's normal: no in-plane angle
  return {c / len, s / len};
}

}  // namespace

ParticleResultants average_to_particles(const shell::Tables& T, const ParticleSet& P,
                                        const StressPointSet& Q, const shell::Resultants& res) {
  const std::size_t n = P.size();
  ParticleResultants out;
  out.membrane.assign(n, {0, 0, 0}), out.moment.assign(n, {0, 0, 0}), out.shear.assign(n, {0, 0});
  std::vector<double> wsum(n, 0.0);
  for (std::size_t s = 0; s < T.weight.size(); ++s)
    for (int k = T.nb.offset[s]; k < T.nb.offset[s + 1]; ++k) {
      const std::size_t a = std::size_t(T.nb.index[k]);
      const double w = T.weight[s] * std::abs(T.N[k]);
      const InPlaneRotation r = rotation_into(Q.tangent1[s], P.tangent1[a], P.tangent2[a]);
      out.membrane[a] = out.membrane[a] + w * r.tensor(res.membrane[s]);
      out.moment[a] = out.moment[a] + w * r.tensor(res.moment[s]);
      const std::array<double, 2> q = r.vector(res.shear[s]);
      out.shear[a][0] += w * q[0], out.shear[a][1] += w * q[1];
      wsum[a] += w;
    }
  for (std::size_t a = 0; a < n; ++a) {
    const double inv = wsum[a] > 0 ? 1.0 / wsum[a] : 0.0;
    out.membrane[a] = inv * out.membrane[a], out.moment[a] = inv * out.moment[a];
    out.shear[a][0] *= inv, out.shear[a][1] *= inv;
  }
  return out;
}

}  // namespace shellsph
