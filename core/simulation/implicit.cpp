// Implicit static solution of the same SPH discretisation: Newton iterations on
// R(q) = f_ext - f_int = 0 with load steps.
//
// Both options share the SPD machinery of core/solve/: the tangent assembled from the stress
// points' local matrices in parallel and deterministically (assembly.hpp), the support rows
// (MLS field constraints, field_constraints.hpp) imposed by master-slave elimination or an
// augmented Lagrangian (constrained.hpp), CHOLMOD's supernodal Cholesky with METIS nested
// dissection, or preconditioned CG when the factor does not fit (spd_solver.hpp).
// Linear option: the exact stiffness K = sum_s w_s B_s^T D_s B_s of the linear kernel.
// Nonlinear option: the exact consistent tangent of the kernel (material and geometric parts,
// linearised director update: nonlinear_local), Newton (full steps, halved only on a non-finite
// state), and automatic load stepping (an increment that fails is halved, a fast one lets the next
// grow).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/model/clones.hpp"
#include "core/model/value_range.hpp"
#include "core/shell/rotation.hpp"
#include "core/simulation/solver.hpp"
#include "core/solve/constrained.hpp"

namespace shellsph {
namespace {

// k = C^T C for C of 8 rows and n columns given by its rows (c + r * n), k column-major n x n:
// the upper triangle column by column, the lower one left zero. Three builds of one loop: with
// AVX2 and FMA where the processor has both (each entry a chain of fused multiply-adds: 18.0 M
// to 12.2 M instructions on the roof at 0.6 m), otherwise cloned for AVX2 and the baseline with
// the same operations in the same order (no FMA), so that those two give the same bits. (The
// FMA build agrees with them to round-off, as the envelope module does with the core: on one
// machine a run is the same bits for any number of threads.)
template <bool kFused>
__attribute__((always_inline)) inline void product_loop(const double* c, int n, double* k) {
  const double *c0 = c, *c1 = c + n, *c2 = c + 2 * n, *c3 = c + 3 * n, *c4 = c + 4 * n,
               *c5 = c + 5 * n, *c6 = c + 6 * n, *c7 = c + 7 * n;
  for (int j = 0; j < n; ++j) {
    const double a0 = c0[j], a1 = c1[j], a2 = c2[j], a3 = c3[j], a4 = c4[j], a5 = c5[j], a6 = c6[j],
                 a7 = c7[j];
    double* col = k + static_cast<std::ptrdiff_t>(j) * n;
    for (int i = 0; i <= j; ++i)
      col[i] = kFused ? __builtin_fma(
                            c0[i], a0,
                            __builtin_fma(
                                c1[i], a1,
                                __builtin_fma(
                                    c2[i], a2,
                                    __builtin_fma(
                                        c3[i], a3,
                                        __builtin_fma(
                                            c4[i], a4,
                                            __builtin_fma(c5[i], a5,
                                                          __builtin_fma(c6[i], a6, c7[i] * a7)))))))
                      : ((c0[i] * a0 + c1[i] * a1) + (c2[i] * a2 + c3[i] * a3)) +
                            ((c4[i] * a4 + c5[i] * a5) + (c6[i] * a6 + c7[i] * a7));
  }
  for (int j = 0; j < n; ++j) {  // the lower triangle zero (LocalMatrix reads the upper one)
    double* col = k + static_cast<std::ptrdiff_t>(j) * n;
    for (int i = j + 1; i < n; ++i) col[i] = 0;
  }
}

SHELLSPH_CLONES void product_plain(const double* c, int n, double* k) {
  product_loop<false>(c, n, k);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target("avx2,fma"))) void product_fused(const double* c, int n, double* k) {
  product_loop<true>(c, n, k);
}
#endif

void product_columns(const double* c, int n, double* k) {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  static const bool fused = cpu_has_avx2_fma();
  if (fused) return product_fused(c, n, k);
#endif
  product_plain(c, n, k);
}

// k = B^T D B for the strain vector (E11, E22, 2E12, K11, K22, 2K12, G1, G2) and the isotropic
// D = diag(cm P, cb P, cs, cs), P = [1 nu 0; nu 1 0; 0 0 (1 - nu) / 2]. Written D = L L^T (per
// block L^T = sqrt(c) [1 nu 0; 0 sqrt(1 - nu^2) 0; 0 0 sqrt((1 - nu) / 2)]), k = C^T C with
// C = L^T B, of which only the upper triangle is multiplied (LocalMatrix reads no more): half
// the multiplications of B^T (D B), the stress points' largest cost in the assembly
// (product_columns). Where D has no such factor (a negative modulus or weight, |nu| >= 1) the
// product is formed directly.
void material_product(const Eigen::Matrix<double, 8, Eigen::Dynamic>& B, double cm, double cb,
                      double cs, double nu, Eigen::MatrixXd& k) {
  const int n = static_cast<int>(B.cols());
  if (!(cm >= 0 && cb >= 0 && cs >= 0 && nu > -1 && nu < 1)) {
    Eigen::Matrix<double, 8, 8> Dm = Eigen::Matrix<double, 8, 8>::Zero();
    for (int blk = 0; blk < 2; ++blk) {
      const double c = blk == 0 ? cm : cb;
      const int o = 3 * blk;
      Dm(o, o) = Dm(o + 1, o + 1) = c, Dm(o, o + 1) = Dm(o + 1, o) = c * nu,
            Dm(o + 2, o + 2) = c * (1 - nu) / 2;
    }
    Dm(6, 6) = Dm(7, 7) = cs;
    k.noalias() = B.transpose() * (Dm * B);
    return;
  }
  // C^T stored by its eight columns (ct + r * n: row r of C), so that column j of k's upper
  // triangle, k(i, j) = sum_r C(r, i) C(r, j) for i <= j, is one pass over i of eight
  // contiguous streams (vectorised over i; product_columns).
  thread_local std::vector<double> ct;
  ct.resize(8 * static_cast<std::size_t>(n));
  const double s = std::sqrt(1 - nu * nu), t = std::sqrt((1 - nu) / 2);
  for (int blk = 0; blk < 2; ++blk) {
    const double r = std::sqrt(blk == 0 ? cm : cb);
    const int o = 3 * blk;
    double *c0 = ct.data() + o * n, *c1 = c0 + n, *c2 = c1 + n;
    for (int i = 0; i < n; ++i)
      c0[i] = r * (B(o, i) + nu * B(o + 1, i)), c1[i] = (r * s) * B(o + 1, i),
      c2[i] = (r * t) * B(o + 2, i);
  }
  const double q = std::sqrt(cs);
  for (int i = 0; i < n; ++i) ct[6 * n + i] = q * B(6, i), ct[7 * n + i] = q * B(7, i);
  k.resize(n, n);
  product_columns(ct.data(), n, k.data());
}

// Exact stiffness of the linear kernel at stress point s, k = w_s B_s^T D_s B_s on the full
// dofs of its support particles (3 translations, then nrot rotations each), with the strain
// vector (E11, E22, 2E12, K11, K22, 2K12, G1, G2) of kernel.cpp's linear measures. Rotation DOF
// i of particle k turns the normal about rb[k][i]: director increment r_ki = rb[k][i] x D_k.
void linear_local(const shell::Tables& T, const ParticleSet& P,
                  const std::vector<std::array<Vec3, 2>>& rb, const std::vector<int>& nrot, int s,
                  Eigen::MatrixXd& k) {
  const int k0 = T.nb.offset[s], k1 = T.nb.offset[s + 1];
  int ncol = 0;
  for (int q = k0; q < k1; ++q) ncol += 3 + nrot[T.nb.index[q]];
  Eigen::Matrix<double, 8, Eigen::Dynamic> B =
      Eigen::Matrix<double, 8, Eigen::Dynamic>::Zero(8, ncol);
  const Vec3 &A1 = T.A1[s], &A2 = T.A2[s], &D = T.D[s], &D1 = T.D1[s], &D2 = T.D2[s];
  int col = 0;
  for (int q = k0; q < k1; ++q) {
    const int j = T.nb.index[q];
    const double n = T.N[q], n1 = T.N1[q], n2 = T.N2[q];
    for (int c = 0; c < 3; ++c, ++col) {
      B(0, col) = n1 * A1[c], B(1, col) = n2 * A2[c], B(2, col) = n2 * A1[c] + n1 * A2[c];
      B(3, col) = n1 * D1[c], B(4, col) = n2 * D2[c], B(5, col) = n1 * D2[c] + n2 * D1[c];
      B(6, col) = n1 * D[c], B(7, col) = n2 * D[c];
    }
    for (int i = 0; i < nrot[j]; ++i, ++col) {
      const Vec3 r = cross(rb[j][i], P.normal[j]);
      B(3, col) = n1 * dot(A1, r), B(4, col) = n2 * dot(A2, r),
           B(5, col) = n2 * dot(A1, r) + n1 * dot(A2, r);
      B(6, col) = n * dot(A1, r), B(7, col) = n * dot(A2, r);
    }
  }
  material_product(B, T.Cm[s] * T.weight[s], T.Cb[s] * T.weight[s], T.Cs[s] * T.weight[s], T.nu[s],
                   k);
}

// Exact tangent of the nonlinear kernel at stress point s (consistent with kernel.cpp's
// Green-Lagrange measures and its forces f = dW/dx, g = dW/dd): k = B^T (w D) B + G on the
// full dofs of the support particles, B the variation of the strain vector
// (E11, E22, 2E12, K11, K22, 2K12, G1, G2) at the current a_alpha, b, b_alpha, and G the
// second variation weighted by the resultants. A rotation dof i of particle j turns its
// director about rb[j][i] (Rodrigues, as the Newton update does): first variation
// t = rb x d, second variation -d delta_il (rb orthonormal and perpendicular to d), so the
// director part of G is -(v_j . d_j) I with v_j this stress point's share of g_j. A follower
// pressure adds the symmetric part of its load stiffness.
void nonlinear_local(const shell::Tables& T, const std::vector<Vec3>& x, const std::vector<Vec3>& d,
                     const std::vector<std::array<Vec3, 2>>& rb, const std::vector<int>& nrot,
                     double p_follow, int s, Eigen::MatrixXd& k) {
  const int k0 = T.nb.offset[s], k1 = T.nb.offset[s + 1], np = k1 - k0;
  Vec3 a1{0, 0, 0}, a2{0, 0, 0}, b{0, 0, 0}, b1{0, 0, 0}, b2{0, 0, 0};
  for (int q = k0; q < k1; ++q) {
    const int j = T.nb.index[q];
    a1 = a1 + T.N1[q] * x[j], a2 = a2 + T.N2[q] * x[j];
    b = b + T.N[q] * d[j], b1 = b1 + T.N1[q] * d[j], b2 = b2 + T.N2[q] * d[j];
  }
  const Vec3 &A1 = T.A1[s], &A2 = T.A2[s], &D = T.D[s], &D1 = T.D1[s], &D2 = T.D2[s];
  // Strains and resultants (times the weight), as kernel.cpp forms them.
  const double E11 = 0.5 * (dot(a1, a1) - dot(A1, A1)), E22 = 0.5 * (dot(a2, a2) - dot(A2, A2));
  const double E12 = 0.5 * (dot(a1, a2) - dot(A1, A2));
  const double K11 = dot(a1, b1) - dot(A1, D1), K22 = dot(a2, b2) - dot(A2, D2);
  const double K12 = 0.5 * (dot(a1, b2) + dot(a2, b1) - dot(A1, D2) - dot(A2, D1));
  const double G1 = dot(a1, b) - dot(A1, D), G2 = dot(a2, b) - dot(A2, D);
  const double nu = T.nu[s], w = T.weight[s], cm = T.Cm[s] * w, cb = T.Cb[s] * w, cs = T.Cs[s] * w;
  const double n11 = cm * (E11 + nu * E22), n22 = cm * (E22 + nu * E11), n12 = cm * (1 - nu) * E12;
  const double m11 = cb * (K11 + nu * K22), m22 = cb * (K22 + nu * K11), m12 = cb * (1 - nu) * K12;
  const double q1 = cs * G1, q2 = cs * G2;
  std::vector<int> start(np);
  int ncol = 0;
  for (int q = 0; q < np; ++q) start[q] = ncol, ncol += 3 + nrot[T.nb.index[k0 + q]];
  Eigen::Matrix<double, 8, Eigen::Dynamic> B =
      Eigen::Matrix<double, 8, Eigen::Dynamic>::Zero(8, ncol);
  std::vector<std::array<Vec3, 2>> t(np);
  for (int q = 0; q < np; ++q) {
    const int j = T.nb.index[k0 + q];
    const double n = T.N[k0 + q], n1 = T.N1[k0 + q], n2 = T.N2[k0 + q];
    int col = start[q];
    for (int c = 0; c < 3; ++c, ++col) {
      B(0, col) = n1 * a1[c], B(1, col) = n2 * a2[c], B(2, col) = n1 * a2[c] + n2 * a1[c];
      B(3, col) = n1 * b1[c], B(4, col) = n2 * b2[c], B(5, col) = n1 * b2[c] + n2 * b1[c];
      B(6, col) = n1 * b[c], B(7, col) = n2 * b[c];
    }
    for (int i = 0; i < nrot[j]; ++i, ++col) {
      t[q][i] = cross(rb[j][i], d[j]);
      const double at1 = dot(a1, t[q][i]), at2 = dot(a2, t[q][i]);
      B(3, col) = n1 * at1, B(4, col) = n2 * at2, B(5, col) = n2 * at1 + n1 * at2;
      B(6, col) = n * at1, B(7, col) = n * at2;
    }
  }
  material_product(B, cm, cb, cs, nu, k);
  // Geometric part: membrane x-x, bending and shear x-rotation, director second variation.
  for (int qa = 0; qa < np; ++qa) {
    const int ja = T.nb.index[k0 + qa];
    const double na = T.N[k0 + qa], n1a = T.N1[k0 + qa], n2a = T.N2[k0 + qa];
    for (int qb = 0; qb < np; ++qb) {
      const int jb = T.nb.index[k0 + qb];
      const double nb = T.N[k0 + qb], n1b = T.N1[k0 + qb], n2b = T.N2[k0 + qb];
      const double xx = n11 * n1a * n1b + n22 * n2a * n2b + n12 * (n1a * n2b + n2a * n1b);
      for (int c = 0; c < 3; ++c) k(start[qa] + c, start[qb] + c) += xx;
      const double xr = m11 * n1a * n1b + m22 * n2a * n2b + m12 * (n1a * n2b + n2a * n1b) +
                        q1 * n1a * nb + q2 * n2a * nb;
      for (int i = 0; i < nrot[jb]; ++i)
        for (int c = 0; c < 3; ++c) {
          k(start[qa] + c, start[qb] + 3 + i) += xr * t[qb][i][c];
          k(start[qb] + 3 + i, start[qa] + c) += xr * t[qb][i][c];
        }
    }
    const Vec3 v = (m11 * n1a + m12 * n2a + q1 * na) * a1 + (m12 * n1a + m22 * n2a + q2 * na) * a2;
    const double vd = dot(v, d[ja]);
    for (int i = 0; i < nrot[ja]; ++i) k(start[qa] + 3 + i, start[qa] + 3 + i) -= vd;
  }
  if (p_follow != 0) {
    // f_a = -p w N_a (a1 x a2), so -d f_a / d x_b e = p w N_a (N1_b e x a2 + N2_b a1 x e);
    // its symmetric part.
    for (int qa = 0; qa < np; ++qa) {
      const double na = T.N[k0 + qa];
      for (int qb = 0; qb < np; ++qb) {
        const double n1b = T.N1[k0 + qb], n2b = T.N2[k0 + qb];
        for (int c = 0; c < 3; ++c) {
          Vec3 e{0, 0, 0};
          e[c] = 1;
          const Vec3 col = (p_follow * w * na) * (n1b * cross(e, a2) + n2b * cross(a1, e));
          for (int r = 0; r < 3; ++r) {
            k(start[qa] + r, start[qb] + c) += 0.5 * col[r];
            k(start[qb] + c, start[qa] + r) += 0.5 * col[r];
          }
        }
      }
    }
  }
}

}  // namespace

void Solver::residual_vectors(std::vector<Vec3>& rt, std::vector<Vec3>& rr) const {
  const ParticleSet& P = s_.disc.model.particles;
  rt.resize(n_), rr.resize(n_);
  for (std::size_t a = 0; a < n_; ++a) {
    rt[a] = fext_[a] - forces_.f[a];
    const Vec3 d = linear_ ? P.normal[a] : dir_[a];
    rr[a] = -1.0 * cross(d, forces_.g[a]) + mext_[a];
  }
}

void Solver::rotate_particle(int a, const Vec3& dphi) {
  if (linear_) {
    theta_[a] = theta_[a] + dphi;
  } else {
    R_[a] = shell::multiply(shell::rodrigues(dphi), R_[a]);
    dir_[a] = boundary::mat_vec(R_[a], s_.disc.model.particles.normal[a]);
  }
}

// Secant predictor of a load increment: the state moves on by ratio x the last converged
// increment (from u_prev, d_prev to the current state): translations linearly, each director
// about the axis d_prev x d by ratio x the angle between them (the rotation that turns d_prev
// into d with no drilling part, as the five-dof rotations have none).
void Solver::extrapolate(const std::vector<Vec3>& u_prev, const std::vector<Vec3>& d_prev,
                         double ratio) {
  for (std::size_t a = 0; a < n_; ++a) {
    u_[a] = u_[a] + ratio * (u_[a] - u_prev[a]);
    const Vec3 axis = cross(d_prev[a], dir_[a]);
    const double s = norm(axis);
    if (s > 0)
      rotate_particle(static_cast<int>(a),
                      (ratio * std::atan2(s, dot(d_prev[a], dir_[a])) / s) * axis);
  }
}

void Solver::rotation_basis(const std::vector<Vec3>& dirs, std::vector<std::array<Vec3, 2>>& rb,
                            std::vector<int>& nrot, std::vector<int>& first) const {
  const ParticleSet& P = s_.disc.model.particles;
  rb.resize(n_), nrot.resize(n_), first.assign(n_ + 1, 0);
  for (std::size_t a = 0; a < n_; ++a) {
    const Vec3& d = dirs[a];
    int n = 0;
    for (const Vec3& e : {P.tangent1[a], P.tangent2[a], cross(d, P.tangent1[a])}) {
      Vec3 v = boundary::Constraints::free_rotation(d, e);
      for (int k = 0; k < n; ++k) v = v - dot(v, rb[a][k]) * rb[a][k];
      if (norm(v) > 1e-6 && n < 2) rb[a][n++] = normalized(v);
    }
    nrot[a] = n;
    first[a + 1] = first[a] + 3 + n;
  }
}

// The support rows on the full dofs: translation rows on the field value, rotation rows on
// the interpolated director (coefficients N_j (d_j x f) of the directors dirs) in the free
// rotation basis; g = what the current state violates (zero at the reference).
void Solver::support_rows(const std::vector<Vec3>& dirs, bool reference,
                          const std::vector<std::array<Vec3, 2>>& rb, const std::vector<int>& nrot,
                          const std::vector<int>& first, solve::ConstraintRows& rows,
                          std::vector<double>& g) const {
  const ParticleSet& P = s_.disc.model.particles;
  const auto& fc = s_.constraints.field;
  const auto& rc = s_.constraints.rotation_field;
  rows = solve::ConstraintRows{};
  g.clear();
  for (std::size_t r = 0; r < fc.rows.size(); ++r) {
    double current = 0;
    for (int k = fc.support.offset[r]; k < fc.support.offset[r + 1]; ++k) {
      const int j = fc.support.index[k];
      for (int c = 0; c < 3; ++c)
        if (fc.coef[k][c] != 0) rows.add_term(first[j] + c, fc.coef[k][c]);
      current += fc.shape[k] * dot(fc.rows[r].dir, u_[j]);
    }
    rows.end_row(fc.rows[r].particle);
    g.push_back(reference ? 0.0 : -current);  // static: prescribed displacements are zero
  }
  for (std::size_t r = 0; r < rc.rows.size(); ++r) {
    double current = 0;
    for (int k = rc.support.offset[r]; k < rc.support.offset[r + 1]; ++k) {
      const int j = rc.support.index[k];
      const Vec3 coef = rc.shape[k] * cross(dirs[j], rc.rows[r].dir);
      for (int kk = 0; kk < nrot[j]; ++kk) rows.add_term(first[j] + 3 + kk, dot(coef, rb[j][kk]));
      const Vec3 change = linear_ ? dir_[j] : dir_[j] - P.normal[j];
      current += rc.shape[k] * dot(rc.rows[r].dir, change);
    }
    rows.end_row(rc.rows[r].particle);
    g.push_back(reference ? 0.0 : -current);
  }
}

// Follower pressure of the last force evaluation (Pa, load scale included).
double Solver::follower_pressure() const {
  return linear_ ? 0.0 : loads_out_.pressure_follower;
}

double Solver::residual_measure() const {
  const double h = s_.disc.model.spacing;
  double r2 = 0, f2 = 0;
  for (std::size_t a = 0; a < n_; ++a) {
    const Vec3 ra = s_.mass[a] * acc_[a], ma = (s_.inertia[a] / h) * alpha_[a];
    const Vec3 me = (1.0 / h) * mext_[a];
    r2 += dot(ra, ra) + dot(ma, ma), f2 += dot(fext_[a], fext_[a]) + dot(me, me);
  }
  return f2 > 0 ? std::sqrt(r2 / f2) : std::sqrt(r2);
}

Solver::Linearisation Solver::linearise(bool reference) const {
  const ParticleSet& P = s_.disc.model.particles;
  const shell::Tables& T = s_.kernel->tables();
  Linearisation L;
  L.elements = &T.nb;
  auto x = std::make_shared<std::vector<Vec3>>(P.position);
  auto d = std::make_shared<std::vector<Vec3>>(linear_ || reference ? P.normal : dir_);
  if (!linear_ && !reference)
    for (std::size_t a = 0; a < n_; ++a) (*x)[a] = P.position[a] + u_[a];
  rotation_basis(*d, L.rb, L.nrot, L.first);
  L.position = x, L.director = d;
  support_rows(*d, reference, L.rb, L.nrot, L.first, L.rows, L.g);
  // The local matrices own what they read (the state may change while they are in use).
  auto rb = std::make_shared<const std::vector<std::array<Vec3, 2>>>(L.rb);
  auto nrot = std::make_shared<const std::vector<int>>(L.nrot);
  if (linear_) {
    L.local = [&T, &P, rb, nrot](int s, Eigen::MatrixXd& k) {
      linear_local(T, P, *rb, *nrot, s, k);
    };
  } else {
    const double pf = reference ? 0.0 : follower_pressure();
    L.local = [&T, x, d, rb, nrot, pf](int s, Eigen::MatrixXd& k) {
      nonlinear_local(T, *x, *d, *rb, *nrot, pf, s, k);
    };
    const shell::DirectorControl& dc = s_.director_control;
    if (!dc.empty()) {
      // The director hourglass control (director_control.hpp): one element per particle after
      // the stress points; its block is rotation-only (zeros on the translations).
      auto E = std::make_shared<NeighbourList>(T.nb);
      std::vector<int> parts;
      std::vector<double> coef;
      for (std::size_t a = 0; a < n_; ++a) {
        dc.element(static_cast<int>(a), parts, coef);
        E->index.insert(E->index.end(), parts.begin(), parts.end());
        E->offset.push_back(static_cast<int>(E->index.size()));
      }
      L.own_elements = E;
      L.elements = E.get();
      const int ns = static_cast<int>(T.nb.offset.size()) - 1;
      const shell::DirectorControl* dcp = &dc;
      L.local = [&T, x, d, rb, nrot, pf, ns, dcp, E](int e, Eigen::MatrixXd& k) {
        if (e < ns) return nonlinear_local(T, *x, *d, *rb, *nrot, pf, e, k);
        const Eigen::MatrixXd kr = dcp->element_tangent(e - ns, *d, *rb, *nrot);
        std::vector<int> full, rot;  // each particle's rotation rows in the full block
        for (int q = E->offset[e]; q < E->offset[e + 1]; ++q) {
          const int j = E->index[q];
          const int at = static_cast<int>(full.size());
          for (int i = 0; i < 3 + (*nrot)[j]; ++i) full.push_back(i);
          for (int i = 0; i < (*nrot)[j]; ++i) rot.push_back(at + 3 + i);
        }
        k = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(full.size()),
                                  static_cast<Eigen::Index>(full.size()));
        for (std::size_t i = 0; i < rot.size(); ++i)
          for (std::size_t j = 0; j < rot.size(); ++j) k(rot[i], rot[j]) = kr(i, j);
      };
    }
  }
  return L;
}

Eigen::MatrixXd Solver::dense_tangent(bool exact) {
  compute_accelerations();
  const Linearisation L = linearise(false);
  const std::vector<std::array<Vec3, 2>>& rb = L.rb;
  const std::vector<int>&nrot = L.nrot, &first = L.first;
  const int nd = first[n_];
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nd, nd);
  if (exact) {
    const solve::LocalMatrix& local = L.local;
    Eigen::MatrixXd k;
    std::vector<int> dofs;
    const NeighbourList& E = *L.elements;
    for (std::size_t e = 0; e + 1 < E.offset.size(); ++e) {
      local(static_cast<int>(e), k);
      solve::mirror_upper(k);
      dofs.clear();
      for (int q = E.offset[e]; q < E.offset[e + 1]; ++q)
        for (int d = first[E.index[q]]; d < first[E.index[q] + 1]; ++d) dofs.push_back(d);
      for (std::size_t i = 0; i < dofs.size(); ++i)
        for (std::size_t j = 0; j < dofs.size(); ++j) K(dofs[i], dofs[j]) += k(i, j);
    }
    return K;
  }
  // Central differences of the residual, one dof at a time (small models only).
  std::vector<Vec3> rtp, rrp, rtm, rrm;
  const double h = s_.disc.model.spacing, eps_u = 1e-6 * h, eps_r = 1e-6;
  for (std::size_t j = 0; j < n_; ++j)
    for (int comp = 0; comp < 3 + nrot[j]; ++comp) {
      auto perturb = [&](double sgn) {
        if (comp < 3)
          u_[j][comp] += sgn * eps_u;
        else
          rotate_particle(static_cast<int>(j), (sgn * eps_r) * rb[j][comp - 3]);
      };
      perturb(+1), compute_accelerations(), residual_vectors(rtp, rrp), perturb(-1);
      perturb(-1), compute_accelerations(), residual_vectors(rtm, rrm), perturb(+1);
      const double scale = 2 * (comp < 3 ? eps_u : eps_r);
      for (std::size_t i = 0; i < n_; ++i) {
        for (int c = 0; c < 3; ++c)
          K(first[i] + c, first[j] + comp) = -(rtp[i][c] - rtm[i][c]) / scale;
        for (int k = 0; k < nrot[i]; ++k)
          K(first[i] + 3 + k, first[j] + comp) = -dot(rrp[i] - rrm[i], rb[i][k]) / scale;
      }
    }
  compute_accelerations();
  return K;
}

namespace {
// Newton increments larger than this many model sizes are refused as singular (Solver::newton).
constexpr double kSingularIncrement = 1e3;
}  // namespace

// Largest extent of the undeformed model (m), at least the particle spacing.
double Solver::model_size() const {
  const ParticleSet& P = s_.disc.model.particles;
  double size = s_.disc.model.spacing;
  if (P.position.empty()) return size;
  Vec3 lo = P.position.front(), hi = P.position.front();
  for (const Vec3& x : P.position)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  return std::max(size, norm(hi - lo));
}

// Newton's method at the current load scale (full steps; halved only on a non-finite state).
// Returns the iterations taken, or -1 when it does not converge within max_iterations or the
// tangent is not positive definite (the caller cuts the increment).
int Solver::newton(double tol, int max_iterations, solve::LinearSolver method,
                   solve::ConstrainedSolve& cs, ImplicitReport& rep,
                   const std::function<void(int, double)>& progress, std::string& why) {
  const double h = s_.disc.model.spacing;
  std::vector<Vec3> rt0, rr0;
  std::vector<double> r, dq;
  std::vector<Vec3> u0, th0, d0;
  std::vector<boundary::Mat3> R0;
  compute_accelerations();
  double res = residual_measure();
  const double res_start = res;
  for (int it = 0;; ++it) {
    rep.residual = res;
    if (progress) progress(rep.iterations, res);
    if (!std::isfinite(res)) {
      why = "non-finite residual";
      return -1;
    }
    if ((it > 0 || res < 1e-3 * tol) && res < tol) return it;
    if (it >= max_iterations || res > 1e6 * std::max(res_start, tol)) {
      why = it >= max_iterations
                ? "no convergence in " + std::to_string(max_iterations) + " iterations"
                : "diverging";
      return -1;
    }
    const Linearisation L = linearise(false);
    const std::vector<std::array<Vec3, 2>>& rb = L.rb;
    const std::vector<int>&nrot = L.nrot, &first = L.first;
    cs.setup(L.elements->offset, L.elements->index, first, L.rows, &why);
    cs.set_geometry(*L.position, *L.director, L.rb);
    if (!cs.factorise(L.local, method, h, &why)) return -2;
    residual_vectors(rt0, rr0);
    r.assign(first[n_], 0.0);
    for (std::size_t a = 0; a < n_; ++a) {
      for (int i = 0; i < 3; ++i) r[first[a] + i] = rt0[a][i];
      for (int k = 0; k < nrot[a]; ++k) r[first[a] + 3 + k] = dot(rr0[a], rb[a][k]);
    }
    cs.solve(r, L.g, dq);
    // A singular system that the factorisation accepts (a pivot kept positive by round-off, or
    // the iterative solver, which factorises nothing) gives an increment of no physical
    // meaning: no Newton increment of an elastic shell moves a point by a thousand times the
    // model's size. Refused at once instead of being evaluated as "diverging".
    double du = 0;
    for (std::size_t a = 0; a < n_; ++a)
      for (int c = 0; c < 3; ++c) du = std::max(du, std::abs(dq[first[a] + c]));
    if (!(du <= kSingularIncrement * model_size())) {
      why = "singular tangent stiffness at Newton iteration " + std::to_string(rep.iterations) +
            " (a displacement increment of " + format_number(du) + " m on a model of size " +
            format_number(model_size()) +
            " m: a free rigid-body mode, missing supports, or a limit point)";
      return -2;
    }
    if (rep.iterations == 0) {
      for (const std::string& n : cs.notes) rep.notes.push_back(n);
      std::ostringstream m;
      m << "kernel tables " << static_cast<double>(s_.kernel->memory_bytes()) / 1e6 << " MB; ";
      m << "constraint rows: " << cs.multiplier_iterations() << " solves, violation "
        << cs.constraint_error();
      if (cs.spd().method() == solve::LinearSolver::Iterative)
        m << "; CG " << cs.cg_iterations() << " iterations in all, error " << cs.spd().cg_error();
      rep.notes.push_back(m.str());
    }
    const auto& spd = cs.spd();
    rep.factor_bytes = std::max(rep.factor_bytes, spd.estimate().factor_bytes),
    rep.factor_nnz = spd.estimate().nnz;
    rep.factor_flops = spd.estimate().flops;
    rep.solver = spd.kind();
    // The full Newton step, halved (down to 1/32) only while it leads to a non-finite state.
    // No line search on the energy slope s(alpha) = dq . R(q + alpha dq): measured on the
    // cantilever strip of core_hinge (P L^2 / EI = 1 in one step from the flat state) a regula
    // falsi on it stalled (residual 1, 38, 31, 66, 14, ..., no convergence in 12 iterations, and
    // load stepping down to 1/16 of the load) where the full steps converge in 9 (1, 2e4, 2e3,
    // 55, 0.9, 11, 0.03, 0.25, 2e-5, 1e-7): the straight line in the rotation parameters is not
    // the path the energy follows. (take returns that slope; only its finiteness is used.)
    u0 = u_, th0 = theta_, d0 = dir_, R0 = R_;
    auto take = [&](double alpha) {
      u_ = u0, theta_ = th0, dir_ = d0, R_ = R0;
      for (std::size_t a = 0; a < n_; ++a) {
        for (int c = 0; c < 3; ++c) u_[a][c] += alpha * dq[first[a] + c];
        Vec3 dphi{0, 0, 0};
        for (int k = 0; k < nrot[a]; ++k) dphi = dphi + (alpha * dq[first[a] + 3 + k]) * rb[a][k];
        rotate_particle(static_cast<int>(a), dphi);
      }
      compute_accelerations();
      residual_vectors(rt0, rr0);
      double sl = 0;
      for (std::size_t a = 0; a < n_; ++a) {
        for (int c = 0; c < 3; ++c) sl += dq[first[a] + c] * rt0[a][c];
        for (int k = 0; k < nrot[a]; ++k) sl += dq[first[a] + 3 + k] * dot(rr0[a], rb[a][k]);
      }
      return sl;
    };
    if (!std::isfinite(take(1.0))) {
      for (double alpha = 0.5; alpha > 0.03 && !std::isfinite(take(alpha)); alpha *= 0.5) {
      }
      ++rep.line_search_cuts;
    }
    res = residual_measure();
    ++rep.iterations;
  }
}

Solver::ImplicitReport Solver::solve_implicit(int load_steps, double tol, int max_iterations,
                                              const std::function<void(int, double)>& progress,
                                              solve::LinearSolver method) {
  ImplicitReport rep;
  solve::ConstrainedSolve cs;
  std::string why;
  final_loads_ = true;
  if (linear_) {
    load_scale_ = 1;
    const int its = newton(tol, max_iterations, method, cs, rep, progress, why);
    rep.increments = 1;
    rep.converged = its >= 0;
    if (its < 0) rep.failed = its == -2 || !std::isfinite(rep.residual);
    rep.message = its >= 0 ? "converged after " + std::to_string(rep.iterations) +
                                 " Newton iterations, residual " + std::to_string(rep.residual)
                           : why;
    compute_accelerations();
    return rep;
  }
  // Automatic load stepping: start at 1 / load_steps of the load; an increment that does not
  // converge is undone and halved; one that converges in at most 3 iterations lets the next
  // grow by half. The tangent may be indefinite (L D L^T, constrained.hpp): Newton converges
  // to an equilibrium whatever its stability, which the stability check then judges
  // (core/analysis/stability.hpp); an increment whose tangent has negative pivots says so.
  cs.spd().allow_indefinite = true;
  std::vector<Vec3> u0, th0, d0, u_prev, d_prev;
  std::vector<boundary::Mat3> R0;
  double lambda = 0, step = 1.0 / load_steps, prev_inc = 0;
  const double min_step = 1e-4;
  const int newton_max = std::min(max_iterations, 12);
  while (lambda < 1 - 1e-12) {
    const double inc = std::min(step, 1 - lambda);
    u0 = u_, th0 = theta_, d0 = dir_, R0 = R_;
    load_scale_ = lambda + inc;
    if (prev_inc > 0) extrapolate(u_prev, d_prev, inc / prev_inc);
    const int before = rep.iterations;
    const int its = newton(tol, newton_max, method, cs, rep, progress, why);
    if (its >= 0) {
      lambda += inc;
      ++rep.increments;
      std::ostringstream m;
      const int negative = cs.spd().negative_pivots();
      m << "increment " << rep.increments << ": load factor " << lambda << " (+" << inc << "), "
        << rep.iterations - before << " Newton iterations"
        << (negative > 0 ? ", tangent with " + std::to_string(negative) + " negative pivots" : "");
      rep.notes.push_back(m.str());
      u_prev = std::move(u0), d_prev = std::move(d0), prev_inc = inc;
      if (its <= 3) step = std::min(1.0, 1.5 * step);
      continue;
    }
    u_ = u0, theta_ = th0, dir_ = d0, R_ = R0;
    ++rep.cutbacks;
    rep.notes.push_back("increment to load factor " + std::to_string(lambda + inc) +
                        " cut back: " + why);
    step *= 0.5;
    if (step < min_step) {
      load_scale_ = lambda;
      compute_accelerations();
      rep.message =
          "load stepping stopped at load factor " + std::to_string(lambda) + ": " + why +
          " with increments down to " + std::to_string(min_step) +
          " (a limit point or snap-through: analysis.path_following crisfield or riks passes it)";
      rep.failed = true;
      return rep;
    }
  }
  load_scale_ = 1;
  compute_accelerations();
  rep.residual = residual_measure();
  rep.converged = rep.residual < tol;
  rep.failed = !std::isfinite(rep.residual);
  rep.message = (rep.converged ? "converged" : "not converged") + std::string(" after ") +
                std::to_string(rep.iterations) + " Newton iterations in " +
                std::to_string(rep.increments) + " load increments (" +
                std::to_string(rep.cutbacks) + " cut back, " +
                std::to_string(rep.line_search_cuts) + " line searches), residual " +
                std::to_string(rep.residual);
  return rep;
}

// Arc-length path following (Crisfield's spherical constraint or Riks's normal plane). Each
// increment i starts from the converged state (q0, lambda0) and keeps its length in the scaled
// space of the translations and h x the director changes (h the spacing, so both are lengths),
// with the load factor weighted by c = |b0|^2 / 1, b0 the scaled response to the whole load
// at the start (load and displacement terms then weigh alike):
//   Crisfield: |dq|^2 + c dlambda^2 = l^2 (a quadratic in the corrector's load change; the root
//              closer to the current increment is taken),
//   Riks:      t . dq + c dl_t dlambda = l^2, (t, dl_t) the increment's predictor.
// Every iteration solves K a = R, K b = f_ref with one factorisation (the supports by
// constrained.hpp; K may be indefinite past a limit point: the solver then factorises L D L^T
// and reports the negative pivots), the update is a + dlambda b. The predictor's sign follows
// the previous increment (positive dot product with it). The arc length starts from the first
// load step (1 / load_steps of the load), is halved on an increment that fails and grows by
// half after one that converges in at most 3 iterations. The path ends when the load factor
// passes 1: the last increment is then replaced by load control to exactly 1 (or the path
// stops after max_increments, or when the arc length falls below 1e-4 of the first).
Solver::ImplicitReport Solver::solve_arc_length(ArcLength kind, int load_steps, double tol,
                                                int max_increments,
                                                const std::function<void(int, double)>& progress,
                                                const std::function<void(double)>& on_increment,
                                                solve::LinearSolver method) {
  ImplicitReport rep;
  if (linear_) {
    rep.failed = true;
    rep.message = "the arc-length method needs analysis.nonlinear = true";
    return rep;
  }
  final_loads_ = true;
  const double h = s_.disc.model.spacing;
  solve::ConstrainedSolve cs;
  cs.spd().allow_indefinite = true;
  std::vector<std::array<Vec3, 2>> rb;
  std::vector<int> nrot, first;
  std::vector<Vec3> rt, rr;
  std::vector<double> g, g0, r, fref, a, b, scaled_a, scaled_b, inc, cur, pred;
  std::string why;
  // Tangent, residual and reference load at the current state and load factor; false when
  // the factorisation fails (message in why).
  auto linearise_at = [&](double lambda) {
    load_scale_ = lambda;
    compute_accelerations();
    Linearisation L = linearise(false);
    rb = std::move(L.rb), nrot = std::move(L.nrot), first = std::move(L.first), g = std::move(L.g);
    if (!cs.setup(L.elements->offset, L.elements->index, first, L.rows, &why)) return false;
    cs.set_geometry(*L.position, *L.director, rb);
    if (!cs.factorise(L.local, method, h, &why)) return false;
    residual_vectors(rt, rr);
    const int nd = first[n_];
    r.assign(nd, 0.0), fref.assign(nd, 0.0);
    std::vector<Vec3> f1 = fext_, m1 = mext_;  // forces and moments of the whole load
    if (std::abs(lambda) < 1e-12) {
      load_scale_ = 1, compute_accelerations(), f1 = fext_, m1 = mext_;
      load_scale_ = lambda, compute_accelerations();
    } else {
      for (Vec3& f : f1) f = (1.0 / lambda) * f;
      for (Vec3& m : m1) m = (1.0 / lambda) * m;
    }
    for (std::size_t p = 0; p < n_; ++p) {
      for (int i = 0; i < 3; ++i) r[first[p] + i] = rt[p][i], fref[first[p] + i] = f1[p][i];
      for (int k = 0; k < nrot[p]; ++k)
        r[first[p] + 3 + k] = dot(rr[p], rb[p][k]), fref[first[p] + 3 + k] = dot(m1[p], rb[p][k]);
    }
    cs.solve(r, g, a);
    g0.assign(g.size(), 0.0);
    cs.solve(fref, g0, b);
    if (rep.iterations == 0)
      for (const std::string& n : cs.notes) rep.notes.push_back(n);
    rep.solver = cs.spd().kind();
    rep.factor_bytes = std::max(rep.factor_bytes, cs.spd().estimate().factor_bytes);
    rep.factor_nnz = cs.spd().estimate().nnz, rep.factor_flops = cs.spd().estimate().flops;
    return true;
  };
  // Scaled image of a dof vector: translations, h x the director change it makes.
  auto scaled = [&](const std::vector<double>& v, std::vector<double>& out) {
    out.assign(6 * n_, 0.0);
    for (std::size_t p = 0; p < n_; ++p) {
      Vec3 dphi{0, 0, 0};
      for (int k = 0; k < nrot[p]; ++k) dphi = dphi + v[first[p] + 3 + k] * rb[p][k];
      const Vec3 dd = h * cross(dphi, dir_[p]);
      for (int c = 0; c < 3; ++c) out[6 * p + c] = v[first[p] + c], out[6 * p + 3 + c] = dd[c];
    }
  };
  auto dotv = [](const std::vector<double>& x, const std::vector<double>& y) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += x[i] * y[i];
    return s;
  };
  auto move = [&](double da) {  // q += a + da b
    for (std::size_t p = 0; p < n_; ++p) {
      for (int c = 0; c < 3; ++c) u_[p][c] += a[first[p] + c] + da * b[first[p] + c];
      Vec3 dphi{0, 0, 0};
      for (int k = 0; k < nrot[p]; ++k)
        dphi = dphi + (a[first[p] + 3 + k] + da * b[first[p] + 3 + k]) * rb[p][k];
      rotate_particle(static_cast<int>(p), dphi);
    }
  };
  std::vector<Vec3> u0, d0, th0;
  std::vector<boundary::Mat3> R0;
  // Current increment from the start (scaled).
  auto increment_now = [&](std::vector<double>& out) {
    out.assign(6 * n_, 0.0);
    for (std::size_t p = 0; p < n_; ++p)
      for (int c = 0; c < 3; ++c)
        out[6 * p + c] = u_[p][c] - u0[p][c], out[6 * p + 3 + c] = h * (dir_[p][c] - d0[p][c]);
  };
  const double lambda_start = load_scale_ = 0;
  double lambda = lambda_start, arc = 0, arc0 = 0, weight = 0;
  std::vector<double> prev_inc;  // last converged increment (scaled) and its load change
  double prev_dl = 0;
  rep.load_path.push_back(0.0);
  for (int incr = 0; incr < max_increments; ++incr) {
    u0 = u_, d0 = dir_, th0 = theta_, R0 = R_;
    const double lambda0 = lambda;
    const int before = rep.iterations;
    bool ok = linearise_at(lambda0);
    if (ok) {
      scaled(b, scaled_b);
      if (arc == 0) {  // first increment: the load step, weight from the linear response
        weight = dotv(scaled_b, scaled_b);
        arc0 = arc = std::sqrt(2.0 * weight) / load_steps;
      }
      // Predictor along the tangent, with the sign of the previous increment.
      double dl = arc / std::sqrt(dotv(scaled_b, scaled_b) + weight);
      if (!prev_inc.empty() && dotv(prev_inc, scaled_b) + weight * prev_dl < 0) dl = -dl;
      for (double& v : a) v = 0;  // converged start: the residual part is round-off
      pred = scaled_b;
      for (double& v : pred) v *= dl;
      const double pred_dl = dl;
      move(dl);
      lambda = lambda0 + dl;
      ok = false;
      for (int it = 0; it < 12; ++it) {
        load_scale_ = lambda;
        compute_accelerations();
        const double res = residual_measure();
        rep.residual = res;
        if (progress) progress(rep.iterations, res);
        if (!std::isfinite(res)) {
          why = "non-finite residual";
          break;
        }
        if (it > 0 && res < tol) {
          ok = true;
          break;
        }
        if (!linearise_at(lambda)) break;
        scaled(a, scaled_a), scaled(b, scaled_b);
        increment_now(inc);
        for (std::size_t i = 0; i < inc.size(); ++i) inc[i] += scaled_a[i];  // dq + a
        const double dlam = lambda - lambda0;
        double dla = 0;
        if (kind == ArcLength::Crisfield) {
          const double qa = dotv(scaled_b, scaled_b) + weight;
          const double qb = 2 * (dotv(scaled_b, inc) + weight * dlam);
          const double qc = dotv(inc, inc) + weight * dlam * dlam - arc * arc;
          const double disc = qb * qb - 4 * qa * qc;
          if (disc < 0) {
            why = "no real root of the arc-length constraint";
            break;
          }
          const double x1 = (-qb + std::sqrt(disc)) / (2 * qa),
                       x2 = (-qb - std::sqrt(disc)) / (2 * qa);
          // The root whose new increment stays closer to the current one.
          increment_now(cur);
          auto along = [&](double x) {
            double s = weight * (dlam + x) * dlam;
            for (std::size_t i = 0; i < inc.size(); ++i) s += (inc[i] + x * scaled_b[i]) * cur[i];
            return s;
          };
          dla = along(x1) >= along(x2) ? x1 : x2;
        } else {
          const double den = dotv(pred, scaled_b) + weight * pred_dl;
          dla = (arc * arc - dotv(pred, inc) - weight * pred_dl * dlam) / den;
        }
        move(dla);
        lambda += dla;
        ++rep.iterations;
        if (it == 11) why = "no convergence in 12 iterations";
      }
    }
    if (!ok) {
      u_ = u0, dir_ = d0, theta_ = th0, R_ = R0;
      lambda = lambda0;
      ++rep.cutbacks;
      rep.notes.push_back("increment from load factor " + std::to_string(lambda0) +
                          " cut back: " + why);
      arc *= 0.5;
      if (arc < 1e-4 * arc0) {
        load_scale_ = lambda, compute_accelerations();
        rep.failed = true;
        rep.message = "arc-length path stopped at load factor " + std::to_string(lambda) + ": " +
                      why + " with arc lengths down to 1e-4 of the first";
        return rep;
      }
      continue;
    }
    const int its = rep.iterations - before;
    ++rep.increments;
    increment_now(prev_inc), prev_dl = lambda - lambda0;
    const int negative = cs.spd().negative_pivots();
    std::ostringstream m;
    m << "increment " << rep.increments << ": load factor " << lambda << " (" << std::showpos
      << lambda - lambda0 << std::noshowpos << "), " << its << " iterations, arc length " << arc
      << (negative > 0 ? ", tangent with " + std::to_string(negative) + " negative pivots" : "");
    rep.notes.push_back(m.str());
    rep.max_load_factor = std::max(rep.max_load_factor, lambda);
    if (lambda >= 1 - 1e-12) {
      if (lambda > 1 + 1e-9) {  // overshoot: load control to exactly 1 from the last state
        std::vector<Vec3> u1 = u_, d1 = dir_, th1 = theta_;
        std::vector<boundary::Mat3> R1 = R_;
        u_ = u0, dir_ = d0, theta_ = th0, R_ = R0;
        load_scale_ = 1;
        cs.spd().allow_indefinite = false;
        const int n = newton(tol, 12, method, cs, rep, progress, why);
        if (n < 0) {
          u_ = u1, dir_ = d1, theta_ = th1, R_ = R1;
          load_scale_ = lambda;
          rep.notes.push_back("load control to the load factor 1 failed (" + why +
                              "): the result is at load factor " + std::to_string(lambda));
        } else {
          lambda = 1;
        }
      }
      rep.load_path.push_back(lambda);
      if (on_increment) on_increment(lambda);
      compute_accelerations();
      rep.residual = residual_measure();
      rep.converged = rep.residual < tol;
      rep.message = (rep.converged ? "converged" : "not converged") +
                    std::string(" at load factor ") + std::to_string(lambda) + " after " +
                    std::to_string(rep.increments) + " arc-length increments (" +
                    std::to_string(rep.iterations) + " iterations, " +
                    std::to_string(rep.cutbacks) + " cut back), highest load factor on the path " +
                    std::to_string(rep.max_load_factor);
      return rep;
    }
    rep.load_path.push_back(lambda);
    if (on_increment) on_increment(lambda);
    if (its <= 3) arc = std::min(1.5 * arc, 10 * arc0);
  }
  compute_accelerations();
  rep.residual = residual_measure();
  rep.message = "the arc-length path did not reach the full load in " +
                std::to_string(max_increments) + " increments (load factor " +
                std::to_string(lambda) + ", highest " + std::to_string(rep.max_load_factor) + ")";
  return rep;
}

}  // namespace shellsph
