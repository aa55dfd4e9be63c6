#include "core/mls/mls.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/model/errors.hpp"

namespace shellsph::mls {
namespace {

// Matrices of the basis's size (at most 15 terms, order 4) live on the stack: one evaluation
// per stress point and particle, and the heap's cost was most of it. The orders 1 and 2 (3 and
// 6 terms, order 2 the default) have matrices of fixed size, whose loops the compiler unrolls
// (the roof's 608 evaluations: 21.5 M instructions with the sizes at run time); any other order
// the bounded dynamic size.
constexpr int kMaxBasis = 15;
template <int M>
using MatOf = Eigen::Matrix<double, M, M, 0, M == Eigen::Dynamic ? kMaxBasis : M,
                            M == Eigen::Dynamic ? kMaxBasis : M>;
template <int M>
using VecOf = Eigen::Matrix<double, M, 1, 0, M == Eigen::Dynamic ? kMaxBasis : M, 1>;

// Monomials s^i t^j with i + j <= order, ordered by total degree, then by decreasing i.
void basis(int order, double s, double t, double* p) {
  double sp[5] = {1, s, s * s, s * s * s, s * s * s * s};
  double tp[5] = {1, t, t * t, t * t * t, t * t * t * t};
  int k = 0;
  for (int deg = 0; deg <= order; ++deg)
    for (int j = 0; j <= deg; ++j) p[k++] = sp[deg - j] * tp[j];
}

// Derivatives of the scaled basis at the origin with respect to the unscaled coordinates:
// only the linear (first derivatives) and quadratic (second derivatives) monomials survive.
template <int M>
void basis_derivatives_at_origin(int m, double R, VecOf<M>& px, VecOf<M>& py, VecOf<M>& pxx,
                                 VecOf<M>& pxy, VecOf<M>& pyy) {
  using Vec = VecOf<M>;
  px = Vec::Zero(m), py = Vec::Zero(m), pxx = Vec::Zero(m), pxy = Vec::Zero(m), pyy = Vec::Zero(m);
  if (m > 1) px[1] = 1.0 / R, py[2] = 1.0 / R;
  if constexpr (M == Eigen::Dynamic || M > 3)  // a fixed basis of 3 terms has no quadratic ones
    if (m > 3) pxx[3] = 2.0 / (R * R), pxy[4] = 1.0 / (R * R), pyy[5] = 2.0 / (R * R);
}

struct WeightDerivs {
  double w, wx, wy, wxx, wxy, wyy;
};

// W_k(x) = w(|x - y_k| / R) and its derivatives with respect to x at x = 0.
WeightDerivs weight_derivatives(double yx, double yy, double R) {
  const double dx = -yx / R, dy = -yy / R;  // (x - y_k) / R at x = 0
  const double r = std::sqrt(dx * dx + dy * dy);
  WeightDerivs d{};
  if (r >= 1.0) return d;
  d.w = weight(r);
  const double w1_over_r = -12.0 + 24.0 * r - 12.0 * r * r;  // w'(r) / r
  const double c2 = r > 0 ? 24.0 / r - 24.0 : 0.0;           // (w'' - w'/r) / r^2
  d.wx = w1_over_r * dx / R;
  d.wy = w1_over_r * dy / R;
  d.wxx = (c2 * dx * dx + w1_over_r) / (R * R);
  d.wxy = (c2 * dx * dy) / (R * R);
  d.wyy = (c2 * dy * dy + w1_over_r) / (R * R);
  return d;
}

}  // namespace

int basis_size(int order) {
  return (order + 1) * (order + 2) / 2;
}

double weight(double r) {
  if (r >= 1.0) return 0.0;
  const double r2 = r * r;
  return 1.0 - 6.0 * r2 + 8.0 * r2 * r - 3.0 * r2 * r2;
}

namespace {

// evaluate for a basis of M terms (Eigen::Dynamic: m at run time, at most kMaxBasis).
template <int M>
ShapeValues evaluate_sized(const std::vector<Point2>& y, double R, const Settings& settings,
                           const std::string& where, int m) {
  using Mat = MatOf<M>;
  using Vec = VecOf<M>;
  const int n = static_cast<int>(y.size());
  Eigen::Matrix<double, M, Eigen::Dynamic> P(m, n);
  std::vector<WeightDerivs> W(n);
  for (int k = 0; k < n; ++k) {
    basis(settings.order, y[k].x / R, y[k].y / R, P.col(k).data());
    W[k] = weight_derivatives(y[k].x, y[k].y, R);
  }
  // The moment matrices are sums of w_k p_k p_k^T: their upper triangles, term by term.
  Mat G = Mat::Zero(m, m), Gx = G, Gy = G, Gxx = G, Gxy = G, Gyy = G;
  const bool second = settings.second_derivatives;
  const int mm = M == Eigen::Dynamic ? m : M;  // a constant the loops unroll by, where fixed
  for (int k = 0; k < n; ++k) {
    const double* p = P.col(k).data();
    const WeightDerivs& w = W[k];
    for (int j = 0; j < mm; ++j)
      for (int i = 0; i <= j; ++i) {
        const double pp = p[i] * p[j];
        G(i, j) += w.w * pp, Gx(i, j) += w.wx * pp, Gy(i, j) += w.wy * pp;
      }
    if (second)
      for (int j = 0; j < mm; ++j)
        for (int i = 0; i <= j; ++i) {
          const double pp = p[i] * p[j];
          Gxx(i, j) += w.wxx * pp, Gxy(i, j) += w.wxy * pp, Gyy(i, j) += w.wyy * pp;
        }
  }
  for (Mat* g : {&G, &Gx, &Gy, &Gxx, &Gxy, &Gyy})
    for (int j = 0; j < mm; ++j)
      for (int i = j + 1; i < mm; ++i) (*g)(i, j) = (*g)(j, i);
  double lmin, lmax;
  {
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push  // GCC 12 takes the solver's unused eigenvector matrix for read
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
    const Eigen::SelfAdjointEigenSolver<Mat> eig(G, Eigen::EigenvaluesOnly);
    lmin = eig.eigenvalues().minCoeff(), lmax = eig.eigenvalues().maxCoeff();
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  }
  ShapeValues out;
  out.condition = lmin > 0 ? lmax / lmin : INFINITY;
  if (!(out.condition <= settings.max_condition)) {
    std::ostringstream msg;
    msg << "MLS moment matrix at " << where << " is "
        << (lmin <= 0 ? "singular" : "ill-conditioned") << " (condition " << out.condition << ", "
        << n << " neighbours for " << m << " basis terms of order " << settings.order
        << "): increase the support factor, refine the spacing or lower the MLS order";
    throw InputError("discretisation", msg.str());
  }
  const Eigen::LDLT<Mat> solver(G);
  Vec p0 = Vec::Zero(m);
  p0[0] = 1.0;
  Vec px, py, pxx, pxy, pyy;
  basis_derivatives_at_origin<M>(m, R, px, py, pxx, pxy, pyy);
  const Vec phi = solver.solve(p0);              // eq. 6: phi = G^-1 p
  const Vec phix = solver.solve(px - Gx * phi);  // eq. 9
  const Vec phiy = solver.solve(py - Gy * phi);
  out.n.resize(n), out.dx.resize(n), out.dy.resize(n);
  Vec phixx, phixy, phiyy;
  if (settings.second_derivatives) {  // eq. 10
    phixx = solver.solve(pxx - 2.0 * Gx * phix - Gxx * phi);
    phixy = solver.solve(pxy - Gx * phiy - Gy * phix - Gxy * phi);
    phiyy = solver.solve(pyy - 2.0 * Gy * phiy - Gyy * phi);
    out.dxx.resize(n), out.dxy.resize(n), out.dyy.resize(n);
  }
  for (int k = 0; k < n; ++k) {
    const Eigen::Map<const Vec> pk(P.col(k).data(), m);
    const double a = phi.dot(pk), ax = phix.dot(pk), ay = phiy.dot(pk);
    out.n[k] = a * W[k].w;                  // eq. 3
    out.dx[k] = ax * W[k].w + a * W[k].wx;  // eq. 7
    out.dy[k] = ay * W[k].w + a * W[k].wy;
    if (settings.second_derivatives) {  // eq. 8
      out.dxx[k] = phixx.dot(pk) * W[k].w + 2.0 * ax * W[k].wx + a * W[k].wxx;
      out.dxy[k] = phixy.dot(pk) * W[k].w + ax * W[k].wy + ay * W[k].wx + a * W[k].wxy;
      out.dyy[k] = phiyy.dot(pk) * W[k].w + 2.0 * ay * W[k].wy + a * W[k].wyy;
    }
  }
  return out;
}

}  // namespace

ShapeValues evaluate(const std::vector<Point2>& y, double R, const Settings& settings,
                     const std::string& where) {
  const int m = basis_size(settings.order);
  if (m > kMaxBasis) throw std::logic_error("mls::evaluate: order above 4");
  if (m == 6) return evaluate_sized<6>(y, R, settings, where, m);
  if (m == 3) return evaluate_sized<3>(y, R, settings, where, m);
  return evaluate_sized<Eigen::Dynamic>(y, R, settings, where, m);
}

}  // namespace shellsph::mls
