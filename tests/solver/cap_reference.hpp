#pragma once
// Independent reference for the snap-through of a clamped spherical cap (sphere radius R, half
// opening angle alpha, thickness t) under a uniform FOLLOWER pressure p (normal to the deformed
// middle surface, per unit deformed area, pushing towards the centre of the sphere): a
// geometrically exact axisymmetric shell (Reissner's kinematics: meridional stretch, transverse
// shear and the rotation of the section, any size of rotation), solved by shooting along the
// meridian with the apex deflection prescribed (displacement control: the path runs through the
// limit point of the pressure). It shares no code with the core.
//
// Meridian from the apex (s = 0) to the rim (s = S = R alpha) by its reference arc length s;
// reference r0 = R sin(s / R), z0 = R cos(s / R) (centre of the sphere at the origin),
// section angle phi0 = s / R. Deformed state: position (r, z), section angle phi, with
//   e1 = (cos phi, -sin phi) (along the section), e3 = (sin phi, cos phi) (the director),
//   strains  eps = x' . e1 - 1, gamma = x' . e3, eps_h = r / r0 - 1,
//            kap = phi' - 1 / R, kap_h = (sin phi - sin phi0) / r0,
//   resultants (linear elastic, C = E t / (1 - nu^2), D = E t^3 / (12 (1 - nu^2)),
//   Gs = k E t / (2 (1 + nu))): N = C (eps + nu eps_h), N_h = C (eps_h + nu eps),
//   M = D (kap + nu kap_h), M_h = D (kap_h + nu kap), Q = Gs gamma.
// The state integrated along s is (r, z, phi, F_r, F_z, T): F = r0 (N e1 + Q e3) the force per
// radian that the part beyond s exerts on the part before it, T = r0 M. The virtual work of
// these strains gives the equilibrium equations
//   F' = (N_h, 0) - f,   T' = r0 (Q (1 + eps) - N gamma) + M_h cos phi,
// f = p r (z', -r') the follower pressure force per radian and unit s. The kinematics give
// x' = (1 + eps) e1 + gamma e3 and phi' = 1 / R + kap, with eps, kap, gamma from the resultants.
// The apex (s = 0) is a regular singular point: the integration starts at s0 = 1e-5 S from the
// uniform apex state (equal strains eps0 and curvature changes kap0 in both directions; F_z =
// p r^2 / 2 by the equilibrium of the small disc), exact there to O(s0^2). The unknowns eps0,
// kap0 and p are found by Newton's method on the clamped rim's r, z and phi (finite-difference
// Jacobian). RK4 on a grid geometric up to S / 20 (850 steps of 1 % of s: the terms in 1 / r0
// make the equations stiff on the scale of s near the apex), then uniform (1000 steps);
// 1000 vs 2000 uniform steps change the limit pressure by about 1e-12 (test_cap_reference).
//
// The SPH shell's Green-Lagrange membrane and bending measures differ from Reissner's by terms
// of the order of the strain (here below 2e-3): the two models agree to about that.
//
// A reference model of path_reference.hpp (trace, refined_peak, deflection_at_load): the
// deflection is the apex's (downwards), the load the pressure (Pa, towards the centre).
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "tests/solver/path_reference.hpp"

namespace testing {

struct NonlinearCapSpec {
  double radius, half_angle_deg, thickness, youngs, poisson, shear_factor;
};

class NonlinearCap {
 public:
  explicit NonlinearCap(const NonlinearCapSpec& c, int steps = 1000) : c_(c) {
    alpha_ = c.half_angle_deg * M_PI / 180;
    // The grid: geometric from s0 = 1e-5 S to S / 20 (steps of 1 % of s: the apex's terms in
    // 1 / r0 make the equations stiff there on the scale of s), then uniform to S.
    const double S = c.radius * alpha_, s0 = 1e-5 * S, s1 = 0.05 * S;
    const int n1 = 850;
    for (int i = 0; i < n1; ++i) grid_.push_back(s0 * std::pow(s1 / s0, double(i) / n1));
    for (int i = 0; i <= steps; ++i) grid_.push_back(s1 + (S - s1) * i / steps);
    const double nu = c.poisson;
    C_ = c.youngs * c.thickness / (1 - nu * nu);
    D_ = c.youngs * std::pow(c.thickness, 3) / (12 * (1 - nu * nu));
    Gs_ = c.shear_factor * c.youngs / (2 * (1 + nu)) * c.thickness;
  }

  // Classical buckling pressure of the complete sphere, 2 E t^2 / (R^2 sqrt(3 (1 - nu^2))).
  double classical_pressure() const {
    const double tr = c_.thickness / c_.radius;
    return 2 * c_.youngs * tr * tr / std::sqrt(3 * (1 - c_.poisson * c_.poisson));
  }
  // Budiansky's geometric parameter lambda = 2 [3 (1 - nu^2)]^(1/4) (H / t)^(1/2), H the rise.
  double lambda() const {
    const double H = c_.radius * (1 - std::cos(alpha_));
    return 2 * std::pow(3 * (1 - c_.poisson * c_.poisson), 0.25) * std::sqrt(H / c_.thickness);
  }

  // Back to the unloaded state (the next load_at starts Newton from it).
  void restart() { x_.setZero(); }

  // Pressure for an apex deflection w (downwards), continuing from the last solution (Newton
  // from it; a step along the path should be small against the rise). NaN when Newton fails.
  double load_at(double w) {
    Eigen::Vector3d x = x_;
    if (!shoot([&](const Eigen::Vector3d& y) { return mismatch(w, y); }, x, 1e-12, 40))
      return std::nan("");
    x_ = x;
    return x[2] * classical_pressure();
  }

 private:
  // Rim mismatch (r - r0, z - z0 over S; phi - alpha) for the unknowns (eps0 R / t,
  // kap0 R^2 / t, p / p_classical) at apex deflection w.
  Eigen::Vector3d mismatch(double w, const Eigen::Vector3d& x) const {
    const double R = c_.radius, t = c_.thickness, nu = c_.poisson, S = R * alpha_;
    const double eps0 = x[0] * t / R, kap0 = x[1] * t / (R * R), p = x[2] * classical_pressure();
    const double s0 = grid_.front();
    // Uniform apex state at s0.
    const double r00 = R * std::sin(s0 / R), phi = s0 * (1 / R + kap0);
    const double r = r00 * (1 + eps0);
    const double N = C_ * (1 + nu) * eps0, M = D_ * (1 + nu) * kap0;
    const double Fz = 0.5 * p * r * r;
    // F = r0 (N e1 + Q e3): F_z = r0 (-N sin phi + Q cos phi) fixes Q.
    const double Q = (Fz / r00 + N * std::sin(phi)) / std::cos(phi);
    double y[6] = {r,   R - w - 0.5 * (1 + eps0) * (1 / R + kap0) * s0 * s0,
                   phi, r00 * (N * std::cos(phi) + Q * std::sin(phi)),
                   Fz,  r00 * M};
    // d/ds of the state.
    auto f = [&](double s, const double* v, double* d) {
      const double r0 = R * std::sin(s / R), ph0 = s / R;
      const double c = std::cos(v[2]), sn = std::sin(v[2]);
      const double nr = v[3] / r0, nz = v[4] / r0;
      const double Nm = nr * c - nz * sn, Qs = nr * sn + nz * c, Mm = v[5] / r0;
      const double eh = v[0] / r0 - 1, kh = (sn - std::sin(ph0)) / r0;
      const double e = Nm / C_ - nu * eh, k = Mm / D_ - nu * kh, g = Qs / Gs_;
      const double Nh = C_ * (eh + nu * e), Mh = D_ * (kh + nu * k);
      const double dr = (1 + e) * c + g * sn, dz = -(1 + e) * sn + g * c;
      d[0] = dr;
      d[1] = dz;
      d[2] = 1 / R + k;
      d[3] = Nh - p * v[0] * dz;
      d[4] = p * v[0] * dr;
      d[5] = r0 * (Qs * (1 + e) - Nm * g) + Mh * c;
    };
    for (std::size_t i = 0; i + 1 < grid_.size(); ++i) {
      const double s = grid_[i], h = grid_[i + 1] - s;
      double k1[6], k2[6], k3[6], k4[6], tmp[6];
      f(s, y, k1);
      for (int j = 0; j < 6; ++j) tmp[j] = y[j] + 0.5 * h * k1[j];
      f(s + 0.5 * h, tmp, k2);
      for (int j = 0; j < 6; ++j) tmp[j] = y[j] + 0.5 * h * k2[j];
      f(s + 0.5 * h, tmp, k3);
      for (int j = 0; j < 6; ++j) tmp[j] = y[j] + h * k3[j];
      f(s + h, tmp, k4);
      for (int j = 0; j < 6; ++j) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    return {(y[0] - R * std::sin(alpha_)) / S, (y[1] - R * std::cos(alpha_)) / S, y[2] - alpha_};
  }

  NonlinearCapSpec c_;
  std::vector<double> grid_;
  double alpha_, C_, D_, Gs_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
};

}  // namespace testing
