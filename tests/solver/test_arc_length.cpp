// Arc-length path following through a limit point (issue 15): a shallow clamped circular arch
// under a dead vertical load snaps through. The SPH shell (a cylindrical strip, nu = 0, plane
// by symmetry edges, half the arch by symmetry at the crown) is followed by Crisfield's and by
// Riks's method past the limit point to a load above it, and compared with the geometrically
// exact planar beam of arch_reference.hpp (shooting with displacement control, independent of
// the core):
//   - the limit load (the first maximum of the load along the path, refined by a parabola
//     through the increments around it) within 1 %; measured -0.16 % (Crisfield and Riks) with
//     41 particles along the half arch, about the discretisation error of such strips
//     (core_hinge: 0.02-0.4 %); issue 15 asks 2 % for a limit load, 1 % still leaves room for
//     the increments' sampling of the peak;
//   - the crown deflection at the final load, on the far side of the snap, within 1 %
//     (measured -0.06 %);
//   - the path passes the limit point: the load falls after its maximum, the tangent has a
//     negative pivot there, and the final state is stable again.
// Load control on the same model stops at the limit point (so the check can fail). The path
// is the same bits for 1 and 2 threads.
#include <QtTest>
#include <cmath>
#include <omp.h>

#include "core/simulation/simulation.hpp"
#include "core/simulation/solver.hpp"
#include "tests/solver/arch_reference.hpp"
#include "tests/solver/snap_checks.hpp"
#include "tests/support/result_row.hpp"

using namespace shellsph;

namespace {

constexpr double kRadius = 10, kHalfAngle = 7, kThickness = 0.02, kYoungs = 1e9;
constexpr double kLoad = 1000;  // N/m^2, above the limit load (about 864)
// Residual tolerance: the round-off floor of this model's residual is about 1.4e-8 of the full
// load (positions at R = 10 m, spacing 0.03 m: a1 = sum N1 x loses about 2.5 digits), so 1e-8 is
// out of reach at small load factors; 1e-6 of the current load changes the deflection by less
// than 1e-6.
constexpr double kTol = 1e-6;

Case arch() {
  Case c;
  c.name = "arch";  // every case has a name (validate_case)
  c.geometry.type = GeometryType::Cylinder, c.geometry.portion = Portion::Quarter;
  c.geometry.radius = kRadius, c.geometry.half_angle_deg = kHalfAngle;
  c.geometry.thickness = kThickness;
  const double h = kRadius * kHalfAngle * M_PI / 180 / 40;  // 41 particles along the half arch
  c.geometry.length = 8 * h;                                // 5 across: square cells
  c.discretisation.count_u = 5, c.discretisation.count_v = 41;
  c.material = {kYoungs, 0.0, 1000, 5.0 / 6};
  c.supports = {{"x_min", SupportType::Symmetry},
                {"x_max", SupportType::Symmetry},
                {"phi_min", SupportType::Symmetry},
                {"phi_max", SupportType::Clamped}};
  LoadSpec p;
  p.type = LoadType::Pressure, p.magnitude = kLoad, p.direction = {0, 0, -1};
  c.loads = {p};
  c.analysis.nonlinear = true, c.analysis.static_method = StaticMethod::Implicit;
  c.analysis.tol_residual = kTol;
  return c;
}

int crown_particle(const Setup& s) {
  const ParticleSet& P = s.disc.model.particles;
  int best = 0;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.position[a][2] > P.position[best][2] + 1e-12 ||
        (std::abs(P.position[a][2] - P.position[best][2]) < 1e-12 &&
         P.position[a][0] < P.position[best][0]))
      best = static_cast<int>(a);
  return best;
}

testing::ArchSpec spec() {
  return {kRadius, kHalfAngle, kThickness, kYoungs, 5.0 / 6};
}

// Reference crown deflection at load q on the branch beyond the snap: the path continued in
// steps of H / 100 from w = 1.25 H (past the lowest load) until the load exceeds q, then
// bisection.
double far_deflection(double q) {
  const double H = kRadius * (1 - std::cos(kHalfAngle * M_PI / 180));
  testing::ArchReference ref(spec());
  testing::trace(ref, 1.25 * H, 50);
  return testing::deflection_at_load(ref, 1.25 * H, 0.01 * H, q);
}

}  // namespace

class ArcLengthTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    const double H = kRadius * (1 - std::cos(kHalfAngle * M_PI / 180));
    testing::ArchReference ref(spec());
    limit_ = testing::first_peak(testing::trace(ref, 1.5 * H, 60));
    far_ = far_deflection(kLoad);
    qInfo(
        "reference: limit load %.2f N/m^2 at crown deflection %.5f m (w/H %.3f); "
        "deflection %.5f m (w/H %.3f) at %.0f N/m^2 beyond the snap",
        limit_.load, limit_.deflection, limit_.deflection / H, far_, far_ / H, kLoad);
    QVERIFY(limit_.load > 0.6 * kLoad && limit_.load < 0.95 * kLoad);
  }

  void snapThrough_data() {
    QTest::addColumn<int>("kind");
    QTest::newRow("crisfield") << int(Solver::ArcLength::Crisfield);
    QTest::newRow("riks") << int(Solver::ArcLength::Riks);
  }
  void snapThrough() {
    QFETCH(int, kind);
    Setup s = prepare(arch());
    Solver solver(s);
    const int crown = crown_particle(s);
    std::vector<double> load, w;
    const Solver::ImplicitReport rep = solver.solve_arc_length(
        static_cast<Solver::ArcLength>(kind), 40, kTol, 400, nullptr, [&](double lambda) {
          load.push_back(lambda * kLoad), w.push_back(-solver.field_displacement(crown)[2]);
        });
    for (const std::string& n : rep.notes) qInfo("%s", n.c_str());
    QVERIFY2(rep.converged, rep.message.c_str());
    QCOMPARE(load.back(), kLoad);
    // The limit point: the first maximum of the load along the path.
    const QString fall = testing::passes_the_limit(load, 0.6);
    QVERIFY2(fall.isEmpty(), qPrintable(fall));
    const std::size_t top = testing::first_top(load);
    // Limit load refined by a parabola through the three points around the maximum.
    const double q_limit = testing::parabola_peak({w[top - 1], load[top - 1]}, {w[top], load[top]},
                                                  {w[top + 1], load[top + 1]})
                               .load;
    const double e_limit = q_limit / limit_.load - 1;
    const double e_far = w.back() / far_ - 1;
    qInfo(
        "limit load %.2f (reference %.2f, %+.3f %%), crown deflection at the end %.5f "
        "(reference %.5f, %+.3f %%), %d increments, %d iterations, %d cut back",
        q_limit, limit_.load, 100 * e_limit, w.back(), far_, 100 * e_far, rep.increments,
        rep.iterations, rep.cutbacks);
    RunStats st;  // for the report's rows (steps = Newton iterations along the path)
    st.particles = s.disc.model.particles.size();
    st.stress_points = s.kernel->tables().weight.size();
    st.steps = rep.iterations;
    const std::string name = kind == int(Solver::ArcLength::Riks) ? "riks" : "crisfield";
    testing_rows::print_row("arch " + name + ": limit load [N/m^2]", st, q_limit, limit_.load,
                            0.01);
    testing_rows::print_row("arch " + name + ": crown deflection beyond the snap [m]", st, w.back(),
                            far_, 0.01);
    QVERIFY2(std::abs(e_limit) < 0.01, qPrintable(QString("limit load error %1").arg(e_limit)));
    QVERIFY2(std::abs(e_far) < 0.01, qPrintable(QString("deflection error %1").arg(e_far)));
    QVERIFY2(testing::most_negative_pivots(rep) > 0, "no negative pivot on the unstable branch");
  }

  // The path through the limit point (indefinite tangents factorised L D L^T included) is the
  // same bits for 1 and 2 threads: the assembly sums every entry in a fixed order.
  void pathIdenticalForOneAndTwoThreads() {
    std::vector<std::vector<double>> paths;
    std::vector<std::vector<Vec3>> states;
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      Setup s = prepare(arch());
      Solver solver(s);
      const Solver::ImplicitReport rep =
          solver.solve_arc_length(Solver::ArcLength::Crisfield, 40, kTol, 20, nullptr);
      paths.push_back(rep.load_path);
      states.emplace_back();
      for (std::size_t a = 0; a < s.disc.model.particles.size(); ++a)
        states.back().push_back(solver.displacement(static_cast<int>(a)));
      QVERIFY2(testing::most_negative_pivots(rep) > 0,
               "the 20 increments should pass the limit point");
    }
    omp_set_num_threads(1);
    QCOMPARE(paths[0].size(), paths[1].size());
    for (std::size_t i = 0; i < paths[0].size(); ++i) QVERIFY(paths[0][i] == paths[1][i]);
    for (std::size_t a = 0; a < states[0].size(); ++a)
      for (int c = 0; c < 3; ++c) QVERIFY(states[0][a][c] == states[1][a][c]);
  }

  // Load control cannot pass the limit point: it stops below it and says why.
  void loadControlStopsAtTheLimit() {
    const QString msg =
        testing::load_control_stops_at_the_limit(arch(), kTol, kLoad, limit_.load, 1.01);
    QVERIFY2(msg.isEmpty(), qPrintable(msg));
  }

 private:
  testing::PathPoint limit_{};
  double far_ = 0;
};

QTEST_GUILESS_MAIN(ArcLengthTest)
#include "test_arc_length.moc"
