// Resultants averaged from the stress points to the particles in the particle's frame
// (core/simulation/frames.cpp): on a shape whose local frames turn from point to point, each
// stress point's n, m and q must be rotated into the particle's frame before they are added.
//
// The shape: a quarter annulus (inner radius b = 0.2 m, outer a = 0.5 m, thickness 0.01 m,
// E = 1 GPa, nu = 0.3), whose frames are polar (tangent1 along the hoop, tangent2 radial), under
// internal pressure p = 1 MPa: a line load p t on the inner edge pointing away from the centre,
// the outer edge free, symmetry on sym_x and sym_y, u3 held at one point. Linear static.
// Reference: Lame's plane-stress solution (independent of the code), in polar components
//   sigma_r = A - B / r^2, sigma_theta = A + B / r^2, A = p b^2 / (a^2 - b^2), B = A a^2,
// turned into each particle's own frame (tangent1, tangent2) in the test, n = sigma t.
//
// Two checks:
//  - a uniform field given at the stress points, each in its own frame, averaged to the
//    particles must be the same field in each particle's frame to round-off (1e-12 of its size:
//    equal tensors, each turned exactly). Measured 1.4e-15; the old average (the stress points'
//    components added as they were) is wrong by 0.055 of |n| on this layout, and the test asks
//    for more than 0.01 there, so that the shape does turn its frames enough to check the
//    rotation (the old average would fail the first check: 0.055 against 1e-12);
//  - the whole run against Lame: the largest difference of n11, n22, n12 from Lame's, over p t,
//    at the particles off the edges (the edge particles' one-sided averages have an error of
//    their own, see test_plate_hole's ligament). Measured (session 7, ROW lines), spacing 0.025 /
//    0.0125 m: 2.09 % / 1.33 % (1.57 x), the error of the particles next to the inner edge where
//    the hoop stress varies fastest. TOL_FIELD 4 %: about twice the measured error. At half the
//    spacing the error must fall by 1.3 x at least (it converges slowly: the particles next to
//    the inner edge have part of their support cut off by it). The old, unrotated average
//    measured 1.62 % / 1.20 % (1.35 x) here: on an axisymmetric field in polar frames each
//    stress point's polar components are the field's own at its radius, so adding them unturned
//    happens to smooth only along the radius, while the consistent average smooths the
//    Cartesian components, which also vary around the ring; it passes this check too (the
//    uniform field above is what tells the two apart).
// The moments stay zero (an in-plane problem), within the same measure.
#include <QtTest>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/simulation/particle_average.hpp"
#include "core/simulation/simulation.hpp"
#include "core/simulation/solver.hpp"
#include "tests/support/result_row.hpp"

using namespace shellsph;

namespace {

constexpr double kB = 0.2, kA = 0.5, kT = 0.01, kE = 1e9, kP = 1e6;
constexpr double TOL_FIELD = 0.04;
constexpr double MIN_CONVERGENCE = 1.3;

Case lame(double spacing) {
  Case c;
  c.name = "lame";
  auto& g = c.geometry;
  g.type = GeometryType::Annulus, g.portion = Portion::Quarter;
  g.radius = kA, g.inner_radius = kB, g.thickness = kT;
  c.material = {kE, 0.3, 7800, 5.0 / 6};
  c.discretisation.spacing = spacing;
  SupportSpec hold;
  hold.type = SupportType::Constraint, hold.on = SupportTarget::Point;
  hold.location = {0.35, 0.35, 0}, hold.fix = {"u3"};
  c.supports = {{"sym_x", SupportType::Symmetry}, {"sym_y", SupportType::Symmetry}, hold};
  // Edge-local component 2 is the in-plane normal pointing out of the shell: at the inner edge
  // towards the centre, so the pressure pushing the ring outwards is -p t along it.
  LoadSpec q;
  q.type = LoadType::LineLoad, q.edge = "inner", q.axes = Axes::EdgeLocal;
  q.direction = {0, -kP * kT, 0};
  c.loads = {q};
  c.analysis.nonlinear = false, c.analysis.static_method = StaticMethod::Implicit;
  c.analysis.tol_residual = 1e-10;
  return c;
}

struct FieldError {
  double membrane = 0;  // max |n_ij - Lame| / (p t), particles off the edges
  double moment = 0;    // max |m_ij| / (p t * 1 m)
  int particles = 0;
  RunStats stats;
};

FieldError lame_error(double spacing) {
  const RunResult r = run_case(lame(spacing));
  if (r.status != RunStatus::Converged) qFatal("%s", r.message.c_str());
  const ShellModel& m = *r.model;
  const Frame& f = r.frames.back();
  std::vector<char> on_edge(m.particles.size(), 0);
  for (const auto& [name, list] : m.edges)
    for (int a : list) on_edge[std::size_t(a)] = 1;
  const double A = kP * kB * kB / (kA * kA - kB * kB), B = A * kA * kA;
  FieldError e;
  e.stats = r.stats;
  for (std::size_t a = 0; a < m.particles.size(); ++a) {
    if (on_edge[a]) continue;
    const Vec3& X = m.particles.position[a];
    const double rad = std::hypot(X[0], X[1]);
    const Vec3 er{X[0] / rad, X[1] / rad, 0}, et{-X[1] / rad, X[0] / rad, 0};
    const double nr = kT * (A - B / (rad * rad)), nt = kT * (A + B / (rad * rad));
    // Lame's membrane force tensor N = nr er er + nt et et in the particle's frame.
    const Vec3 &t1 = m.particles.tangent1[a], &t2 = m.particles.tangent2[a];
    const auto comp = [&](const Vec3& u, const Vec3& v) {
      return nr * dot(u, er) * dot(v, er) + nt * dot(u, et) * dot(v, et);
    };
    const double want[3] = {comp(t1, t1), comp(t2, t2), comp(t1, t2)};
    for (int i = 0; i < 3; ++i) {
      e.membrane = std::max(e.membrane, std::abs(f.membrane[a][i] - want[i]) / (kP * kT));
      e.moment = std::max(e.moment, std::abs(f.moment[a][i]) / (kP * kT));
    }
    ++e.particles;
  }
  return e;
}

const FieldError& coarse() {
  static const FieldError e = lame_error(0.025);
  return e;
}
const FieldError& fine() {
  static const FieldError e = lame_error(0.0125);
  return e;
}

// Components (t11, t22, t12) in the frame (e1, e2) of the symmetric in-plane tensor with
// global components (xx, yy, xy).
Vec3 in_frame(const std::array<double, 3>& g, const Vec3& e1, const Vec3& e2) {
  const auto c = [&](const Vec3& u, const Vec3& v) {
    return g[0] * u[0] * v[0] + g[1] * u[1] * v[1] + g[2] * (u[0] * v[1] + u[1] * v[0]);
  };
  return {c(e1, e1), c(e2, e2), c(e1, e2)};
}

}  // namespace

class TestFrameAverage : public QObject {
  Q_OBJECT
 private slots:
  // A uniform field given at the stress points of the quarter annulus (polar frames), each in
  // its own frame: averaged to the particles it must be the same field in each particle's
  // frame, to round-off (1e-12 of its size: the average of equal tensors, each turned exactly).
  // The old average (components added as they were) is computed beside it: its error shows
  // how far the frames turn within a support on this layout (measured 0.41 of |n| at spacing
  // 0.025; the test asks for more than 1 %, so that the shape does check the rotation).
  void uniform_field_in_the_particle_frames() {
    const Setup s = prepare(lame(0.025));
    const shell::Tables& T = s.kernel->tables();
    const ParticleSet& P = s.disc.model.particles;
    const StressPointSet& Q = s.disc.model.stress_points;
    const std::array<double, 3> n{3.0, -1.0, 1.5}, m{-0.4, 0.9, 0.7};  // xx, yy, xy
    const std::array<double, 2> q{2.0, -0.5};                          // x, y
    shell::Resultants res;
    for (std::size_t k = 0; k < Q.size(); ++k) {
      const Vec3 &t1 = Q.tangent1[k], &t2 = Q.tangent2[k];
      res.membrane.push_back(in_frame(n, t1, t2)), res.moment.push_back(in_frame(m, t1, t2));
      res.shear.push_back({q[0] * t1[0] + q[1] * t1[1], q[0] * t2[0] + q[1] * t2[1]});
    }
    const ParticleResultants avg = average_to_particles(T, P, Q, res);
    QCOMPARE(avg.membrane.size(), P.size());
    double err = 0, old_err = 0;
    const double size = 3.5;  // the largest component of n, m or q
    for (std::size_t a = 0; a < P.size(); ++a) {
      const Vec3 &t1 = P.tangent1[a], &t2 = P.tangent2[a];
      const Vec3 wn = in_frame(n, t1, t2), wm = in_frame(m, t1, t2);
      const std::array<double, 2> wq{q[0] * t1[0] + q[1] * t1[1], q[0] * t2[0] + q[1] * t2[1]};
      for (int i = 0; i < 3; ++i)
        err = std::max(
            {err, std::abs(avg.membrane[a][i] - wn[i]), std::abs(avg.moment[a][i] - wm[i])});
      for (int i = 0; i < 2; ++i) err = std::max(err, std::abs(avg.shear[a][i] - wq[i]));
    }
    // The old average of the membrane forces: the stress points' components as they were.
    std::vector<Vec3> sum(P.size(), {0, 0, 0});
    std::vector<double> wsum(P.size(), 0);
    for (std::size_t k = 0; k < T.weight.size(); ++k)
      for (int j = T.nb.offset[k]; j < T.nb.offset[k + 1]; ++j) {
        const double w = T.weight[k] * std::abs(T.N[j]);
        sum[T.nb.index[j]] = sum[T.nb.index[j]] + w * res.membrane[k];
        wsum[T.nb.index[j]] += w;
      }
    for (std::size_t a = 0; a < P.size(); ++a) {
      const Vec3 wn = in_frame(n, P.tangent1[a], P.tangent2[a]);
      for (int i = 0; i < 3; ++i)
        old_err = std::max(old_err, std::abs(sum[a][i] / wsum[a] - wn[i]));
    }
    std::printf(
        "uniform field on %zu particles: rotated average max error %.2e of |n|, "
        "unrotated %.3f\n",
        P.size(), err / size, old_err / size);
    QVERIFY2(err < 1e-12 * size, qPrintable(QString::number(err)));
    QVERIFY2(old_err > 0.01 * size, qPrintable(QString::number(old_err)));
  }

  void lame_field_in_the_particle_frames() {
    const FieldError& c = coarse();
    std::printf(
        "lame spacing 0.025: %d particles off the edges, max |n - Lame| / (p t) = %.4f, "
        "max |m| / (p t m) = %.2e\n",
        c.particles, c.membrane, c.moment);
    testing_rows::print_row("Lame ring n, spacing 0.025 (max error / p t)", c.stats, 1 + c.membrane,
                            1, TOL_FIELD);
    QVERIFY(c.particles > 50);
    QVERIFY2(c.membrane < TOL_FIELD, qPrintable(QString::number(c.membrane)));
    QVERIFY2(c.moment < TOL_FIELD, qPrintable(QString::number(c.moment)));
  }

  void lame_field_converges() {
    const FieldError &c = coarse(), &f = fine();
    std::printf(
        "lame spacing 0.0125: %d particles off the edges, max |n - Lame| / (p t) = %.4f "
        "(%.2f x smaller than at 0.025)\n",
        f.particles, f.membrane, c.membrane / f.membrane);
    testing_rows::print_row("Lame ring n, spacing 0.0125 (max error / p t)", f.stats,
                            1 + f.membrane, 1, 0);
    QVERIFY2(c.membrane / f.membrane > MIN_CONVERGENCE,
             qPrintable(QString("%1 -> %2").arg(c.membrane).arg(f.membrane)));
  }
};

QTEST_GUILESS_MAIN(TestFrameAverage)
#include "test_frame_average.moc"
