#pragma once
// A second, independent computation of the clamped cap's axisymmetric snap, for checking
// cap_reference.hpp: the shallow-shell (Marguerre / Donnell-Mushtari-Vlasov) equations of the
// classical analyses of the clamped shallow spherical cap (Budiansky 1959, Weinitschke 1960,
// Huang 1964), solved by finite differences in the base radius r in [0, a] (a = R sin alpha),
// a different theory (thin, shallow, moderate rotations, no transverse shear) and a different
// method from the exact shell's shooting. With theta = dW/dr (the slope of the upward
// deflection W), psi = r N_r (N_theta = psi'), L(f) = f'' + f' / r - f / r^2, a uniform
// pressure p pushing down:
//   D L(theta) = (psi / r) (theta - r / R) - p r / 2        (vertical equilibrium)
//   L(psi)     = E t (theta / R - theta^2 / (2 r))            (compatibility)
// with theta = psi = 0 at the apex, theta = 0 (clamped) and u = 0 (psi' = nu psi / r) at the
// rim. Central differences on n intervals (O(h^2)), the rim's psi' one-sided of second order;
// the apex deflection w = integral of theta (trapezoid) is prescribed and p is an unknown, so
// the path runs through the limit point. Newton's method with the exact Jacobian, sparse LU.
// The shallow-shell theory and the exact axisymmetric shell agree as t / R and alpha go to 0
// (the exact shell's relative corrections are of the order alpha^2 and t / R).
// A reference model of path_reference.hpp (the limit by refined_peak), like cap_reference.hpp.
#include <Eigen/Sparse>
#include <cmath>
#include <vector>

#include "tests/solver/path_reference.hpp"

namespace testing {

class ShallowCapFD {
 public:
  ShallowCapFD(double radius, double half_angle_deg, double thickness, double youngs,
               double poisson, int n = 400)
      : R_(radius), t_(thickness), E_(youngs), nu_(poisson), n_(n) {
    a_ = radius * std::sin(half_angle_deg * M_PI / 180);
    D_ = youngs * std::pow(thickness, 3) / (12 * (1 - poisson * poisson));
    x_ = Eigen::VectorXd::Zero(2 * n);
  }

  // Back to the unloaded state (the next load_at starts Newton from it).
  void restart() { x_.setZero(); }

  // Pressure at apex deflection w (downwards), Newton from the last solution; NaN on failure.
  double load_at(double w) {
    const int n = n_, m = 2 * n;
    const double h = a_ / n;
    // Unknowns: theta_1..theta_{n-1} at 0..n-2, psi_1..psi_n at n-1..2n-2, p at 2n-1.
    auto th = [&](const Eigen::VectorXd& x, int i) { return (i <= 0 || i >= n) ? 0.0 : x[i - 1]; };
    auto ps = [&](const Eigen::VectorXd& x, int i) { return i <= 0 ? 0.0 : x[n - 2 + i]; };
    const int ip = m - 1;
    // Scales of the equations and unknowns for the convergence test.
    const double pscale = 2 * E_ * t_ * t_ / (R_ * R_);
    Eigen::VectorXd x = x_;
    for (int it = 0; it < 40; ++it) {
      Eigen::VectorXd F(m);
      std::vector<Eigen::Triplet<double>> J;
      const double p = x[ip];
      for (int i = 1; i < n; ++i) {
        const double r = i * h;
        const double t0 = th(x, i - 1), t1 = th(x, i), t2 = th(x, i + 1);
        const double s0 = ps(x, i - 1), s1 = ps(x, i), s2 = ps(x, i + 1);
        // Vertical equilibrium, row i - 1 (scaled by h^2 / D).
        const double cA = 1 / (h * h) - 1 / (2 * h * r), cB = -2 / (h * h) - 1 / (r * r),
                     cC = 1 / (h * h) + 1 / (2 * h * r);
        const double g = 1 / D_;
        const int row1 = i - 1;
        F[row1] = (cA * t0 + cB * t1 + cC * t2) - g * ((s1 / r) * (t1 - r / R_) - p * r / 2);
        if (i - 1 >= 1) J.emplace_back(row1, i - 2, cA);
        J.emplace_back(row1, i - 1, cB - g * s1 / r);
        if (i + 1 < n) J.emplace_back(row1, i, cC);
        J.emplace_back(row1, n - 2 + i, -g * (t1 - r / R_) / r);
        J.emplace_back(row1, ip, g * r / 2);
        // Compatibility, row n - 1 + (i - 1) (scaled by 1 / (E t)).
        const double k = 1 / (E_ * t_);
        const int row2 = n - 1 + i - 1;
        F[row2] = k * (cA * s0 + cB * s1 + cC * s2) - (t1 / R_ - t1 * t1 / (2 * r));
        if (i - 1 >= 1) J.emplace_back(row2, n - 2 + i - 1, k * cA);
        J.emplace_back(row2, n - 2 + i, k * cB);
        J.emplace_back(row2, n - 2 + i + 1, k * cC);
        J.emplace_back(row2, i - 1, -(1 / R_ - t1 / r));
      }
      // Rim: psi'(a) - nu psi(a) / a = 0 (scaled by a / (E t)).
      {
        const int row = 2 * n - 2;
        const double k = a_ / (E_ * t_);
        F[row] =
            k * ((3 * ps(x, n) - 4 * ps(x, n - 1) + ps(x, n - 2)) / (2 * h) - nu_ * ps(x, n) / a_);
        J.emplace_back(row, n - 2 + n, k * (3 / (2 * h) - nu_ / a_));
        J.emplace_back(row, n - 2 + n - 1, k * (-4 / (2 * h)));
        if (n - 2 >= 1) J.emplace_back(row, n - 2 + n - 2, k / (2 * h));
      }
      // The apex deflection (scaled by 1 / t).
      {
        const int row = m - 1;
        double s = 0;
        for (int i = 1; i < n; ++i) s += th(x, i);
        F[row] = (h * s - w) / t_;
        for (int i = 1; i < n; ++i) J.emplace_back(row, i - 1, h / t_);
      }
      if (!F.allFinite()) return std::nan("");
      Eigen::SparseMatrix<double> A(m, m);
      A.setFromTriplets(J.begin(), J.end());
      Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
      if (lu.info() != Eigen::Success) return std::nan("");
      const Eigen::VectorXd dx = lu.solve(F);
      x -= dx;
      if (std::abs(dx[ip]) < 1e-12 * pscale && it > 0) {
        x_ = x;
        return x[ip];
      }
    }
    return std::nan("");
  }

 private:
  double R_, t_, E_, nu_, a_, D_;
  int n_;
  Eigen::VectorXd x_;
};

}  // namespace testing
