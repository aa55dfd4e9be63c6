// Snap-through of a shallow clamped spherical cap under a uniform follower pressure (issue 15),
// found by arc length and compared with the geometrically exact axisymmetric shell of
// cap_reference.hpp (shooting along the meridian with the apex deflection prescribed,
// independent of the core; itself checked in test_cap_reference.cpp).
// Cap: R = 1 m, half angle 10 deg (rise H = 15.19 mm), t = 5 mm, E = 70 GPa, nu = 0.3, k = 5/6,
// rim clamped; Budiansky's lambda = 2 [3 (1 - nu^2)]^(1/4) (H / t)^(1/2) = 4.48, below the
// lambda of about 5.5 above which a non-axisymmetric bifurcation comes before the axisymmetric
// snap of a clamped cap (Huang 1964); the quarter model with its symmetry planes still admits
// the n = 2 and 4 modes: the path is checked to stay axisymmetric (below).
// The SPH quarter (spacing 0.01 m; CAP_SPACING overrides it) is followed by Crisfield's and Riks's
// methods past the limit point to the load kLoad on the far branch:
//   - the limit load (the first maximum of the pressure along the path, refined by a cubic
//     through the increments around it in the apex deflection) within 2 %, the figure of
//     issue 15; measured -0.27 % (Crisfield and Riks) with 324 particles. Most of it is the
//     increments' sampling of the peak (steps of about 1.4 mm in apex deflection there; see the
//     cubic below): with a parabola instead of the cubic the same paths give +0.14 %, and the
//     finer spacing 0.007 m (676 particles, CAP_SPACING=0.007) +0.16 %; with the cubic both
//     spacings give -0.27 % (benchmarks/statics.py --only cap): the spacing 0.01 m used here is
//     converged, and what remains is of the order of the strain (about 2e-3), by which the
//     SPH shell's Green-Lagrange measures and the reference's Reissner strains differ;
//   - the apex deflection at kLoad beyond the snap within 2 % (the same budget); measured
//     -0.14 % (0.01 m) and -0.10 % (0.007 m);
//   - the path passes the limit point: the pressure falls after its maximum (to below 0.8 of
//     it), the tangent has a negative pivot there, and never two (no bifurcation passed);
//   - axisymmetry: at the limit point the deflection of the particle on the 45 deg diagonal
//     nearest mid-radius equals that of the axis y = 0 at the same polar angle (linear
//     interpolation between the axis particles) within 1 % of the apex deflection (an n = 2 or
//     n = 4 component would show there with opposite signs).
// Load control on the same model stops at the limit point (so the checks can fail).
#include <QtTest>
#include <cmath>
#include <cstdlib>

#include "core/simulation/simulation.hpp"
#include "core/simulation/solver.hpp"
#include "tests/solver/cap_reference.hpp"
#include "tests/solver/snap_checks.hpp"
#include "tests/support/result_row.hpp"

using namespace shellsph;

namespace {

constexpr double kRadius = 1, kHalfAngle = 10, kThickness = 0.005, kYoungs = 70e9, kNu = 0.3;
constexpr double kLoad = 1.3e6;  // Pa, above the limit pressure (about 1.215e6)
constexpr double kTol = 1e-6;
double spacing() {
  const char* e = std::getenv("CAP_SPACING");
  return e ? std::atof(e) : 0.01;
}

Case cap() {
  Case c;
  c.name = "cap_snap";
  c.geometry.type = GeometryType::SphericalCap, c.geometry.portion = Portion::Quarter;
  c.geometry.radius = kRadius, c.geometry.half_angle_deg = kHalfAngle;
  c.geometry.thickness = kThickness;
  c.discretisation.spacing = spacing();
  c.material = {kYoungs, kNu, 2700, 5.0 / 6};
  c.supports = {{"sym_x", SupportType::Symmetry},
                {"sym_y", SupportType::Symmetry},
                {"rim", SupportType::Clamped}};
  LoadSpec p;
  p.type = LoadType::Pressure, p.magnitude = kLoad, p.follower = true;
  c.loads = {p};
  c.analysis.nonlinear = true, c.analysis.static_method = StaticMethod::Implicit;
  c.analysis.tol_residual = kTol;
  return c;
}

testing::NonlinearCapSpec spec() {
  return {kRadius, kHalfAngle, kThickness, kYoungs, kNu, 5.0 / 6};
}

double rise() {
  return kRadius * (1 - std::cos(kHalfAngle * M_PI / 180));
}

int apex_particle(const Setup& s) {
  const ParticleSet& P = s.disc.model.particles;
  int best = 0;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (std::hypot(P.position[a][0], P.position[a][1]) <
        std::hypot(P.position[best][0], P.position[best][1]))
      best = static_cast<int>(a);
  return best;
}

// Reference apex deflection at pressure q on the branch beyond the snap: the path continued
// in steps of H / 100 from w = 1.3 H (past the lowest pressure) until the pressure exceeds q,
// then bisection.
double far_deflection(double q) {
  testing::NonlinearCap ref(spec());
  const double H = rise();
  testing::trace(ref, 1.3 * H, 65);
  return testing::deflection_at_load(ref, 1.3 * H, 0.01 * H, q);
}

}  // namespace

class CapSnapTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    testing::NonlinearCap ref(spec());
    limit_ = testing::refined_peak(ref, 1.0 * rise(), 50, 20);
    far_ = far_deflection(kLoad);
    qInfo(
        "reference: lambda %.3f, limit pressure %.1f Pa = %.4f p_classical at apex deflection "
        "%.4f mm (w/H %.3f); apex deflection %.4f mm (w/H %.3f) at %.0f Pa beyond the snap",
        ref.lambda(), limit_.load, limit_.load / ref.classical_pressure(), 1e3 * limit_.deflection,
        limit_.deflection / rise(), 1e3 * far_, far_ / rise(), kLoad);
    QVERIFY(limit_.load > 0.8 * kLoad && limit_.load < kLoad);
  }

  void snapThrough_data() {
    QTest::addColumn<int>("kind");
    QTest::newRow("crisfield") << int(Solver::ArcLength::Crisfield);
    QTest::newRow("riks") << int(Solver::ArcLength::Riks);
  }
  void snapThrough() {
    QFETCH(int, kind);
    Setup s = prepare(cap());
    Solver solver(s);
    const ParticleSet& P = s.disc.model.particles;
    const int apex = apex_particle(s);
    // The axis particles (y = 0) and the diagonal particle nearest mid-radius.
    std::vector<int> axis;
    int diag = -1;
    const double z0 = -kRadius * std::cos(kHalfAngle * M_PI / 180);  // the sphere's centre
    auto polar = [&](int a) {
      const Vec3& x = P.position[a];
      return std::atan2(std::hypot(x[0], x[1]), x[2] - z0);
    };
    const double mid = 0.5 * kHalfAngle * M_PI / 180;
    for (std::size_t a = 0; a < P.size(); ++a) {
      const Vec3& x = P.position[a];
      if (std::abs(x[1]) < 1e-9) axis.push_back(static_cast<int>(a));
      if (std::abs(x[0] - x[1]) < 1e-9 * kRadius &&
          (diag < 0 || std::abs(polar(a) - mid) < std::abs(polar(diag) - mid)))
        diag = static_cast<int>(a);
    }
    std::sort(axis.begin(), axis.end(), [&](int i, int j) { return polar(i) < polar(j); });
    QVERIFY(diag >= 0 && axis.size() > 3);
    auto asymmetry = [&]() {  // w(diagonal) - w(axis) at the diagonal particle's polar angle
      const double pd = polar(diag);
      std::size_t k = 1;
      while (k + 1 < axis.size() && polar(axis[k]) < pd) ++k;
      const double p0 = polar(axis[k - 1]), p1 = polar(axis[k]);
      const double w0 = solver.field_displacement(axis[k - 1])[2],
                   w1 = solver.field_displacement(axis[k])[2];
      const double w_axis = w0 + (w1 - w0) * (pd - p0) / (p1 - p0);
      return solver.field_displacement(diag)[2] - w_axis;
    };
    std::vector<double> load, w, asym;
    const Solver::ImplicitReport rep = solver.solve_arc_length(
        static_cast<Solver::ArcLength>(kind), 40, kTol, 400, nullptr, [&](double lambda) {
          load.push_back(lambda * kLoad), w.push_back(-solver.field_displacement(apex)[2]);
          asym.push_back(asymmetry());
        });
    for (const std::string& n : rep.notes) qInfo("%s", n.c_str());
    QVERIFY2(rep.converged, rep.message.c_str());
    QCOMPARE(load.back(), kLoad);
    const QString fall = testing::passes_the_limit(load, 0.8);
    QVERIFY2(fall.isEmpty(), qPrintable(fall));
    const std::size_t top = testing::first_top(load);
    // The limit between the increments: the cubic through the top, its two neighbours and the
    // next point on the side of the higher neighbour (in the apex deflection), maximised over
    // the two intervals around the top. Tried on the reference's own path sampled as this path
    // samples the peak (steps of about 1.5 mm in w): the highest increment is up to 1.1 % low,
    // a parabola through three increments up to 0.5 % off, this cubic 0.06 %.
    QVERIFY2(top >= 2 && top + 2 < load.size(), "too few increments around the limit point");
    const std::size_t first = load[top + 1] > load[top - 1] ? top - 1 : top - 2;
    double q_limit = load[top];
    for (int i = 0; i <= 2000; ++i) {
      const double x = w[top - 1] + (w[top + 1] - w[top - 1]) * i / 2000;
      double q = 0;
      for (std::size_t j = first; j < first + 4; ++j) {
        double l = 1;
        for (std::size_t k = first; k < first + 4; ++k)
          if (k != j) l *= (x - w[k]) / (w[j] - w[k]);
        q += l * load[j];
      }
      q_limit = std::max(q_limit, q);
    }
    qInfo("path near the limit (apex deflection mm, pressure Pa): %s", qPrintable([&] {
            QString out;
            for (std::size_t i = top - 2; i <= top + 2; ++i)
              out += QString("(%1, %2) ").arg(1e3 * w[i], 0, 'f', 4).arg(load[i], 0, 'f', 1);
            return out;
          }()));
    const double e_limit = q_limit / limit_.load - 1;
    const double e_far = w.back() / far_ - 1;
    double worst_asym = 0;
    for (std::size_t i = 0; i < asym.size(); ++i)
      worst_asym = std::max(worst_asym, std::abs(asym[i]) / std::max(w[i], 1e-12));
    qInfo(
        "%zu particles: limit pressure %.1f (reference %.1f, %+.3f %%) at w %.4f mm (reference "
        "%.4f); apex deflection at the end %.4f mm (reference %.4f, %+.3f %%); asymmetry at the "
        "limit %.2e of the apex deflection, largest on the path %.2e; %d increments, %d "
        "iterations, %d cut back",
        P.size(), q_limit, limit_.load, 100 * e_limit, 1e3 * w[top], 1e3 * limit_.deflection,
        1e3 * w.back(), 1e3 * far_, 100 * e_far, std::abs(asym[top]) / w[top], worst_asym,
        rep.increments, rep.iterations, rep.cutbacks);
    RunStats st;
    st.particles = P.size();
    st.stress_points = s.kernel->tables().weight.size();
    st.steps = rep.iterations;
    const std::string name = kind == int(Solver::ArcLength::Riks) ? "riks" : "crisfield";
    testing_rows::print_row("cap " + name + ": limit pressure [Pa]", st, q_limit, limit_.load,
                            0.02);
    testing_rows::print_row("cap " + name + ": apex deflection beyond the snap [m]", st, w.back(),
                            far_, 0.02);
    QVERIFY2(std::abs(e_limit) < 0.02, qPrintable(QString("limit load error %1").arg(e_limit)));
    QVERIFY2(std::abs(e_far) < 0.02, qPrintable(QString("deflection error %1").arg(e_far)));
    QVERIFY2(std::abs(asym[top]) < 0.01 * w[top],
             qPrintable(QString("asymmetry %1 of the apex deflection").arg(asym[top] / w[top])));
    // Negative pivots: one on the unstable branch (the axisymmetric snap mode), never more (a
    // bifurcation into an n = 2 or 4 mode on the way would add one).
    const int most = testing::most_negative_pivots(rep);
    QVERIFY2(most == 1, qPrintable(QString("largest count of negative pivots %1").arg(most)));
  }

  // Load control cannot pass the limit point: it stops below it and says why.
  void loadControlStopsAtTheLimit() {
    const QString msg =
        testing::load_control_stops_at_the_limit(cap(), kTol, kLoad, limit_.load, 1.02);
    QVERIFY2(msg.isEmpty(), qPrintable(msg));
  }

 private:
  testing::PathPoint limit_{};
  double far_ = 0;
};

QTEST_GUILESS_MAIN(CapSnapTest)
#include "test_cap_snap.moc"
