// The force loop is parallel: static chunks over the stress points, then a gather per particle
// in a fixed pair order (core/shell/kernel.cpp). Results must be bitwise identical for 1 and 2
// threads, and run to run:
//  - whole runs (frames, energies) of the quarter spherical cap under pressure, geometrically
//    nonlinear with follower pressure and linear with fixed pressure;
//  - the kernel's forces (f, g, pressure, strain energy) on a deformed state of a jittered plate
//    with an odd number of particles, so that the two threads' chunks differ in size;
//  - the MLS tables of that plate, and the error of a support too small for them.
// Exact equality (==) is the requirement: nothing in the sums may depend on the team size.
#include <QtTest>
#include <omp.h>
#include <random>

#include "core/simulation/simulation.hpp"
#include "core/simulation/solver.hpp"
#include "tests/core/helpers.hpp"

using namespace shellsph;

namespace {

Case small_cap(bool nonlinear) {
  Case c = ::testing::benchmark_cap(SupportType::Clamped, nonlinear);
  c.discretisation.count_u = 8, c.discretisation.count_v = 8;
  c.analysis.type = AnalysisType::Dynamic, c.analysis.end_time = 1e-4,
  c.analysis.nonlinear = nonlinear;
  c.outputs.probes = {{"apex", {0, 0, 0.06}}};
  return c;
}

Case plate(bool nonlinear) {
  Case c;
  c.name = "test";  // every case has a name (validate_case)
  c.geometry.type = GeometryType::Plate, c.geometry.portion = Portion::Full;
  c.geometry.size_x = 1.0, c.geometry.size_y = 0.7, c.geometry.thickness = 0.02;
  c.material = {2e11, 0.3, 7800, 5.0 / 6};
  c.discretisation.count_u = 13, c.discretisation.count_v = 9;  // 117 particles, 384 stress points
  c.discretisation.jitter = 0.2;
  c.supports = {{"x_min", SupportType::Clamped}};
  c.analysis.nonlinear = nonlinear;
  return c;
}

// Deformed state: smooth bending plus noise, directors tilted (unit length in the nonlinear case).
void deformed_state(const ParticleSet& P, bool nonlinear, std::vector<Vec3>& x,
                    std::vector<Vec3>& d) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> r(-1, 1);
  x.resize(P.size()), d.resize(P.size());
  for (std::size_t a = 0; a < P.size(); ++a) {
    const Vec3& X = P.position[a];
    const Vec3 u{1e-3 * r(rng), 1e-3 * r(rng), 0.05 * X[0] * X[0] + 1e-3 * r(rng)};
    const Vec3 tilt{-0.1 * X[0] + 0.01 * r(rng), 0.01 * r(rng), 0};
    x[a] = nonlinear ? X + u : u;
    d[a] = nonlinear ? normalized(P.normal[a] + tilt) : tilt;
  }
}

shell::Forces forces_with(int threads, shell::Kernel& k, bool nonlinear, const std::vector<Vec3>& x,
                          const std::vector<Vec3>& d) {
  omp_set_num_threads(threads);
  shell::Forces f;
  k.compute(nonlinear ? shell::Kinematics::Nonlinear : shell::Kinematics::Linear, x, d, 3e5, 1e5,
            f);
  return f;
}

bool same(const shell::Forces& a, const shell::Forces& b) {
  return a.f == b.f && a.g == b.g && a.pressure == b.pressure && a.strain_energy == b.strain_energy;
}

}  // namespace

class ThreadsTest : public QObject {
  Q_OBJECT
 private slots:
  void runsIdenticalForOneAndTwoThreads_data() {
    QTest::addColumn<bool>("nonlinear");
    QTest::newRow("nonlinear, follower pressure") << true;
    QTest::newRow("linear, fixed pressure") << false;
  }
  void runsIdenticalForOneAndTwoThreads() {
    QFETCH(bool, nonlinear);
    omp_set_num_threads(1);
    const RunResult a = run_case(small_cap(nonlinear));
    omp_set_num_threads(2);
    const RunResult b = run_case(small_cap(nonlinear));
    const RunResult c = run_case(small_cap(nonlinear));
    omp_set_num_threads(1);
    QCOMPARE(a.status, RunStatus::Completed);
    QVERIFY(a.frames.size() >= 2);
    QCOMPARE(a.frames.size(), b.frames.size());
    QCOMPARE(b.frames.size(), c.frames.size());
    for (std::size_t f = 0; f < a.frames.size(); ++f) {
      QVERIFY(a.frames[f].displacement == b.frames[f].displacement);
      QVERIFY(b.frames[f].displacement == c.frames[f].displacement);
      QVERIFY(a.frames[f].rotation == b.frames[f].rotation);
    }
    QVERIFY(a.frames.back().displacement != a.frames.front().displacement);  // the cap moved
    QCOMPARE(a.energies.back().strain, b.energies.back().strain);
    QCOMPARE(b.energies.back().strain, c.energies.back().strain);
  }

  // The stress points' MLS tables are built on the team: the same bits for 1 and 2 threads, and
  // a support too small for the MLS order is reported at the same (the first) stress point.
  void tablesIdenticalForOneAndTwoThreads() {
    omp_set_num_threads(1);
    const Setup a = prepare(plate(true));
    omp_set_num_threads(2);
    const Setup b = prepare(plate(true));
    const shell::Tables &ta = a.kernel->tables(), &tb = b.kernel->tables();
    QVERIFY(ta.N.size() > 1000);
    QVERIFY(ta.N == tb.N && ta.N1 == tb.N1 && ta.N2 == tb.N2);
    QVERIFY(ta.A1 == tb.A1 && ta.A2 == tb.A2 && ta.D == tb.D && ta.D1 == tb.D1 && ta.D2 == tb.D2);
    QCOMPARE(ta.min_condition, tb.min_condition);
    QCOMPARE(ta.max_condition, tb.max_condition);
    Case bad = plate(true);
    bad.discretisation.support_factor = 1.1;  // order 2 needs about 2.6
    std::string why[2];
    for (int t = 1; t <= 2; ++t) {
      omp_set_num_threads(t);
      try {
        prepare(bad);
      } catch (const InputError& e) {
        why[t - 1] = e.what();
      }
    }
    omp_set_num_threads(1);
    QVERIFY2(why[0].find("stress point ") != std::string::npos, why[0].c_str());
    QCOMPARE(why[1], why[0]);
  }

  void kernelIdenticalForOneAndTwoThreads_data() {
    QTest::addColumn<bool>("nonlinear");
    QTest::newRow("nonlinear") << true;
    QTest::newRow("linear") << false;
  }
  void kernelIdenticalForOneAndTwoThreads() {
    QFETCH(bool, nonlinear);
    Setup s = prepare(plate(nonlinear));
    std::vector<Vec3> x, d;
    deformed_state(s.disc.model.particles, nonlinear, x, d);
    const shell::Forces one = forces_with(1, *s.kernel, nonlinear, x, d);
    const shell::Forces two = forces_with(2, *s.kernel, nonlinear, x, d);
    const shell::Forces again = forces_with(2, *s.kernel, nonlinear, x, d);
    omp_set_num_threads(1);
    QVERIFY(one.strain_energy > 0);
    QVERIFY(same(one, two));
    QVERIFY(same(two, again));
  }
};

QTEST_GUILESS_MAIN(ThreadsTest)
#include "test_threads.moc"
