#pragma once
// What the snap-through references (arch_reference.hpp, cap_reference.hpp, shallow_cap_fd.hpp)
// and the arc-length tests do alike with a load-deflection path, written once: tracing a path
// of a reference under displacement control, locating its first maximum (the limit point) and
// continuing it beyond the snap to a given load.
//
// And the Newton iteration the shooting references share (shoot).
//
// A reference model is anything with
//   restart()       back to the unloaded state,
//   load_at(w)      the load at the prescribed deflection w, Newton's method continued from the
//                   last solution (so called with w growing in steps small against the rise).
#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <vector>

namespace testing {

struct PathPoint {
  double deflection;  // the prescribed (control) deflection, m, in the load's direction
  double load;        // the load that holds it
};

// Newton's method on a shooting problem of three unknowns x (the free initial values and the
// load, scaled to order one) with a forward-difference Jacobian (steps 1e-7 (1 + |x_k|)): at
// most `iterations` Newton steps, until |mismatch(x)| < tol. False when it did not converge or
// the mismatch stopped being finite; x is left at the last iterate.
template <class Mismatch>
bool shoot(const Mismatch& mismatch, Eigen::Vector3d& x, double tol, int iterations) {
  for (int it = 0; it < iterations; ++it) {
    const Eigen::Vector3d f = mismatch(x);
    if (!f.allFinite()) return false;
    if (f.norm() < tol) return true;
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d xp = x;
      const double h = 1e-7 * (1 + std::abs(x[k]));
      xp[k] += h;
      J.col(k) = (mismatch(xp) - f) / h;
    }
    x -= J.fullPivLu().solve(f);
  }
  return mismatch(x).norm() < tol;
}

// The vertex of the parabola through three points of a path (any spacing in deflection); the
// middle point when the three are not concave.
inline PathPoint parabola_peak(const PathPoint& a, const PathPoint& b, const PathPoint& c) {
  const double d_ab = (b.load - a.load) / (b.deflection - a.deflection);
  const double d_bc = (c.load - b.load) / (c.deflection - b.deflection);
  const double curvature = (d_bc - d_ab) / (c.deflection - a.deflection);
  if (!(curvature < 0)) return b;
  const double slope = d_ab + curvature * (b.deflection - a.deflection);  // at b
  const double shift = -slope / (2 * curvature);
  return {b.deflection + shift, b.load - slope * slope / (4 * curvature)};
}

// The first maximum of the load along a path (parabola through the three points around it);
// {0, 0} when the path has none.
inline PathPoint first_peak(const std::vector<PathPoint>& p) {
  for (std::size_t i = 1; i + 1 < p.size(); ++i)
    if (p[i].load >= p[i - 1].load && p[i].load > p[i + 1].load)
      return parabola_peak(p[i - 1], p[i], p[i + 1]);
  return {0, 0};
}

// The path of a reference in n equal steps of deflection up to w_max, from the unloaded state.
template <class Model>
std::vector<PathPoint> trace(Model& model, double w_max, int n) {
  model.restart();
  std::vector<PathPoint> out;
  for (int i = 1; i <= n; ++i) {
    const double w = w_max * i / n;
    out.push_back({w, model.load_at(w)});
  }
  return out;
}

// The limit point refined: the path in n_coarse steps up to w_max, then again from the unloaded
// state up to the step before its maximum and on over the two coarse steps around it in n_fine
// steps (the same Newton starting points as the coarse path); the first maximum of the fine
// part. {0, 0} when the coarse path has no maximum.
template <class Model>
PathPoint refined_peak(Model& model, double w_max, int n_coarse, int n_fine) {
  const std::vector<PathPoint> p = trace(model, w_max, n_coarse);
  std::size_t top = 0;
  while (top + 1 < p.size() && p[top + 1].load >= p[top].load) ++top;
  if (top == 0 || top + 1 >= p.size()) return {0, 0};
  const double dw = w_max / n_coarse, w0 = p[top - 1].deflection;
  model.restart();
  for (int i = 1; i <= n_coarse && w_max * i / n_coarse <= w0 + 1e-15; ++i)
    model.load_at(w_max * i / n_coarse);
  std::vector<PathPoint> fine;
  for (int i = 0; i <= n_fine; ++i) {
    const double w = w0 + 2 * dw * i / n_fine;
    fine.push_back({w, model.load_at(w)});
  }
  return first_peak(fine);
}

// The deflection at which the path, already traced to `from` (beyond the lowest load after the
// snap), regains the load q: continued in steps `step` until the load exceeds q, then 40
// bisections.
template <class Model>
double deflection_at_load(Model& model, double from, double step, double q) {
  double lo = from, hi = from;
  while (model.load_at(hi) < q) lo = hi, hi += step;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (model.load_at(mid) > q ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace testing
