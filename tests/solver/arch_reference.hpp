#pragma once
// Independent reference for snap-through: a shallow circular arch (radius R, half opening angle
// alpha, thickness t, unit width, nu = 0), both ends clamped, under a dead vertical load q per
// unit reference arc length, as a geometrically exact planar beam (Reissner: extension, shear
// and bending, EA = E t, GA = k E t / 2, EI = E t^3 / 12). Half the arch, s from the crown
// (s = 0) to the support (s = S = R alpha), with the state
//   y, z (position), theta (tangent angle), N = (Ny, Nz) (force of the part beyond s on the
//   part before it), M (its moment),
//   N' = (0, q), M' = -(y' Nz - z' Ny), theta' = -1/R + M / EI,
//   (y', z') = (1 + eps) (cos, sin) theta + gamma (-sin, cos) theta,
//   eps = N . t / EA, gamma = N . n / GA.
// The crown is a symmetry section: y = 0, theta = 0, Nz = 0, and its height is prescribed
// (displacement control, so the path runs through the limit point). The unknowns Ny(0), M(0)
// and q are found by Newton's method on the support's conditions y(S), z(S), theta(S) (the
// clamped reference position and angle); RK4 with 2000 steps. It shares no code with the core.
// A reference model of path_reference.hpp (trace, first_peak, deflection_at_load).
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "tests/solver/path_reference.hpp"

namespace testing {

struct ArchSpec {
  double radius, half_angle_deg, thickness, youngs, shear_factor;
};

class ArchReference {
 public:
  explicit ArchReference(const ArchSpec& a, int steps = 2000) : a_(a), steps_(steps) {
    alpha_ = a.half_angle_deg * M_PI / 180;
    EA_ = a.youngs * a.thickness, GA_ = a.shear_factor * a.youngs / 2 * a.thickness;
    EI_ = a.youngs * std::pow(a.thickness, 3) / 12;
  }

  // Back to the unloaded state (the next load_at starts Newton from it).
  void restart() { x_.setZero(); }

  // Load q (N/m per unit width, downwards) for a crown deflection w (downwards), continuing
  // from the last solution.
  double load_at(double w) {
    Eigen::Vector3d x = x_;
    shoot([&](const Eigen::Vector3d& y) { return mismatch(w, y); }, x, 1e-13 * a_.radius, 50);
    x_ = x;
    return x[2] * scale_q();
  }

 private:
  double scale_q() const { return EI_ / std::pow(a_.radius * alpha_, 3); }
  double scale_n() const { return EI_ / std::pow(a_.radius * alpha_, 2); }
  double scale_m() const { return EI_ / (a_.radius * alpha_); }

  // Support mismatch (y, z, theta at S minus the clamped values) for unknowns (Ny0, M0, q) in
  // the scaled units above.
  Eigen::Vector3d mismatch(double w, const Eigen::Vector3d& x) const {
    const double R = a_.radius, S = R * alpha_, q = x[2] * scale_q();
    double s[6] = {0, R - w, 0, x[0] * scale_n(), 0, x[1] * scale_m()};  // y z theta Ny Nz M
    auto f = [&](const double* v, double* d) {
      const double c = std::cos(v[2]), sn = std::sin(v[2]);
      const double eps = (v[3] * c + v[4] * sn) / EA_, gam = (-v[3] * sn + v[4] * c) / GA_;
      d[0] = (1 + eps) * c - gam * sn;
      d[1] = (1 + eps) * sn + gam * c;
      d[2] = -1 / R + v[5] / EI_;
      d[3] = 0;
      d[4] = q;
      d[5] = -(d[0] * v[4] - d[1] * v[3]);
    };
    const double h = S / steps_;
    for (int i = 0; i < steps_; ++i) {
      double k1[6], k2[6], k3[6], k4[6], t[6];
      f(s, k1);
      for (int j = 0; j < 6; ++j) t[j] = s[j] + 0.5 * h * k1[j];
      f(t, k2);
      for (int j = 0; j < 6; ++j) t[j] = s[j] + 0.5 * h * k2[j];
      f(t, k3);
      for (int j = 0; j < 6; ++j) t[j] = s[j] + h * k3[j];
      f(t, k4);
      for (int j = 0; j < 6; ++j) s[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    return {(s[0] - R * std::sin(alpha_)) / S, (s[1] - R * std::cos(alpha_)) / S, s[2] + alpha_};
  }

  ArchSpec a_;
  int steps_;
  double alpha_, EA_, GA_, EI_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
};

}  // namespace testing
