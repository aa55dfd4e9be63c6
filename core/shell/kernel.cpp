#include "core/shell/kernel.hpp"

#include <numeric>

#include "core/model/clones.hpp"

namespace shellsph::shell {
namespace {

struct Measures {
  double E11, E22, E12, K11, K22, K12, G1, G2;
};

// Nonlinear Green-Lagrange measures (eq. 22), membrane terms exact, shear/bending first order
// in the director as the paper keeps them.
inline Measures nonlinear_measures(const Vec3& a1, const Vec3& a2, const Vec3& b, const Vec3& b1,
                                   const Vec3& b2, const Tables& t, int s) {
  const Vec3 &A1 = t.A1[s], &A2 = t.A2[s], &D = t.D[s], &D1 = t.D1[s], &D2 = t.D2[s];
  return {0.5 * (dot(a1, a1) - dot(A1, A1)),
          0.5 * (dot(a2, a2) - dot(A2, A2)),
          0.5 * (dot(a1, a2) - dot(A1, A2)),
          dot(a1, b1) - dot(A1, D1),
          dot(a2, b2) - dot(A2, D2),
          0.5 * (dot(a1, b2) + dot(a2, b1) - dot(A1, D2) - dot(A2, D1)),
          dot(a1, b) - dot(A1, D),
          dot(a2, b) - dot(A2, D)};
}

// Linearised measures: u1, u2 = displacement derivatives; c, c1, c2 = director increment.
inline Measures linear_measures(const Vec3& u1, const Vec3& u2, const Vec3& c, const Vec3& c1,
                                const Vec3& c2, const Tables& t, int s) {
  const Vec3 &A1 = t.A1[s], &A2 = t.A2[s], &D = t.D[s], &D1 = t.D1[s], &D2 = t.D2[s];
  return {dot(A1, u1),
          dot(A2, u2),
          0.5 * (dot(A1, u2) + dot(A2, u1)),
          dot(A1, c1) + dot(u1, D1),
          dot(A2, c2) + dot(u2, D2),
          0.5 * (dot(A1, c2) + dot(A2, c1) + dot(u1, D2) + dot(u2, D1)),
          dot(A1, c) + dot(u1, D),
          dot(A2, c) + dot(u2, D)};
}

}  // namespace

Kernel::Kernel(Tables tables, std::size_t particles) : t_(std::move(tables)), np_(particles) {
  const NeighbourList& sop = t_.slots_of_particle;
  const std::size_t pairs = sop.index.size();
  // Stress point of each pair (slot) in the stress-point-major order of t_.nb.
  std::vector<int> sp_of_slot(pairs);
  for (std::size_t s = 0; s + 1 < t_.nb.offset.size(); ++s)
    for (int k = t_.nb.offset[s]; k < t_.nb.offset[s + 1]; ++k) sp_of_slot[k] = static_cast<int>(s);
  gather_.sp.resize(pairs), gather_.nw.resize(pairs), gather_.n1w.resize(pairs),
      gather_.n2w.resize(pairs);
  gather_.n.resize(pairs);
  for (std::size_t j = 0; j < pairs; ++j) {
    const int k = sop.index[j], s = sp_of_slot[k];
    const double w = t_.weight[s];
    gather_.sp[j] = s;
    gather_.nw[j] = t_.N[k] * w, gather_.n1w[j] = t_.N1[k] * w, gather_.n2w[j] = t_.N2[k] * w;
    gather_.n[j] = t_.N[k];
  }
  sv_.assign(t_.weight.size(), StressVectors{});  // the padding lanes stay 0
  sp_energy_.resize(t_.weight.size());
  xd_.assign(2 * np_, V4{});
}

namespace {
template <class T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
std::size_t bytes_of(const NeighbourList& l) {
  return bytes_of(l.offset) + bytes_of(l.index);
}
}  // namespace

std::size_t Kernel::memory_bytes() const {
  return bytes_of(t_.nb) + bytes_of(t_.N) + bytes_of(t_.N1) + bytes_of(t_.N2) + bytes_of(t_.A1) +
         bytes_of(t_.A2) + bytes_of(t_.D) + bytes_of(t_.D1) + bytes_of(t_.D2) +
         bytes_of(t_.weight) + bytes_of(t_.Cm) + bytes_of(t_.Cb) + bytes_of(t_.Cs) +
         bytes_of(t_.nu) + bytes_of(t_.slots_of_particle) + bytes_of(gather_.sp) +
         bytes_of(gather_.nw) + bytes_of(gather_.n1w) + bytes_of(gather_.n2w) +
         bytes_of(gather_.n) + bytes_of(sv_) + bytes_of(sp_energy_) + bytes_of(xd_);
}

// Read or written once per call: the padded copy of x and d (written, then read), index, N,
// N_,1, N_,2 per pair, the reference vectors and constants per stress point, the stress vectors
// and energy (written); the particle pass reads the gather table (index and four factors) and
// the stress vectors again (counted once more, as if they were not in cache).
std::size_t Kernel::streamed_bytes() const {
  const std::size_t pairs = t_.nb.index.size(), ns = t_.weight.size();
  const std::size_t per_pair =
      (sizeof(int) + 3 * sizeof(double)) + (sizeof(int) + 4 * sizeof(double));
  const std::size_t per_sp = 20 * sizeof(double) + 2 * sizeof(StressVectors) + sizeof(double);
  return pairs * per_pair + ns * per_sp + xd_.size() * 2 * sizeof(V4);
}

template <bool Linear, bool Pressure>
SHELLSPH_CLONES void Kernel::stress_point_pass(double p_follower, double p_fixed, Resultants* res) {
  const int ns = static_cast<int>(t_.weight.size());
  const int* idx = t_.nb.index.data();
  const double *N = t_.N.data(), *N1 = t_.N1.data(), *N2 = t_.N2.data();
  const V4* xd = xd_.data();
#pragma omp for schedule(static)
  for (int s = 0; s < ns; ++s) {
    const int k0 = t_.nb.offset[s], k1 = t_.nb.offset[s + 1];
    V4 a1{}, a2{}, b{}, b1{}, b2{};
    for (int k = k0; k < k1; ++k) {
      const V4 &xk = xd[2 * idx[k]], &dk = xd[2 * idx[k] + 1];
      const double n = N[k], n1 = N1[k], n2 = N2[k];
      for (int i = 0; i < 4; ++i) {
        a1.v[i] += n1 * xk.v[i], a2.v[i] += n2 * xk.v[i];
        b.v[i] += n * dk.v[i], b1.v[i] += n1 * dk.v[i], b2.v[i] += n2 * dk.v[i];
      }
    }
    stress_vectors<Linear, Pressure>(s, vec3(a1), vec3(a2), vec3(b), vec3(b1), vec3(b2), p_follower,
                                     p_fixed, res);
  }
}

template <bool Linear, bool Pressure>
inline void Kernel::stress_vectors(int s, const Vec3& a1, const Vec3& a2, const Vec3& b,
                                   const Vec3& b1, const Vec3& b2, double p_follower,
                                   double p_fixed, Resultants* res) {
  const Measures e = Linear ? linear_measures(a1, a2, b, b1, b2, t_, s)
                            : nonlinear_measures(a1, a2, b, b1, b2, t_, s);
  const double nu = t_.nu[s], cm = t_.Cm[s], cb = t_.Cb[s], cs = t_.Cs[s];
  const double n11 = cm * (e.E11 + nu * e.E22), n22 = cm * (e.E22 + nu * e.E11),
               n12 = cm * (1 - nu) * e.E12;
  const double m11 = cb * (e.K11 + nu * e.K22), m22 = cb * (e.K22 + nu * e.K11),
               m12 = cb * (1 - nu) * e.K12;
  const double q1 = cs * e.G1, q2 = cs * e.G2;
  const double w = t_.weight[s];
  sp_energy_[s] = 0.5 * w *
                  (n11 * e.E11 + n22 * e.E22 + 2 * n12 * e.E12 + m11 * e.K11 + m22 * e.K22 +
                   2 * m12 * e.K12 + q1 * e.G1 + q2 * e.G2);
  if (res) {
    res->membrane[s] = {n11, n22, n12}, res->moment[s] = {m11, m22, m12}, res->shear[s] = {q1, q2};
    res->energy[s] = sp_energy_[s];
  }
  // Work-conjugate vectors: in the linear option the forces act through the reference basis.
  const Vec3& c1 = Linear ? t_.A1[s] : a1;
  const Vec3& c2 = Linear ? t_.A2[s] : a2;
  const Vec3& cd = Linear ? t_.D[s] : b;
  const Vec3& cd1 = Linear ? t_.D1[s] : b1;
  const Vec3& cd2 = Linear ? t_.D2[s] : b2;
  StressVectors& v = sv_[s];
  set(v.P1, n11 * c1 + n12 * c2 + m11 * cd1 + m12 * cd2 + q1 * cd);
  set(v.P2, n12 * c1 + n22 * c2 + m12 * cd1 + m22 * cd2 + q2 * cd);
  set(v.B1, m11 * c1 + m12 * c2), set(v.B2, m12 * c1 + m22 * c2), set(v.C, q1 * c1 + q2 * c2);
  if (Pressure) {
    const Vec3 ref_area = cross(t_.A1[s], t_.A2[s]);
    set(v.pv, Linear ? (-(p_follower + p_fixed) * w) * ref_area
                     : (-p_follower * w) * cross(a1, a2) + (-p_fixed * w) * ref_area);
  }
}

// Per particle, in increasing pair order: the same sums, in the same order, for any number
// of threads (no scatter, no atomics).
template <bool Pressure>
SHELLSPH_CLONES void Kernel::particle_pass(Forces& out) const {
  const int np = static_cast<int>(np_);
  const int* off = t_.slots_of_particle.offset.data();
  const int* sp = gather_.sp.data();
  const double *nw = gather_.nw.data(), *n1w = gather_.n1w.data(), *n2w = gather_.n2w.data(),
               *n = gather_.n.data();
  const StressVectors* sv = sv_.data();
#pragma omp for schedule(static)
  for (int a = 0; a < np; ++a) {
    V4 f{}, g{}, p{};
    for (int j = off[a]; j < off[a + 1]; ++j) {
      const StressVectors& v = sv[sp[j]];
      const double c1 = n1w[j], c2 = n2w[j], c = nw[j], cp = n[j];
      for (int i = 0; i < 4; ++i) {
        f.v[i] = f.v[i] + (c1 * v.P1.v[i] + c2 * v.P2.v[i]);
        g.v[i] = g.v[i] + (c1 * v.B1.v[i] + c2 * v.B2.v[i] + c * v.C.v[i]);
        if (Pressure) p.v[i] = p.v[i] + cp * v.pv.v[i];
      }
    }
    out.f[a] = vec3(f), out.g[a] = vec3(g), out.pressure[a] = vec3(p);
  }
}

void Kernel::compute(Kinematics kin, const std::vector<Vec3>& x, const std::vector<Vec3>& d,
                     double pressure_follower, double pressure_fixed, Forces& out,
                     Resultants* res) {
  const std::size_t ns = t_.weight.size();
  if (res) {
    res->membrane.resize(ns), res->moment.resize(ns), res->shear.resize(ns), res->energy.resize(ns);
  }
  out.f.resize(np_), out.g.resize(np_), out.pressure.resize(np_);
  const bool linear = kin == Kinematics::Linear;
  const bool pressure = pressure_follower != 0 || pressure_fixed != 0;
  const double pf = pressure_follower, px = pressure_fixed;
  for (std::size_t a = 0; a < np_; ++a) set(xd_[2 * a], x[a]), set(xd_[2 * a + 1], d[a]);
    // One team for both passes: the implicit barrier of the first loop is the only wait.
#pragma omp parallel
  {
    if (linear)
      pressure ? stress_point_pass<true, true>(pf, px, res)
               : stress_point_pass<true, false>(pf, px, res);
    else
      pressure ? stress_point_pass<false, true>(pf, px, res)
               : stress_point_pass<false, false>(pf, px, res);
    pressure ? particle_pass<true>(out) : particle_pass<false>(out);
  }
  out.strain_energy = std::accumulate(sp_energy_.begin(), sp_energy_.end(), 0.0);
}

}  // namespace shellsph::shell
