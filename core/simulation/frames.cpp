// Saved states: displacements, rotations, and stress resultants averaged to the particles.
#include <algorithm>
#include <cmath>

#include "core/simulation/particle_average.hpp"
#include "core/simulation/solver.hpp"

namespace shellsph {
namespace {

double von_mises(double s11, double s22, double s12, double t1 = 0, double t2 = 0) {
  return std::sqrt(
      std::max(0.0, s11 * s11 - s11 * s22 + s22 * s22 + 3 * (s12 * s12 + t1 * t1 + t2 * t2)));
}

}  // namespace

Frame Solver::snapshot() const {
  Frame fr;
  fr.time = t_;
  fr.step = steps_;
  // Displacements and rotations of the MLS field at the particles (not the particle parameters).
  fr.displacement.resize(n_), fr.rotation.resize(n_);
  for (std::size_t a = 0; a < n_; ++a) {
    fr.displacement[a] = field_displacement(static_cast<int>(a));
    fr.rotation[a] = field_rotation(static_cast<int>(a));
  }
  // Linear kinematics at rest (the first frame of a linear run): every strain, so every
  // resultant and stress, is zero (the linear measures vanish with u and theta; no load acts
  // through an initial strain), and the kernel pass and the averaging are skipped.
  const auto zero = [](const Vec3& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; };
  if (linear_ && std::all_of(u_.begin(), u_.end(), zero) &&
      std::all_of(theta_.begin(), theta_.end(), zero)) {
    fr.membrane.assign(n_, {0, 0, 0}), fr.moment.assign(n_, {0, 0, 0});
    fr.shear.assign(n_, {0, 0});
    fr.von_mises_top.assign(n_, 0), fr.von_mises_mid.assign(n_, 0);
    fr.von_mises_bottom.assign(n_, 0);
    return fr;
  }
  // Resultants at the stress points, averaged to the particles in each particle's frame
  // (particle_average.hpp).
  shell::Resultants res;
  shell::Forces tmp;
  std::vector<Vec3> x(n_), d(n_);
  const ParticleSet& P = s_.disc.model.particles;
  for (std::size_t a = 0; a < n_; ++a) {
    x[a] = linear_ ? u_[a] : P.position[a] + u_[a];
    d[a] = linear_ ? cross(theta_[a], P.normal[a]) : dir_[a];
  }
  s_.kernel->compute(linear_ ? shell::Kinematics::Linear : shell::Kinematics::Nonlinear, x, d, 0, 0,
                     tmp, &res);
  ParticleResultants avg =
      average_to_particles(s_.kernel->tables(), P, s_.disc.model.stress_points, res);
  fr.membrane = std::move(avg.membrane), fr.moment = std::move(avg.moment);
  fr.shear = std::move(avg.shear);
  fr.von_mises_top.resize(n_), fr.von_mises_mid.resize(n_), fr.von_mises_bottom.resize(n_);
  for (std::size_t a = 0; a < n_; ++a) {
    const double h = P.thickness[a];
    const Vec3 sm = (1.0 / h) * fr.membrane[a], sb = (6.0 / (h * h)) * fr.moment[a];
    // top = +h/2 along the normal: bending stress 12 m z / h^3 = +6 m / h^2
    fr.von_mises_top[a] = von_mises(sm[0] + sb[0], sm[1] + sb[1], sm[2] + sb[2]);
    fr.von_mises_bottom[a] = von_mises(sm[0] - sb[0], sm[1] - sb[1], sm[2] - sb[2]);
    fr.von_mises_mid[a] =
        von_mises(sm[0], sm[1], sm[2], 1.5 * fr.shear[a][0] / h, 1.5 * fr.shear[a][1] / h);
  }
  return fr;
}

}  // namespace shellsph
