// The clamped cap's snap-through reference (cap_reference.hpp: exact axisymmetric shell,
// shooting) checked against independent computations, so that test_cap_snap's comparison
// rests on something checked twice:
//   - small loads: the slope of its pressure-deflection path at zero (extrapolated from
//     w = 1e-5 t and 2e-5 t) against the linear axisymmetric Mindlin shell finite elements of
//     tests/core/axisymmetric_shell.hpp (another model, another method; converged to 1e-6)
//     within 1e-4 (measured 2e-6 at the cap of test_cap_snap);
//   - its own discretisation: 1000 vs 2000 RK4 steps change the limit pressure by less than
//     1e-7 (measured 8e-13);
//   - limit pressures against the shallow-shell equations of the classical analyses
//     (shallow_cap_fd.hpp: Marguerre / DMV by finite differences, the theory Budiansky 1959,
//     Weinitschke 1960 and Huang 1964 solved) on thin, very shallow caps (half angle 1 deg,
//     R / t 12,000 to 25,000) where the two theories coincide, for lambda = 3.5, 4.48 (the
//     lambda of test_cap_snap) and 5: within 3e-4 (measured at most 8e-5 with 400 intervals;
//     the finite differences' own error is about 1e-5 there, 400 vs 800 intervals). Below
//     lambda = 3.2 neither finds a limit point (the path rises monotonically), as the
//     classical analyses find for clamped caps.
//   - at the cap of test_cap_snap (half angle 10 deg, R / t = 200) the exact shell's limit is
//     reported next to the shallow theory's (a measurement, the one row this test prints: the
//     shallow theory's error there, -0.44 %; the tolerances above are too small for the rows'
//     percent columns).
#include <QtTest>
#include <cmath>

#include "tests/core/axisymmetric_shell.hpp"
#include "tests/solver/cap_reference.hpp"
#include "tests/solver/shallow_cap_fd.hpp"
#include "tests/support/result_row.hpp"

namespace {

constexpr double kE = 70e9, kNu = 0.3, kK = 5.0 / 6;

// Thickness for a given lambda on a sphere of radius R and half angle alpha (degrees).
double thickness_for(double lambda, double R, double alpha_deg) {
  const double H = R * (1 - std::cos(alpha_deg * M_PI / 180));
  const double c = 2 * std::pow(3 * (1 - kNu * kNu), 0.25);
  return H / ((lambda / c) * (lambda / c));
}

double rise(double R, double alpha_deg) {
  return R * (1 - std::cos(alpha_deg * M_PI / 180));
}

// The limit pressure of one cap by both computations (each refined the same way).
struct Limits {
  double exact, shallow;  // Pa
  double classical;       // the complete sphere's buckling pressure, Pa
  double lambda;
};
Limits limits(double R, double alpha_deg, double t) {
  testing::NonlinearCap exact({R, alpha_deg, t, kE, kNu, kK});
  testing::ShallowCapFD shallow(R, alpha_deg, t, kE, kNu, 400);
  const double H = rise(R, alpha_deg);
  return {testing::refined_peak(exact, H, 50, 20).load,
          testing::refined_peak(shallow, H, 50, 20).load, exact.classical_pressure(),
          exact.lambda()};
}

}  // namespace

class CapReferenceTest : public QObject {
  Q_OBJECT
 private slots:
  void smallLoadSlopeIsTheLinearShells() {
    const double R = 1, alpha = 10, t = 0.005;
    testing::NonlinearCap cap({R, alpha, t, kE, kNu, kK});
    const double w1 = 1e-5 * t, w2 = 2e-5 * t;
    const double s1 = w1 / cap.load_at(w1), s2 = w2 / cap.load_at(w2);
    const double slope = 2 * s1 - s2;  // compliance at zero load, m / Pa
    const double linear = -testing::cap_apex_deflection({R, alpha, t, kE, kNu, kK, 1.0, true}, 800);
    qInfo("apex compliance: nonlinear shell at zero %.9e, linear shell %.9e m/Pa (%+.2e)", slope,
          linear, slope / linear - 1);
    QVERIFY2(std::abs(slope / linear - 1) < 1e-4,
             qPrintable(QString("%1 vs %2").arg(slope).arg(linear)));
  }

  void converged() {
    const double R = 1, alpha = 10, t = 0.005;
    testing::NonlinearCap a({R, alpha, t, kE, kNu, kK}, 1000), b({R, alpha, t, kE, kNu, kK}, 2000);
    const double pa = testing::refined_peak(a, rise(R, alpha), 50, 20).load;
    const double pb = testing::refined_peak(b, rise(R, alpha), 50, 20).load;
    qInfo("limit pressure with 1000 / 2000 steps: %.9e / %.9e Pa (%+.2e)", pa, pb, pa / pb - 1);
    QVERIFY(pa > 0);
    QVERIFY2(std::abs(pa / pb - 1) < 1e-7, qPrintable(QString::number(pa / pb - 1)));
  }

  void limitAgainstShallowShellTheory_data() {
    QTest::addColumn<double>("lambda");
    QTest::newRow("lambda 3.5") << 3.5;
    QTest::newRow("lambda 4.48") << 4.48;
    QTest::newRow("lambda 5") << 5.0;
  }
  void limitAgainstShallowShellTheory() {
    QFETCH(double, lambda);
    const double R = 1, alpha = 1;
    const Limits p = limits(R, alpha, thickness_for(lambda, R, alpha));
    qInfo(
        "lambda %.3f (R/t %.0f): limit p / p_classical exact shell %.6f, shallow shell %.6f "
        "(%+.2e)",
        p.lambda, R / thickness_for(lambda, R, alpha), p.exact / p.classical,
        p.shallow / p.classical, p.exact / p.shallow - 1);
    QVERIFY(p.exact > 0 && p.shallow > 0);
    QVERIFY2(std::abs(p.exact / p.shallow - 1) < 3e-4,
             qPrintable(QString::number(p.exact / p.shallow - 1)));
  }

  // Below lambda of about 3.2 a clamped cap has no limit point: both paths rise monotonically
  // up to twice the rise (every point solved, finite).
  void noSnapForSmallLambda() {
    const double R = 1, alpha = 1, t = thickness_for(3.0, R, alpha);
    testing::NonlinearCap exact({R, alpha, t, kE, kNu, kK});
    testing::ShallowCapFD shallow(R, alpha, t, kE, kNu, 200);
    const double H = rise(R, alpha);
    double last_e = 0, last_s = 0;
    for (const testing::PathPoint& q : testing::trace(exact, 2 * H, 60)) {
      const double ps = shallow.load_at(q.deflection);
      QVERIFY2(std::isfinite(q.load) && q.load > last_e,
               qPrintable(QString("exact shell at w %1: %2").arg(q.deflection).arg(q.load)));
      QVERIFY2(std::isfinite(ps) && ps > last_s,
               qPrintable(QString("shallow shell at w %1: %2").arg(q.deflection).arg(ps)));
      last_e = q.load, last_s = ps;
    }
  }

  // The cap of test_cap_snap: the shallow theory's error on it (measured, not checked).
  void testCapAgainstShallowShellTheory() {
    const Limits p = limits(1, 10, 0.005);
    qInfo(
        "test cap (lambda %.3f): limit %.1f Pa = %.5f p_classical (exact shell), shallow "
        "shell %.5f (%+.2f %%)",
        p.lambda, p.exact, p.exact / p.classical, p.shallow / p.classical,
        100 * (p.shallow / p.exact - 1));
    testing_rows::print_row("cap reference: test cap, shallow shell vs exact shell [Pa]", {},
                            p.shallow, p.exact, 0);
    QVERIFY(p.exact > 0 && p.shallow > 0);
  }
};

QTEST_GUILESS_MAIN(CapReferenceTest)
#include "test_cap_reference.moc"
