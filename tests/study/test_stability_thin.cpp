// Thin plates (issue 8): the clamped plate quarter at d/a = 0.001, linear, 9 x 9 particles,
// q = 1 Pa, kinetic damping (velocity smoothing needs about 25 x more steps here), against
// the Kirchhoff value k = 0.00126532 (the Mindlin value at d/a = 0.001 is 0.0012653, the same).
// Measured on main f69f30d (rotation supports on the MLS field):
//  - MLS order 3: locking-free at this thickness, within 2 % (measured +0.55 %, 15 590 steps;
//    17 x 17: -0.01 %; the 9 x 9 discretisation error at d/a = 0.01, order 2, is 2.3 %).
//  - MLS order 2: transverse shear locking is visible: k below half the theory (measured
//    -59.3 %, 8640 steps; 17 x 17: -10.1 %), and the run log warns about it. The test keeps
//    that diagnosis honest: if the core removes the locking this assertion fails and the
//    README "Stability" table must be updated.
// At d/a = 0.0001, 9 x 9, order 3 locks too (-64 %, 63 940 steps, no warning at order 3; at
// 17 x 17 it is within 0.5 %): README "Stability", CORE_BUGS.md.
#include <QtTest>

#include "stability_support.hpp"

using namespace stability;

namespace {

double thin_k(int order) {
  const RunResult r = run_case(shipped("clamped_plate", {"discretisation.spacing=0.0625", "geometry.thickness=0.001",
                                                         "loads.0.magnitude=1", "analysis.static_method=kinetic_damping",
                                                         "discretisation.mls_order=" + std::to_string(order)}));
  if (!succeeded(r)) qWarning("order %d: %s", order, r.message.c_str());
  return succeeded(r) ? plate_k(r) : NAN;
}

}  // namespace

class TestStabilityThin : public QObject {
  Q_OBJECT

 private slots:
  void order3_is_locking_free_at_one_thousandth() {
    const double k = thin_k(3);
    QVERIFY2(std::abs(k / kKirchhoff - 1) < 0.02, qPrintable(QString("k = %1").arg(k)));
  }

  void order2_locks_visibly() {
    const double k = thin_k(2);
    QVERIFY(std::isfinite(k));
    QVERIFY2(k < 0.5 * kKirchhoff, qPrintable(QString("k = %1: locking gone? update README Stability").arg(k)));
  }
};

QTEST_GUILESS_MAIN(TestStabilityThin)
#include "test_stability_thin.moc"
