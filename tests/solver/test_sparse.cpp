// The SPD path of the implicit solver (core/solve/): constraints imposed by master-slave
// elimination and by the augmented Lagrangian against a dense saddle-point solve, the envelope
// Cholesky against a dense one and against CHOLMOD, the direct solvers against CG, thread
// independence of the assembly and of the factorisation, and the memory
// refusal.
#include <Eigen/Dense>
#include <QtTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <omp.h>

#include "core/io/case_json.hpp"
#include "core/simulation/simulation.hpp"
#include "core/simulation/solver.hpp"
#include "core/solve/cholmod_module.hpp"
#include "core/solve/coarse_space.hpp"
#include "core/solve/constrained.hpp"
#include "core/solve/envelope.hpp"
#include "core/solve/envelope_kernel.hpp"

using namespace shellsph;

namespace {

// A chain of n particles with 2 dofs each: springs between neighbours and a three-particle
// bending element (singular: rigid translation and rotation), made definite by constraint rows
// that, like the MLS field rows, couple the particles near the constrained one.
struct Chain {
  int n = 30;
  std::vector<int> first, sp_offset{0}, sp_index;
  solve::ConstraintRows rows;
  std::vector<double> g, r;
  Chain() {
    for (int a = 0; a <= n; ++a) first.push_back(2 * a);
    for (int e = 0; e + 2 < n; ++e) {
      for (int q = 0; q < 3; ++q) sp_index.push_back(e + q);
      sp_offset.push_back(static_cast<int>(sp_index.size()));
    }
    const double w[4] = {0.45, 0.22, 0.08, -0.02};  // banded, own particle largest
    for (int i : {0, 1, 2, n - 1}) {
      for (int c = 0; c < 2; ++c) {
        for (int j = 0; j < n; ++j)
          if (std::abs(j - i) < 4)
            rows.add_term(first[j] + c, w[std::abs(j - i)] * (c == 0 ? 1.0 : 0.7));
        rows.end_row(i);
        g.push_back(0.01 * (i + 1) * (c + 1));
      }
    }
    for (int d = 0; d < 2 * n; ++d) r.push_back(std::sin(0.3 * d + 1.0));
  }
  void local(int e, Eigen::MatrixXd& k) const {
    (void)e;
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    const double b[3] = {1, -2, 1};
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m(2 * i + c, 2 * j + c) += (c + 1.5) * b[i] * b[j];
    for (int i = 0; i < 2; ++i) {  // springs between the first two particles of the element
      m(i, i) += 2, m(2 + i, 2 + i) += 2, m(i, 2 + i) -= 2, m(2 + i, i) -= 2;
    }
    k = m;
  }
  // Dense saddle point [K C^T; C 0] [q; mu] = [r; g], full-pivot LU (independent of core/solve).
  Eigen::VectorXd reference() const {
    const int nd = 2 * n, nr = rows.size();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nd + nr, nd + nr);
    Eigen::MatrixXd k;
    for (int e = 0; e + 1 < static_cast<int>(sp_offset.size()); ++e) {
      local(e, k);
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) A(2 * e + i, 2 * e + j) += k(i, j);
    }
    Eigen::VectorXd b = Eigen::VectorXd::Zero(nd + nr);
    for (int d = 0; d < nd; ++d) b[d] = r[d];
    for (int q = 0; q < nr; ++q) {
      for (int t = rows.offset[q]; t < rows.offset[q + 1]; ++t) {
        A(nd + q, rows.dof[t]) += rows.coef[t];
        A(rows.dof[t], nd + q) += rows.coef[t];
      }
      b[nd + q] = g[q];
    }
    return A.fullPivLu().solve(b).head(nd);
  }
};

Case thin_plate() {
  Case c;
  c.name = "thin_plate";  // every case has a name (validate_case)
  c.geometry.portion = Portion::Quarter, c.geometry.thickness = 0.01;
  c.discretisation.count_u = 13, c.discretisation.count_v = 13;
  c.supports = {{"x_min", SupportType::Symmetry},
                {"y_min", SupportType::Symmetry},
                {"x_max", SupportType::Clamped},
                {"y_max", SupportType::Clamped}};
  LoadSpec p;
  p.type = LoadType::Pressure, p.magnitude = 100;
  c.loads = {p};
  c.analysis.nonlinear = false, c.analysis.static_method = StaticMethod::Implicit,
  c.analysis.tol_residual = 1e-9;
  c.analysis.tol_kinetic = 1e-14;
  c.outputs.probes = {{"centre", {0, 0, 0}}};
  return c;
}

struct Solved {
  Solver::ImplicitReport rep;
  std::vector<Vec3> u;
};

Solved solve_plate(solve::LinearSolver m, int threads) {
  omp_set_num_threads(threads);
  Setup s = prepare(thin_plate());
  Solver solver(s);
  Solved out;
  out.rep = solver.solve_implicit(1, 1e-9, 5, nullptr, m);
  for (std::size_t a = 0; a < s.disc.model.particles.size(); ++a)
    out.u.push_back(solver.field_displacement(static_cast<int>(a)));
  omp_set_num_threads(1);
  return out;
}

// The dof vector of a motion given per particle by its translation u(x) and rotation vector
// w(x) (the rotation dofs: w on each particle's rotation axes).
std::vector<double> motion(const Solver::Linearisation& L,
                           const std::function<void(const Vec3&, Vec3&, Vec3&)>& f) {
  std::vector<double> v(L.first.back(), 0.0);
  for (std::size_t a = 0; a + 1 < L.first.size(); ++a) {
    Vec3 u{0, 0, 0}, w{0, 0, 0};
    f((*L.position)[a], u, w);
    for (int c = 0; c < 3; ++c) v[L.first[a] + c] = u[c];
    for (int k = 0; k < L.nrot[a]; ++k) v[L.first[a] + 3 + k] = dot(w, L.rb[a][k]);
  }
  return v;
}

// |v - P P^T v| / |v|: what the coarse space misses of v (P's columns are orthonormal).
double projection_error(const solve::CoarseSpace& c, const std::vector<double>& v) {
  std::vector<double> vc(c.size(), 0.0);
  for (std::size_t d = 0; d < v.size(); ++d)
    for (int q = c.row_offset[d]; q < c.row_offset[d + 1]; ++q)
      vc[c.coarse_first[c.aggregate[d]] + q - c.row_offset[d]] += c.value[q] * v[d];
  double err = 0, size = 0;
  for (std::size_t d = 0; d < v.size(); ++d) {
    double pv = 0;
    for (int q = c.row_offset[d]; q < c.row_offset[d + 1]; ++q)
      pv += c.value[q] * vc[c.coarse_first[c.aggregate[d]] + q - c.row_offset[d]];
    err += (v[d] - pv) * (v[d] - pv), size += v[d] * v[d];
  }
  return std::sqrt(err / size);
}

solve::CoarseSpace coarse_space_of(const Solver::Linearisation& L, double spacing) {
  return solve::aggregate_coarse_space(*L.position, *L.director, L.rb, L.first, {}, L.first.back(),
                                       spacing, 2.5);
}

// A thin quarter plate's reference linearisation and a unit load on every deflection dof, for
// ConstrainedSolve directly.
struct PlateSystem {
  Setup s;
  Solver solver;
  Solver::Linearisation L;
  std::vector<double> r;
  explicit PlateSystem(int count)
      : s(prepare([count] {
          Case c = thin_plate();
          c.discretisation.count_u = count, c.discretisation.count_v = count;
          return c;
        }())),
        solver(s),
        L(solver.linearise(true)),
        r(L.first.back(), 0.0) {
    for (int a = 0; a + 1 < static_cast<int>(L.first.size()); ++a) r[L.first[a] + 2] = 1.0;
  }
};

// Largest |a - b| and largest |a| over the entries.
std::pair<double, double> max_difference(const std::vector<double>& a,
                                         const std::vector<double>& b) {
  double diff = 0, amax = 0;
  for (std::size_t d = 0; d < a.size(); ++d)
    amax = std::max(amax, std::abs(a[d])), diff = std::max(diff, std::abs(b[d] - a[d]));
  return {diff, amax};
}

// Sets up, factorises with `method` and solves p's system with cs (as configured by the
// caller); false with a warning when set-up or factorisation is refused.
bool solve_system(const PlateSystem& p, solve::ConstrainedSolve& cs, solve::LinearSolver method,
                  std::vector<double>& x) {
  std::string why;
  const Solver::Linearisation& L = p.L;
  if (!cs.setup(L.elements->offset, L.elements->index, L.first, L.rows, &why)) {
    qWarning("%s", why.c_str());
    return false;
  }
  cs.set_geometry(*L.position, *L.director, L.rb);
  if (!cs.factorise(L.local, method, p.s.disc.model.spacing, &why)) {
    qWarning("%s", why.c_str());
    return false;
  }
  cs.solve(p.r, L.g, x);
  return true;
}

// The 7-point Laplacian of an m x m x m grid plus a small multiple of the identity (SPD),
// upper triangle by columns, diagonal last.
solve::UpperCsc grid_laplacian(int m) {
  solve::UpperCsc k;
  k.n = m * m * m;
  k.colptr.push_back(0);
  for (int z = 0; z < m; ++z)
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) {
        const int j = (z * m + y) * m + x;
        for (int i : {j - m * m, j - m, j - 1})  // the neighbours numbered before j
          if (i >= 0 && (i != j - 1 || x > 0) && (i != j - m || y > 0))
            k.row.push_back(i), k.value.push_back(-1.0);
        k.row.push_back(j), k.value.push_back(6.01);
        k.colptr.push_back(static_cast<int>(k.row.size()));
      }
  return k;
}

std::vector<double> factor_and_solve(const solve::UpperCsc& k, int threads, double threaded_flops,
                                     double* flops = nullptr) {
  omp_set_num_threads(threads);
  solve::SpdSolver s;
  s.threaded_flops = threaded_flops;
  std::vector<double> b(k.n), x;
  for (int i = 0; i < k.n; ++i) b[i] = std::sin(0.01 * i + 0.5);
  if (!s.factorise(k, solve::LinearSolver::Direct)) return {};
  s.solve(b, x);
  if (flops) *flops = s.estimate().flops;
  omp_set_num_threads(1);
  return x;
}

// A symmetric positive definite matrix on a pattern numbered at random: a 2D grid Laplacian
// (shifted) of nx x ny in `parts` separate copies, plus `extra` random couplings inside each
// copy, with the equations shuffled. Upper triangle, rows sorted, diagonal last.
solve::UpperCsc shuffled_grid(int nx, int ny, int parts, unsigned seed) {
  const int per = nx * ny, n = per * parts;
  std::vector<int> label(n);
  for (int i = 0; i < n; ++i) label[i] = i;
  unsigned r = seed;
  auto next = [&r] { return r = r * 1664525u + 1013904223u; };
  for (int i = n - 1; i > 0; --i) std::swap(label[i], label[next() % (i + 1)]);
  std::vector<std::vector<std::pair<int, double>>> col(n);
  auto add = [&](int a, int b, double v) {
    const int i = std::min(label[a], label[b]), j = std::max(label[a], label[b]);
    col[j].push_back({i, v});
  };
  for (int p = 0; p < parts; ++p)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const int v = p * per + y * nx + x;
        if (x > 0) add(v, v - 1, -1.0);
        if (y > 0) add(v, v - nx, -1.0);
        add(v, v, 4.5);
      }
  solve::UpperCsc k;
  k.n = n;
  k.colptr.push_back(0);
  for (int j = 0; j < n; ++j) {
    std::sort(col[j].begin(), col[j].end());
    for (auto [i, v] : col[j]) k.row.push_back(i), k.value.push_back(v);
    k.colptr.push_back(static_cast<int>(k.row.size()));
  }
  return k;
}

Eigen::MatrixXd dense_of(const solve::UpperCsc& k) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(k.n, k.n);
  for (int j = 0; j < k.n; ++j)
    for (int p = k.colptr[j]; p < k.colptr[j + 1]; ++p)
      a(k.row[p], j) = a(j, k.row[p]) = k.value[p];
  return a;
}

}  // namespace

class SparseTest : public QObject {
  Q_OBJECT
 private slots:
  // Both ways of imposing the rows give the saddle-point solution (1e-10 relative: round-off
  // of a system with condition number about 1e4).
  void bothModesMatchDenseSaddlePoint() {
    const Chain ch;
    const Eigen::VectorXd ref = ch.reference();
    for (auto mode : {solve::ConstrainedSolve::Mode::Elimination,
                      solve::ConstrainedSolve::Mode::AugmentedLagrangian}) {
      solve::ConstrainedSolve cs;
      cs.force_mode = mode;
      std::string msg;
      QVERIFY2(cs.setup(ch.sp_offset, ch.sp_index, ch.first, ch.rows, &msg), msg.c_str());
      QVERIFY2(cs.factorise([&ch](int e, Eigen::MatrixXd& k) { ch.local(e, k); },
                            solve::LinearSolver::Direct, 1.0, &msg),
               msg.c_str());
      std::vector<double> dq;
      cs.solve(ch.r, ch.g, dq);
      double err = 0;
      for (int d = 0; d < 2 * ch.n; ++d) err = std::max(err, std::abs(dq[d] - ref[d]));
      QVERIFY2(err < 1e-10 * ref.cwiseAbs().maxCoeff(),
               qPrintable(QString("mode %1: error %2").arg(int(mode)).arg(err)));
      if (mode == solve::ConstrainedSolve::Mode::Elimination) {
        QCOMPARE(cs.equations(), 2 * ch.n - ch.rows.size());
        QVERIFY(cs.elimination().truncation_error(ch.rows) < 1e-13);
      } else {
        QCOMPARE(cs.equations(), 2 * ch.n);
        QVERIFY(cs.multiplier_iterations() >= 2);
      }
    }
  }
  // The coarse level of CG's preconditioner (core/solve/coarse_space.hpp): every dof in a
  // patch, P's columns orthonormal, and P holding exactly (to round-off, 1e-12) the rigid
  // motions of a curved shell (the pinched cylinder: rotation axes not along the coordinates)
  // and, on a flat plate, any quadratic deflection with the rotations of zero transverse shear
  // (the patches' bending modes); a cubic deflection it holds only approximately (the check
  // discriminates: its error is above 1e-4).
  void coarseSpaceHoldsRigidAndBendingMotions() {
    Setup cyl =
        prepare(read_case(std::string(SHELLSPH_SOURCE_DIR) + "/cases/pinched_cylinder.json"));
    Solver sc(cyl);
    const Solver::Linearisation Lc = sc.linearise(true);
    const double hc = cyl.disc.model.spacing;
    const solve::CoarseSpace cc = coarse_space_of(Lc, hc);
    const int np = static_cast<int>(Lc.first.size()) - 1;
    for (int d = 0; d < Lc.first.back(); ++d) QVERIFY(cc.aggregate[d] >= 0);
    QVERIFY2(cc.aggregates() > np / 40 && cc.aggregates() < np / 5,
             qPrintable(QString("%1 patches of %2 particles").arg(cc.aggregates()).arg(np)));
    // P^T P = I, patch by patch (the rows of one patch).
    std::vector<std::vector<int>> rows_of(cc.aggregates());
    for (int d = 0; d < Lc.first.back(); ++d) rows_of[cc.aggregate[d]].push_back(d);
    double gram_err = 0;
    for (int g = 0; g < cc.aggregates(); ++g) {
      const int m = cc.coarse_first[g + 1] - cc.coarse_first[g];
      QVERIFY(m >= 6 && m <= 9);
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
          double s = 0;
          for (int d : rows_of[g])
            s += cc.value[cc.row_offset[d] + i] * cc.value[cc.row_offset[d] + j];
          gram_err = std::max(gram_err, std::abs(s - (i == j ? 1.0 : 0.0)));
        }
    }
    QVERIFY2(gram_err < 1e-12, qPrintable(QString::number(gram_err)));
    const Vec3 t{0.3, -1.2, 0.7}, w{0.4, 0.25, -0.9}, x0{1.5, -2.0, 4.0};
    const double rigid = projection_error(
        cc, motion(Lc, [&](const Vec3& x, Vec3& u, Vec3& r) { u = t + cross(w, x - x0), r = w; }));
    QVERIFY2(rigid < 1e-12, qPrintable(QString("rigid motion: %1").arg(rigid)));

    Case c = thin_plate();
    c.discretisation.count_u = 21, c.discretisation.count_v = 21;
    Setup plate = prepare(c);
    Solver sp(plate);
    const Solver::Linearisation L = sp.linearise(true);
    const solve::CoarseSpace cp = coarse_space_of(L, plate.disc.model.spacing);
    // Deflection f(x, y) along z; zero shear: rotation (df/dy, -df/dx, 0).
    auto bending = [&](auto f, auto fx, auto fy) {
      return projection_error(cp, motion(L, [&](const Vec3& x, Vec3& u, Vec3& r) {
                                u = {0, 0, f(x[0], x[1])}, r = {fy(x[0], x[1]), -fx(x[0], x[1]), 0};
                              }));
    };
    const double quad =
        bending([](double x, double y) { return 0.5 * x * x - 0.3 * x * y + 2 * y * y; },
                [](double x, double y) { return x - 0.3 * y; },
                [](double x, double y) { return -0.3 * x + 4 * y; });
    const double cubic =
        bending([](double x, double) { return x * x * x; },
                [](double x, double) { return 3 * x * x; }, [](double, double) { return 0.0; });
    qInfo(
        "patches: cylinder %d of %d particles; projection errors: rigid %.2g, quadratic %.2g, "
        "cubic %.2g",
        cc.aggregates(), np, rigid, quad, cubic);
    QVERIFY2(quad < 1e-12, qPrintable(QString("quadratic bending: %1").arg(quad)));
    QVERIFY2(cubic > 1e-4, qPrintable(QString("cubic bending: %1").arg(cubic)));
  }
  // The coarse level cuts CG's iterations and changes nothing else: the thin plate (41 x 41
  // quarter, d/a = 0.01) by ConstrainedSolve with and without it (coarse_radius 0) reaches the
  // same solution to CG's tolerance (1e-10 relative residual: the two differ by less than 1e-6
  // of the largest displacement, as CG and CHOLMOD do above), in fewer than half the iterations.
  void coarseLevelCutsIterations() {
    PlateSystem p(41);
    int iterations[2] = {0, 0};
    std::vector<double> x[2];
    for (int with : {0, 1}) {
      solve::ConstrainedSolve cs;
      cs.coarse_radius = with ? 2.5 : 0.0;
      QVERIFY(solve_system(p, cs, solve::LinearSolver::Iterative, x[with]));
      QCOMPARE(cs.spd().coarse_size() > 0, with == 1);
      iterations[with] = cs.cg_iterations();
    }
    const auto [diff, xmax] = max_difference(x[0], x[1]);
    qInfo("CG iterations: %d without the coarse level, %d with it; difference %.3g of %.3g",
          iterations[0], iterations[1], diff, xmax);
    QVERIFY2(diff < 1e-6 * xmax, qPrintable(QString("%1 of %2").arg(diff).arg(xmax)));
    QVERIFY2(2 * iterations[1] < iterations[0],
             qPrintable(QString("%1 against %2").arg(iterations[1]).arg(iterations[0])));
  }
  // The coarse level on the master-slave elimination's reduced dofs (the slaves left out of
  // the patches' bases): CG with it agrees with the direct solver on the same eliminated system
  // to 1e-6
  // of the largest displacement, as on the augmented Lagrangian's above.
  void coarseLevelOnEliminatedDofs() {
    PlateSystem p(21);
    std::vector<double> x[2];
    for (int it : {0, 1}) {
      solve::ConstrainedSolve cs;
      cs.force_mode = solve::ConstrainedSolve::Mode::Elimination;
      QVERIFY(solve_system(p, cs, it ? solve::LinearSolver::Iterative : solve::LinearSolver::Direct,
                           x[it]));
      QCOMPARE(cs.mode(), solve::ConstrainedSolve::Mode::Elimination);
      QVERIFY(cs.equations() < p.L.first.back());  // slaves eliminated
      if (it) QVERIFY(cs.spd().coarse_size() > 0);
    }
    const auto [diff, xmax] = max_difference(x[0], x[1]);
    qInfo(
        "eliminated supports: CG with the coarse level differs from the direct solver by %.3g of "
        "%.3g",
        diff, xmax);
    QVERIFY2(diff < 1e-6 * xmax, qPrintable(QString("%1 of %2").arg(diff).arg(xmax)));
  }
  // Reverse Cuthill-McKee finds the band of a shuffled path (every row's envelope two
  // entries), and the envelope Cholesky solves shuffled grids in several separate parts (a
  // size that is no multiple of the block) as Eigen's dense Cholesky of the same matrix does
  // (1e-12 relative: round-off, the condition number being below 10). A matrix with one
  // negative diagonal entry and no couplings is refused naming that equation.
  void envelopeCholeskyMatchesDense() {
    {
      const solve::UpperCsc path = shuffled_grid(97, 1, 1, 7u);
      solve::EnvelopeCholesky e;
      e.analyse(path);
      QCOMPARE(e.entries(), 2.0 * path.n - 1);
    }
    for (auto [nx, ny, parts] : {std::array<int, 3>{13, 12, 1}, {9, 7, 3}, {1, 1, 1}}) {
      const solve::UpperCsc k = shuffled_grid(nx, ny, parts, 11u);
      solve::EnvelopeCholesky e;
      int failed = 0;
      QVERIFY(e.factorise(k, failed));
      QCOMPARE(failed, -1);
      std::vector<double> b(k.n), x(k.n);
      for (int i = 0; i < k.n; ++i) b[i] = std::cos(0.3 * i);
      e.solve(b.data(), x.data());
      const Eigen::VectorXd ref =
          dense_of(k).llt().solve(Eigen::Map<const Eigen::VectorXd>(b.data(), k.n));
      const double err =
          (Eigen::Map<const Eigen::VectorXd>(x.data(), k.n) - ref).cwiseAbs().maxCoeff();
      QVERIFY2(
          err <= 1e-12 * ref.cwiseAbs().maxCoeff(),
          qPrintable(
              QString("%1 equations: %2 of %3").arg(k.n).arg(err).arg(ref.cwiseAbs().maxCoeff())));
      QVERIFY(e.entries() < 0.5 * k.n * (k.n + 1.0) || k.n == 1);
    }
    // The arithmetic of the core's build (envelope_kernel.cpp, any x86-64) against the one the
    // factorisation used (the AVX2 and FMA module where the processor has both): the same
    // solution to round-off (1e-13 of its largest entry; measured 2e-16 of 0.89 here).
    {
      const solve::UpperCsc k = shuffled_grid(40, 30, 1, 5u);
      solve::EnvelopeCholesky e;
      int failed = 0;
      QVERIFY(e.factorise(k, failed));
      Eigen::MatrixXd a;
      e.permuted_matrix(k, a);
      Eigen::MatrixXd ref = a;
      QCOMPARE(solve::envelope_factor_blocks(ref.data(), k.n, k.n, e.last().data(), 32), -1);
      std::vector<double> b(k.n), x(k.n);
      for (int i = 0; i < k.n; ++i) b[i] = std::sin(0.7 * i);
      e.solve(b.data(), x.data());
      Eigen::VectorXd y(k.n);
      for (int i = 0; i < k.n; ++i) y[e.position()[i]] = b[i];
      ref.triangularView<Eigen::Lower>().solveInPlace(y);
      ref.triangularView<Eigen::Lower>().transpose().solveInPlace(y);
      double err = 0, xmax = 0;
      for (int i = 0; i < k.n; ++i)
        err = std::max(err, std::abs(x[i] - y[e.position()[i]])),
        xmax = std::max(xmax, std::abs(x[i]));
      qInfo("envelope: the core's arithmetic and the one in use differ by %.3g of %.3g", err, xmax);
      QVERIFY2(err <= 1e-13 * xmax, qPrintable(QString("%1 of %2").arg(err).arg(xmax)));
    }
    solve::UpperCsc d;
    d.n = 50;
    for (int j = 0; j <= d.n; ++j) d.colptr.push_back(j);
    for (int j = 0; j < d.n; ++j) d.row.push_back(j), d.value.push_back(j == 37 ? -1.0 : 2.0);
    solve::EnvelopeCholesky e;
    int failed = -1;
    QVERIFY(!e.factorise(d, failed));
    QCOMPARE(failed, 37);
  }
  // Linear thin plate with clamped (translation and rotation rows) and symmetry edges: the
  // direct solution (the envelope factorisation at this size, and CHOLMOD when made to take it)
  // is the same bits for 1 and 2 threads, so is CG's; the two direct factorisations agree to
  // round-off (1e-10 of the largest displacement; measured 5e-13, a margin for other BLAS and
  // processors), CG reaches them to its tolerance, and the explicit
  // quasi-static solution of the same discretisation agrees (independent path).
  void plateDirectIterativeThreads() {
    const Solved d1 = solve_plate(solve::LinearSolver::Direct, 1);
    const Solved d2 = solve_plate(solve::LinearSolver::Direct, 2);
    qputenv("SHELLSPH_ENVELOPE_EQUATIONS", "0");
    const Solved c1 = solve_plate(solve::LinearSolver::Direct, 1);
    const Solved c2 = solve_plate(solve::LinearSolver::Direct, 2);
    qunsetenv("SHELLSPH_ENVELOPE_EQUATIONS");
    const Solved it = solve_plate(solve::LinearSolver::Iterative, 1);
    const Solved it2 = solve_plate(solve::LinearSolver::Iterative, 2);
    QVERIFY2(d1.rep.converged, d1.rep.message.c_str());
    QVERIFY2(c1.rep.converged, c1.rep.message.c_str());
    QCOMPARE(d1.rep.solver, std::string("envelope"));
    QCOMPARE(c1.rep.solver, std::string("cholmod"));
    QCOMPARE(it.rep.solver, std::string("cg"));
    QVERIFY2(it.rep.converged, it.rep.message.c_str());
    double umax = 0, diff_it = 0, diff_direct = 0;
    for (std::size_t a = 0; a < d1.u.size(); ++a) {
      for (int c = 0; c < 3; ++c) QCOMPARE(d1.u[a][c], d2.u[a][c]);   // bitwise
      for (int c = 0; c < 3; ++c) QCOMPARE(c1.u[a][c], c2.u[a][c]);   // bitwise
      for (int c = 0; c < 3; ++c) QCOMPARE(it.u[a][c], it2.u[a][c]);  // bitwise: CG on one thread
      umax = std::max(umax, norm(d1.u[a]));
      diff_it = std::max(diff_it, norm(d1.u[a] - it.u[a]));
      diff_direct = std::max(diff_direct, norm(d1.u[a] - c1.u[a]));
    }
    qInfo("envelope and CHOLMOD differ by %.3g of %.3g", diff_direct, umax);
    QVERIFY2(
        diff_direct < 1e-10 * umax,
        qPrintable(QString("envelope and CHOLMOD differ by %1 of %2").arg(diff_direct).arg(umax)));
    QVERIFY2(diff_it < 1e-6 * umax,
             qPrintable(QString("CG differs by %1 of %2").arg(diff_it).arg(umax)));
    Case c = thin_plate();
    c.analysis.static_method = StaticMethod::KineticDamping, c.analysis.tol_residual = 1e-7;
    const RunResult exp = run_case(c);
    QCOMPARE(exp.status, RunStatus::Converged);
    const double w_exp = exp.histories.at(0).displacement.back()[2];
    const Setup s = prepare(thin_plate());
    double w_imp = 0;
    for (std::size_t a = 0; a < d1.u.size(); ++a)
      if (norm(s.disc.model.particles.position[a]) < 1e-9) w_imp = d1.u[a][2];
    QVERIFY2(std::abs(w_imp / w_exp - 1) < 1e-4,
             qPrintable(QString("%1 vs %2").arg(w_imp).arg(w_exp)));
  }
  // The BLAS under CHOLMOD runs on the OpenMP team only for factorisations of at least
  // SpdSolver::threaded_flops: below it the solution is the same bits for 1 and 2 threads
  // (solver_arc_length checks a whole path of such factorisations); above it a team of 2 gives
  // the same bits run after run and agrees with one thread to round-off (1e-12 relative, the
  // Laplacian's condition number being about 1e3).
  void threadedFactorisationsAgreeToRoundOff() {
    const solve::UpperCsc k = grid_laplacian(22);  // 10,648 equations
    double flops = 0;
    const std::vector<double> one = factor_and_solve(k, 1, 1e9, &flops);
    QVERIFY(!one.empty());
    QVERIFY2(flops > 1e7 && flops < 1e9, qPrintable(QString("%1 flop").arg(flops)));
    const std::vector<double> two_below = factor_and_solve(k, 2, 1e9);
    const std::vector<double> two = factor_and_solve(k, 2, 0);
    const std::vector<double> two_again = factor_and_solve(k, 2, 0);
    QCOMPARE(two.size(), one.size());
    double xmax = 0, diff = 0;
    for (std::size_t i = 0; i < one.size(); ++i) {
      QCOMPARE(two_below[i], one[i]);  // bitwise
      QCOMPARE(two_again[i], two[i]);  // bitwise
      xmax = std::max(xmax, std::abs(one[i]));
      diff = std::max(diff, std::abs(two[i] - one[i]));
    }
    qInfo("%.3g flop; 2 threads above the threshold differ from 1 by %.3g of %.3g", flops, diff,
          xmax);
    QVERIFY2(diff <= 1e-12 * xmax, qPrintable(QString("%1 of %2").arg(diff).arg(xmax)));
  }
  // A factor larger than the memory allowed: Direct is refused before factorising with the
  // estimate and the alternatives (the case field that selects CG, with CG's own estimate);
  // Automatic switches to CG and still converges when CG fits (the limit at a third of the
  // factor's estimate: CG needs K's values in single precision and seven vectors, a few times
  // less on this model); when not even CG fits, Automatic is refused with CG's estimate.
  // The envelope factorisation's estimate (its band of columns) is refused the same way.
  void memoryRefusal() {
    {
      qputenv("SHELLSPH_MEMORY_LIMIT", "200000");  // 0.2 MB
      const Solved e = solve_plate(solve::LinearSolver::Direct, 1);
      qunsetenv("SHELLSPH_MEMORY_LIMIT");
      QVERIFY(e.rep.failed);
      QVERIFY2(e.rep.message.find("estimated") != std::string::npos, e.rep.message.c_str());
    }
    qputenv("SHELLSPH_ENVELOPE_EQUATIONS", "0");  // the rest on CHOLMOD's symbolic analysis
    const Solved free_run = solve_plate(solve::LinearSolver::Automatic, 1);
    QCOMPARE(free_run.rep.solver, std::string("cholmod"));
    const double factor = free_run.rep.factor_bytes;
    QVERIFY(factor > 0);
    qputenv("SHELLSPH_MEMORY_LIMIT", "200000");  // 0.2 MB
    const Solved d = solve_plate(solve::LinearSolver::Direct, 1);
    QVERIFY(d.rep.failed);
    QVERIFY2(d.rep.message.find("estimated") != std::string::npos, d.rep.message.c_str());
    QVERIFY2(d.rep.message.find("analysis.linear_solver = iterative") != std::string::npos,
             d.rep.message.c_str());
    QVERIFY2(d.rep.message.find("discretisation.spacing") != std::string::npos,
             d.rep.message.c_str());
    const Solved none = solve_plate(solve::LinearSolver::Automatic, 1);
    QVERIFY(none.rep.failed);
    QVERIFY2(none.rep.message.find("the iterative solver needs an estimated") != std::string::npos,
             none.rep.message.c_str());
    qputenv("SHELLSPH_MEMORY_LIMIT", QByteArray::number(factor / 3, 'f', 0));
    const Solved a = solve_plate(solve::LinearSolver::Automatic, 1);
    qunsetenv("SHELLSPH_MEMORY_LIMIT");
    QVERIFY2(a.rep.converged, a.rep.message.c_str());
    QCOMPARE(a.rep.solver, std::string("cg"));
    qunsetenv("SHELLSPH_ENVELOPE_EQUATIONS");
    double umax = 0, diff = 0;
    for (std::size_t i = 0; i < a.u.size(); ++i)
      umax = std::max(umax, norm(free_run.u[i])),
      diff = std::max(diff, norm(a.u[i] - free_run.u[i]));
    QVERIFY2(diff < 1e-6 * umax, qPrintable(QString("CG differs by %1 of %2").arg(diff).arg(umax)));
  }
  // The exact consistent tangent of the nonlinear kernel (material + geometric parts,
  // linearised director update) equals the central-difference Jacobian of the residual in a
  // strongly deflected state (w / d about 2: membrane stresses dominate the geometric part).
  // Differences with steps 1e-6 h leave about 1e-9 of the largest entry; the bound 1e-6 is
  // far below what dropping any part gives (without the geometric part: order 1e-2).
  // Also on 2:1 cells, where the supports are elliptic (core/mls/support.hpp): the tangent uses
  // the tables' shape functions whatever their support.
  // CHOLMOD's memory (cholmod_module.cpp): a block of at least mapped_block bytes starts on a
  // 2 MB boundary (a huge page can hold it from its first byte) and, from calloc, is zero; a
  // realloc keeps the contents whichever side of the limit the old and new sizes are on, and
  // free takes both kinds. (Whether the system grants huge pages is its policy: not checked.)
  void cholmodBlocksAlignedZeroedAndMoved() {
    const solve::CholmodApi& c = solve::cholmod_module();
    const std::size_t big = c.mapped_block + 12345, small = 1000;
    constexpr std::uintptr_t k2MB = std::uintptr_t(2) << 20;
    auto* z = static_cast<unsigned char*>(c.block_calloc(big / 8 + 1, 8));
    QVERIFY(z);
    QCOMPARE(reinterpret_cast<std::uintptr_t>(z) % k2MB, std::uintptr_t(0));
    QVERIFY(std::all_of(z, z + big, [](unsigned char b) { return b == 0; }));
    auto fill = [](unsigned char* p, std::size_t n) {
      for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<unsigned char>(i * 7 + 3);
    };
    auto same = [](const unsigned char* p, std::size_t n) {
      for (std::size_t i = 0; i < n; ++i)
        if (p[i] != static_cast<unsigned char>(i * 7 + 3)) return false;
      return true;
    };
    fill(z, big);
    auto* grown = static_cast<unsigned char*>(c.block_realloc(z, 2 * big));  // mapped to mapped
    QVERIFY(grown && same(grown, big));
    auto* shrunk = static_cast<unsigned char*>(c.block_realloc(grown, small));  // to the heap
    QVERIFY(shrunk && same(shrunk, small));
    auto* back = static_cast<unsigned char*>(c.block_realloc(shrunk, big));  // heap to mapped
    QVERIFY(back && same(back, small));
    QCOMPARE(reinterpret_cast<std::uintptr_t>(back) % k2MB, std::uintptr_t(0));
    c.block_free(back);
    auto* heap = static_cast<unsigned char*>(c.block_malloc(small));
    QVERIFY(heap);
    fill(heap, small);
    QVERIFY(same(heap, small));
    c.block_free(heap);
    c.block_free(nullptr);
    QVERIFY(!c.block_calloc(SIZE_MAX / 2, 4));  // the count times the size overflows
  }

  void nonlinearTangentMatchesDifferences_data() {
    QTest::addColumn<int>("count_v");
    QTest::newRow("square cells, 5 x 5") << 5;
    QTest::newRow("2:1 cells, 5 x 9") << 9;
  }
  void nonlinearTangentMatchesDifferences() {
    QFETCH(int, count_v);
    Case c = thin_plate();
    c.discretisation.count_u = 5, c.discretisation.count_v = count_v;
    c.analysis.nonlinear = true;
    c.loads[0].magnitude = 1e6;
    Setup s = prepare(c);
    Solver solver(s);
    const Solver::ImplicitReport rep = solver.solve_implicit(4, 1e-8, 30, nullptr);
    QVERIFY2(rep.converged, rep.message.c_str());
    double wmax = 0;
    for (std::size_t a = 0; a < s.disc.model.particles.size(); ++a)
      wmax = std::max(wmax, std::abs(solver.field_displacement(static_cast<int>(a))[2]));
    QVERIFY2(wmax > 0.01, qPrintable(QString::number(wmax)));  // w / d > 1
    const Eigen::MatrixXd ke = solver.dense_tangent(true);
    const Eigen::MatrixXd kd = solver.dense_tangent(false);
    const double scale = kd.cwiseAbs().maxCoeff();
    const double err = (ke - kd).cwiseAbs().maxCoeff();
    QVERIFY2(err < 1e-6 * scale, qPrintable(QString("tangent error %1 of %2").arg(err).arg(scale)));
    // The state matters (so the check above can fail): the tangent of the undeformed plate
    // differs from it by much more than the tolerance.
    Setup s0 = prepare(c);
    Solver undeformed(s0);
    const double change = (undeformed.dense_tangent(true) - ke).cwiseAbs().maxCoeff();
    QVERIFY2(change > 1e-3 * scale, qPrintable(QString("%1").arg(change / scale)));
  }
};

QTEST_GUILESS_MAIN(SparseTest)
#include "test_sparse.moc"
