#include "core/analysis/stability.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/shell/rotation.hpp"
#include "core/simulation/solver.hpp"
#include "core/solve/assembly.hpp"
#include "core/solve/elimination.hpp"

namespace shellsph::analysis {
namespace {

std::string fmt(double v, int prec = 3) {
  std::ostringstream s;
  s.precision(prec);
  s << v;
  return s.str();
}

// The scaled problem at one state: the solver's linearisation (its dofs, support rows and
// exact tangent, the same Newton factorises) and K assembled on the dofs (upper triangle, by the
// solver's own assembler: no constraint eliminated, in parallel, without a list of every
// contribution) with the rotations scaled by the spacing h (S = diag(1, 1/h): K_h = S K S in
// N/m), for the Rayleigh quotients.
struct Problem {
  Solver::Linearisation lin;
  int ndof = 0;
  solve::UpperCsc K;      // K on the full dofs, unscaled
  Eigen::VectorXd scale;  // S: 1 on translations, 1/h on rotations

  // K_h X = S K S X (K symmetric, its upper triangle stored).
  Eigen::MatrixXd times(const Eigen::MatrixXd& X) const {
    const Eigen::MatrixXd SX = scale.asDiagonal() * X;
    Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(X.rows(), X.cols());
    for (int j = 0; j < K.n; ++j)
      for (int k = K.colptr[j]; k < K.colptr[j + 1]; ++k) {
        const int i = K.row[k];
        const double v = K.value[k];
        Y.row(i) += v * SX.row(j);
        if (i != j) Y.row(j) += v * SX.row(i);
      }
    return scale.asDiagonal() * Y;
  }
};

Problem problem_at(const Solver& solver, bool reference) {
  Problem pr;
  pr.lin = solver.linearise(reference);
  const std::vector<int>& first = pr.lin.first;
  const std::size_t n = first.size() - 1;
  pr.ndof = first[n];
  const double h = solver.setup().disc.model.spacing;
  pr.scale = Eigen::VectorXd::Ones(pr.ndof);
  for (std::size_t a = 0; a < n; ++a)
    for (int d = first[a] + 3; d < first[a + 1]; ++d) pr.scale[d] = 1.0 / h;
  solve::Elimination none;  // no rows: every dof its own master
  none.build(first, solve::ConstraintRows{}, nullptr);
  const NeighbourList& E = *pr.lin.elements;
  solve::Assembler assembler(E.offset, E.index, first);
  assembler.set_elimination(none);
  pr.K = assembler.assemble(pr.lin.local);
  return pr;
}

struct Eigenpairs {
  bool ok = false;
  std::string why;
  int negative = 0;
  std::vector<double> values;  // nearest zero, ascending
  Eigen::MatrixXd vectors;     // columns, same order
};

// Eigenvalues of K on the null space of C nearest zero, and the inertia: the solver's
// constrained factorisation (core/solve/constrained.hpp: SPD by master-slave elimination or
// an augmented Lagrangian, CHOLMOD; L D L^T when it is indefinite, whose negative pivots count
// the negative eigenvalues on the supports' null space by Sylvester's law of inertia).
Eigenpairs nearest_zero(const Solver& solver, const Problem& pr, int modes, int max_iterations,
                        double tolerance) {
  Eigenpairs out;
  const int n = pr.ndof;
  solve::ConstrainedSolve cs;
  cs.spd().allow_indefinite = true;
  std::string why;
  if (!cs.setup(pr.lin.elements->offset, pr.lin.elements->index, pr.lin.first, pr.lin.rows, &why) ||
      !cs.factorise(pr.lin.local, solve::LinearSolver::Direct, solver.setup().disc.model.spacing,
                    &why)) {
    out.why = "the factorisation of the tangent failed (" + why + ")";
    return out;
  }
  out.negative = cs.spd().negative_pivots();
  // K_h y = b on the supports' null space: K (S y) = S^-1 b, C (S y) = 0.
  const std::vector<double> zero(pr.lin.g.size(), 0.0);
  std::vector<double> r(n), x;
  auto solve = [&](const Eigen::VectorXd& b) {
    for (int i = 0; i < n; ++i) r[i] = b[i] / pr.scale[i];
    cs.solve(r, zero, x);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) y[i] = x[i] / pr.scale[i];
    return y;
  };
  const int p = std::min(n, std::max(modes, out.negative + 2));
  Eigen::MatrixXd X(n, p);
  unsigned seed = 2024u;
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < n; ++i) {
      seed = seed * 1664525u + 1013904223u;
      X(i, j) = (seed >> 8) / 16777216.0 - 0.5;
    }
  Eigen::VectorXd prev = Eigen::VectorXd::Constant(p, INFINITY);
  Eigen::VectorXd theta;
  Eigen::MatrixXd V;
  for (int it = 0; it < max_iterations; ++it) {
    Eigen::MatrixXd Y(n, p);
    for (int j = 0; j < p; ++j) Y.col(j) = solve(X.col(j));
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Y);
    const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, p);
    const Eigen::MatrixXd H = Q.transpose() * pr.times(Q);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (H + H.transpose()));
    // order by distance from zero (what inverse iteration converges to first), then report
    std::vector<int> order(p);
    for (int j = 0; j < p; ++j) order[j] = j;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return std::abs(es.eigenvalues()[a]) < std::abs(es.eigenvalues()[b]);
    });
    theta.resize(p), V.resize(p, p);
    for (int j = 0; j < p; ++j)
      theta[j] = es.eigenvalues()[order[j]], V.col(j) = es.eigenvectors().col(order[j]);
    X = Q * V;
    // converged: the wanted values (all but the last, the slowest) settle
    const int want = std::max(1, p - 1);
    double change = 0;
    for (int j = 0; j < want; ++j)
      change =
          std::max(change, std::abs(theta[j] - prev[j]) / std::max(std::abs(theta[j]), 1e-300));
    prev = theta;
    if (change < tolerance) break;
  }
  // ascending values among those found
  std::vector<int> order(p);
  for (int j = 0; j < p; ++j) order[j] = j;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return theta[a] < theta[b]; });
  out.vectors.resize(n, p);
  for (int j = 0; j < p; ++j)
    out.values.push_back(theta[order[j]]), out.vectors.col(j) = X.col(order[j]);
  out.ok = true;
  return out;
}

}  // namespace

StabilityReport check_stability(Solver& solver, const StabilityOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const Setup& s = solver.setup();
  const ParticleSet& P = s.disc.model.particles;
  const std::size_t n = P.size();
  const double h = s.disc.model.spacing;
  StabilityReport rep;
  const Problem loaded = problem_at(solver, false);
  const Eigenpairs e =
      nearest_zero(solver, loaded, options.modes, options.max_iterations, options.tolerance);
  const Problem unloaded = problem_at(solver, true);
  const Eigenpairs e0 =
      nearest_zero(solver, unloaded, 2, options.max_iterations, options.tolerance);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!e.ok || !e0.ok) {
    rep.message = "stability not checked: " + (e.ok ? e0.why : e.why);
    return rep;
  }
  rep.negative = e.negative;
  rep.lowest = e.values;
  rep.unloaded = e0.values.front();
  const double lowest = e.values.front();
  rep.ratio = rep.unloaded != 0 ? lowest / rep.unloaded : 0;
  const bool negative = e.negative > 0 || lowest < -1e-6 * std::abs(rep.unloaded);
  rep.verdict = negative
                    ? Stability::Unstable
                    : (rep.ratio < kNearSingular ? Stability::NearSingular : Stability::Stable);
  // The mode of the lowest eigenvalue, largest displacement (rotations x h) one spacing.
  const Eigen::VectorXd v = e.vectors.col(0);
  Frame& f = rep.mode;
  f.time = solver.time(), f.step = solver.steps();
  f.displacement.assign(n, {0, 0, 0}), f.rotation.assign(n, {0, 0, 0});
  double big = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const int o = loaded.lin.first[a];
    f.displacement[a] = {v[o], v[o + 1], v[o + 2]};
    Vec3 th{0, 0, 0};
    for (int k = 0; k < loaded.lin.nrot[a]; ++k) th = th + (v[o + 3 + k] / h) * loaded.lin.rb[a][k];
    f.rotation[a] = th;
    big = std::max({big, norm(f.displacement[a]), h * norm(th)});
  }
  const double scale = big > 0 ? h / big : 0;
  for (std::size_t a = 0; a < n; ++a)
    f.displacement[a] = scale * f.displacement[a], f.rotation[a] = scale * f.rotation[a];
  f.membrane.assign(n, {0, 0, 0}), f.moment.assign(n, {0, 0, 0}), f.shear.assign(n, {0, 0});
  f.von_mises_top.assign(n, 0), f.von_mises_mid.assign(n, 0), f.von_mises_bottom.assign(n, 0);
  std::string values;
  for (std::size_t k = 0; k < std::min<std::size_t>(3, e.values.size()); ++k)
    values += (k ? ", " : "") + fmt(e.values[k], 4);
  const std::string tail = "lowest tangent eigenvalue " + fmt(lowest, 4) +
                           " N/m = " + fmt(rep.ratio, 3) + " x the unloaded " +
                           fmt(rep.unloaded, 4) + " N/m (nearest zero: " + values +
                           "; rotations scaled by the spacing " + fmt(h) + " m)";
  switch (rep.verdict) {
    case Stability::Unstable:
      rep.message = "UNSTABLE equilibrium: " + std::to_string(std::max(1, e.negative)) +
                    " negative tangent eigenvalue(s), " + tail +
                    ": a saddle of the energy, not a stable state (a bifurcation has been passed, "
                    "or a spurious mode of the discretisation); the mode is in the results";
      break;
    case Stability::NearSingular:
      rep.message = "NEAR-SINGULAR tangent: " + tail +
                    ": a bifurcation or limit point is close, or a mode is unrestrained; the mode "
                    "is in the results";
      break;
    default:
      rep.message = "stable: " + tail;
      break;
  }
  return rep;
}

}  // namespace shellsph::analysis
