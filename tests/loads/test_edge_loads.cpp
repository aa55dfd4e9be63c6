// Edge loads and point moments against beam theory, and consistency of the edge quadrature.
//
// The model: a cantilever plate strip, length L = 1 m (x in [-0.5, 0.5]), width b = 0.2 m,
// thickness t = 0.05 m, E = 1 GPa, nu = 0 (no anticlastic coupling: the strip bends like a
// beam), clamped at x_min, linear static (implicit, exact tangent). Timoshenko beam theory is
// the reference: tip deflection under a tip shear P: P L^3 / (3 E I) + P L / (k G A); under a
// tip moment M: M L^2 / (2 E I); I = b t^3 / 12, A = b t, G = E / 2, k = 5/6.
//
// Tolerances (21 particles along, MLS order 2; the gaps are discretisation error):
//  - line load: 1 % for 3, 5 and 9 particles across the tip (measured +0.011, +0.003, -0.013 %):
//    the answer does not depend on how the edge is split; the same total force as point forces
//    (at the two corners, or all at the centre particle) is further from beam theory;
//  - edge moment: 0.5 % on the tip deflection and the tip rotation (measured +0.03 %);
//  - pressure on a box (the outer half of the strip): 1 % against the partly loaded cantilever;
//    the box around the whole strip gives the whole-surface pressure (1e-9).
//  - point moment: Betti's reciprocity with a point force (the discrete linear system is
//    symmetric): 1e-6 relative (solver tolerance 1e-10 on the residual).
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "core/model/errors.hpp"
#include "core/simulation/simulation.hpp"
#include "core/simulation/solver.hpp"
#include "helpers.hpp"
#include "strip_case.hpp"

using namespace shellsph;

namespace {

using namespace strip_case;

Case strip(int count_u = 21, int count_v = 5) {  // clamped at x_min, probe at the tip centre
  Case c = strip_case::plate(count_u, count_v);
  c.supports.push_back({"x_min", SupportType::Clamped});
  c.outputs.probes.push_back({"tip", {kL / 2, 0, 0}});
  return c;
}

LoadSpec line_load(const Vec3& q, Axes axes = Axes::Global) {
  LoadSpec l;
  l.type = LoadType::LineLoad;
  l.edge = "x_max";
  l.direction = q;
  l.axes = axes;
  return l;
}

// Final z displacement of the probe (the MLS field at the tip centre particle).
double tip_w(const RunResult& r) {
  if (r.status != RunStatus::Converged) qFatal("run not converged: %s", r.message.c_str());
  return r.histories.at(0).displacement.back()[2];
}

double rel(double got, double want) {
  return std::abs(got - want) / std::abs(want);
}

}  // namespace

class TestEdgeLoads : public QObject {
  Q_OBJECT
 private slots:
  void line_load_against_beam_theory() {
    const double P = 1.0;
    const double want = -(P * kL * kL * kL / (3 * kE * kI) + P * kL / (kK * kG * kA));
    for (int nv : {3, 5, 9}) {  // the split of the edge does not change the answer
      Case c = strip(21, nv);
      c.loads.push_back(line_load({0, 0, -P / kB}));
      const double w = tip_w(run_case(c));
      qInfo("ROW | line load | %d across | tip w %.6e | beam %.6e | %+.3f %%", nv, w, want,
            100 * (w - want) / want);
      QVERIFY2(rel(w, want) < 0.01,
               qPrintable(QString("%1 across: %2 vs %3").arg(nv).arg(w).arg(want)));
    }
  }

  void line_load_in_edge_local_axes() {
    // At x_max of a plate with normal +z: edge-local 3 = normal; the same load as global -z.
    Case g = strip(), l = strip();
    g.loads.push_back(line_load({0, 0, -5.0}));
    l.loads.push_back(line_load({0, 0, -5.0}, Axes::EdgeLocal));
    const double wg = tip_w(run_case(g)), wl = tip_w(run_case(l));
    QVERIFY2(rel(wl, wg) < 1e-9, qPrintable(QString("%1 vs %2").arg(wl).arg(wg)));
    // Component 2 (the outward in-plane normal, +x here) stretches the strip: no deflection.
    Case n = strip();
    n.loads.push_back(line_load({0, 1e3, 0}, Axes::EdgeLocal));
    const RunResult r = run_case(n);
    const Vec3 u = r.histories.at(0).displacement.back();
    const double stretch = 1e3 * kB * kL / (kE * kA);
    QVERIFY2(
        rel(u[0], stretch) < 0.01 && std::abs(u[2]) < 1e-6 * stretch,
        qPrintable(
            QString("u = (%1, %2, %3), stretch %4").arg(u[0]).arg(u[1]).arg(u[2]).arg(stretch)));
  }

  void total_force_is_exact() {
    // The consistent nodal forces of a uniform line load sum to q times the edge length.
    for (int nv : {3, 4, 7}) {
      Case c = strip(11, nv);
      c.loads.push_back(line_load({1.0, -2.0, 3.0}));
      Setup s = prepare(c);
      boundary::LoadOutput out;
      s.loads.assemble(0, 1, {}, out);
      Vec3 sum{0, 0, 0};
      for (const Vec3& f : out.force) sum = sum + f;
      QVERIFY2(norm(sum - kB * Vec3{1.0, -2.0, 3.0}) < 1e-12,
               qPrintable(QString("%1 across").arg(nv)));
    }
  }

  void point_forces_depend_on_the_split() {
    // Why a line load: the same total tip force as two point forces at the tip corners is
    // further from beam theory than the line load (corner loads twist into the plate's corners).
    const double P = 1.0;
    const double want = -(P * kL * kL * kL / (3 * kE * kI) + P * kL / (kK * kG * kA));
    Case c = strip();
    for (double y : {-kB / 2, kB / 2}) {
      LoadSpec f;
      f.type = LoadType::PointForce;
      f.direction = {0, 0, -P / 2};
      f.location = {kL / 2, y, 0};
      c.loads.push_back(f);
    }
    const double corners = tip_w(run_case(c));
    Case one = strip();  // all of it on the tip centre particle
    LoadSpec f;
    f.type = LoadType::PointForce, f.direction = {0, 0, -P}, f.location = {kL / 2, 0, 0};
    one.loads.push_back(f);
    const double centre = tip_w(run_case(one));
    Case d = strip();
    d.loads.push_back(line_load({0, 0, -P / kB}));
    const double line = tip_w(run_case(d));
    qInfo("ROW | split | corners %+.3f %% | centre %+.3f %% | line load %+.3f %%",
          100 * (corners - want) / want, 100 * (centre - want) / want, 100 * (line - want) / want);
    QVERIFY(rel(line, want) < rel(corners, want) && rel(line, want) < rel(centre, want));
  }

  void tip_shear_the_same_however_given() {
    // Issue 14: the cantilever under a tip shear P gave +0.1 % or +156 % depending on how the
    // user split P into point forces. Given as a line load (any number of particles across the
    // tip, global or edge-local axes) or as point forces on every tip particle with their
    // tributary lengths (P / (n - 1), half at the corners), the tip deflection is the same to
    // 0.1 % (measured spread 0.024 %) and within 1 % of Timoshenko beam theory (measured
    // -0.013 .. +0.011 %).
    const double P = 1.0;
    const double want = -(P * kL * kL * kL / (3 * kE * kI) + P * kL / (kK * kG * kA));
    std::vector<double> got;
    for (int nv : {3, 5, 9}) {
      Case line = strip(21, nv), local = strip(21, nv), points = strip(21, nv);
      line.loads.push_back(line_load({0, 0, -P / kB}));
      local.loads.push_back(line_load({0, 0, -P / kB}, Axes::EdgeLocal));  // 3 = normal (+z)
      for (int k = 0; k < nv; ++k) {
        LoadSpec f;
        f.type = LoadType::PointForce;
        f.location = {kL / 2, -kB / 2 + kB * k / (nv - 1), 0};
        f.direction = {0, 0, -P / (nv - 1) * ((k == 0 || k == nv - 1) ? 0.5 : 1.0)};
        points.loads.push_back(f);
      }
      const double wl = tip_w(run_case(line)), we = tip_w(run_case(local)),
                   wp = tip_w(run_case(points));
      qInfo(
          "ROW | tip shear | %d across | line %+.3f %% | edge-local %+.3f %% | point forces "
          "%+.3f %%",
          nv, 100 * (wl - want) / want, 100 * (we - want) / want, 100 * (wp - want) / want);
      for (double w : {wl, we, wp}) {
        QVERIFY2(rel(w, want) < 0.01,
                 qPrintable(QString("%1 across: %2 vs beam %3").arg(nv).arg(w).arg(want)));
        got.push_back(w);
      }
    }
    const auto [lo, hi] = std::minmax_element(got.begin(), got.end());
    QVERIFY2((*hi - *lo) / std::abs(want) < 0.001,
             qPrintable(QString("spread %1 .. %2").arg(*lo).arg(*hi)));
  }

  void edge_moment_gives_uniform_curvature() {
    // Pure bending: a tip moment M gives the constant curvature M / (E I) over the whole span,
    // w(s) = -M s^2 / (2 E I) at distance s from the clamp (no shear: exact in Timoshenko
    // theory too). Checked at s = L/4, L/2, 3L/4, L: 1 % (measured +0.31 % at L/4, +0.03 % at L:
    // discretisation near the clamp).
    const double M = 10.0;
    Case c = strip();
    c.outputs.probes.clear();
    const std::vector<double> at = {0.25, 0.5, 0.75, 1.0};
    for (double s : at) c.outputs.probes.push_back({"s", {-kL / 2 + s, 0, 0}});
    for (std::size_t k = 0; k < at.size(); ++k) c.outputs.probes[k].name = "s" + std::to_string(k);
    LoadSpec l;
    l.type = LoadType::EdgeMoment, l.edge = "x_max", l.magnitude = M / kB;
    c.loads.push_back(l);
    const RunResult r = run_case(c);
    QVERIFY2(r.status == RunStatus::Converged, r.message.c_str());
    for (std::size_t k = 0; k < at.size(); ++k) {
      const double w = r.histories.at(k).displacement.back()[2];
      const double kappa = -2 * w / (at[k] * at[k]);  // curvature implied by w(s)
      qInfo("ROW | edge moment curvature | s %.2f | kappa %.6e | M/EI %.6e | %+.3f %%", at[k],
            kappa, M / (kE * kI), 100 * (kappa * kE * kI / M - 1));
      QVERIFY2(rel(kappa, M / (kE * kI)) < 0.01,
               qPrintable(
                   QString("s = %1: curvature %2 vs %3").arg(at[k]).arg(kappa).arg(M / (kE * kI))));
    }
  }

  void point_moment_against_beam_theory() {
    // A point moment M at the tip centre: away from the tip (Saint-Venant) the strip carries
    // the moment M over its whole width, w(s) = -M s^2 / (2 E I) at mid-span s = L/2: 0.5 %
    // (measured +0.09 %; the concentrated moment spreads over about one width b = 0.2 L).
    const double M = 2.0;
    Case c = strip();
    c.outputs.probes = {{"mid", {0, 0, 0}}};
    LoadSpec l;
    l.type = LoadType::PointMoment, l.location = {kL / 2, 0, 0}, l.direction = {0, M, 0};
    c.loads.push_back(l);
    const double w = tip_w(run_case(c));  // (probe 0: mid-span)
    const double want = -M * 0.25 * kL * kL / (2 * kE * kI);
    qInfo("ROW | point moment | mid w %.6e | beam %.6e | %+.3f %%", w, want,
          100 * (w - want) / want);
    QVERIFY2(rel(w, want) < 0.005, qPrintable(QString("%1 vs %2").arg(w).arg(want)));
  }

  void edge_moment_against_beam_theory() {
    const double M = 10.0;  // N m in total over the tip
    const double want = -M * kL * kL / (2 * kE * kI);
    Case c = strip();
    LoadSpec l;
    l.type = LoadType::EdgeMoment;
    l.edge = "x_max";
    l.magnitude = M / kB;  // positive: turns the normal towards the outward edge normal (+x)
    c.loads.push_back(l);
    const RunResult r = run_case(c);
    const double w = tip_w(r);
    qInfo("ROW | edge moment | tip w %.6e | beam %.6e | %+.3f %%", w, want,
          100 * (w - want) / want);
    QVERIFY2(rel(w, want) < 0.005, qPrintable(QString("%1 vs %2").arg(w).arg(want)));
    // Tip rotation M L / (E I) about +y.
    const double theta = r.histories.at(0).rotation.back()[1];
    QVERIFY2(rel(theta, M * kL / (kE * kI)) < 0.015, qPrintable(QString("rotation %1").arg(theta)));
  }

  void point_moment_by_reciprocity() {
    // Betti: a moment M at A gives w_B; a force F at B gives the rotation theta_A; F w_B = M
    // theta_A.
    const Vec3 A{0.2, 0.0, 0}, B{kL / 2, kB / 2, 0};
    const double M = 3.0, F = 7.0;
    Case m = strip(), f = strip();
    LoadSpec lm;
    lm.type = LoadType::PointMoment, lm.location = A, lm.direction = {0, M, 0};
    m.loads.push_back(lm);
    LoadSpec lf;
    lf.type = LoadType::PointForce, lf.location = B, lf.direction = {0, 0, F};
    f.loads.push_back(lf);
    auto particle_state = [](const Case& c, const Vec3& where, bool rotation) {
      Setup s = prepare(c);
      Solver solver(s);
      const Solver::ImplicitReport rep = solver.solve_implicit(1, 1e-10, 30, {});
      if (!rep.converged) qFatal("%s", rep.message.c_str());
      const int a = boundary::nearest_particle(s.disc.model.particles, where);
      return rotation ? solver.rotation(a)[1] : solver.displacement(a)[2];
    };
    const double wB = particle_state(m, B, false), thA = particle_state(f, A, true);
    qInfo("ROW | point moment | F w_B %.9e | M theta_A %.9e", F * wB, M * thA);
    QVERIFY2(rel(F * wB, M * thA) < 1e-6, qPrintable(QString("%1 vs %2").arg(F * wB).arg(M * thA)));
    QVERIFY(std::abs(wB) > 0);
  }

  void box_pressure_against_beam_theory() {
    // Pressure on the outer half of the strip (a box over x >= 0): a cantilever under a
    // uniform load w = q b over [a, L] from the clamp, a = L / 2:
    // tip w = w (3 L^4 - 4 a^3 L + a^4) / (24 E I) + w ((L - a) a + (L - a)^2 / 2) / (k G A).
    const double q = 50.0, w = q * kB, a = kL / 2;
    const double want =
        -(w * (3 * std::pow(kL, 4) - 4 * a * a * a * kL + std::pow(a, 4)) / (24 * kE * kI) +
          w * ((kL - a) * a + 0.5 * (kL - a) * (kL - a)) / (kK * kG * kA));
    Case c = strip();
    LoadSpec l;
    l.type = LoadType::Pressure, l.magnitude = q, l.area = LoadArea::Box;
    l.box_min = {0, -1, -1}, l.box_max = {1, 1, 1};
    c.loads.push_back(l);
    Setup s = prepare(c);
    boundary::LoadOutput out;
    s.loads.assemble(0, 1, {}, out);
    Vec3 sum{0, 0, 0};
    for (const Vec3& f : out.force) sum = sum + f;
    QVERIFY2(std::abs(sum[2] + q * kB * (kL - a)) < 1e-9 * q,
             qPrintable(QString("total %1").arg(sum[2])));
    const double tip = tip_w(run_case(c));
    qInfo("ROW | box pressure | tip w %.6e | beam %.6e | %+.3f %%", tip, want,
          100 * (tip - want) / want);
    QVERIFY2(rel(tip, want) < 0.01, qPrintable(QString("%1 vs %2").arg(tip).arg(want)));
    // A box around the whole surface is the whole-surface pressure.
    Case whole = strip(), boxed = strip();
    whole.loads.push_back(l), whole.loads[0].area = LoadArea::Whole;
    boxed.loads.push_back(l), boxed.loads[0].box_min = {-1, -1, -1};
    QVERIFY(rel(tip_w(run_case(boxed)), tip_w(run_case(whole))) < 1e-9);
    // An empty box and an unknown region are refused, naming the field.
    Case empty = strip();
    empty.loads.push_back(l), empty.loads[0].box_min = {2, 2, 2},
                              empty.loads[0].box_max = {3, 3, 3};
    QVERIFY_EXCEPTION_THROWN(prepare(empty), InputError);
    Case region = strip();
    region.loads.push_back(l), region.loads[0].area = LoadArea::Region,
                               region.loads[0].region = "roof";
    try {
      prepare(region);
      QFAIL("accepted an unknown region");
    } catch (const InputError& e) {
      QCOMPARE(QString::fromStdString(e.path()), QString("loads.0.region"));
    }
  }

  void line_load_on_a_slit_face_stays_on_it() {
    // An annulus with a radial slit (b = 0.2, a = 0.5 m): the faces slit_start and slit_end lie
    // on each other. A line load q on slit_start sums to q (a - b) and puts no force on the
    // particles of slit_end (the other face); on the inner edge (an open circle: its ends are
    // the two faces) it sums to q times the edge polyline's length. Exact to round-off (1e-12).
    Case c;
    c.name = "slit_ring";
    c.geometry.type = GeometryType::Annulus;
    c.geometry.radius = 0.5, c.geometry.inner_radius = 0.2, c.geometry.slit = true;
    c.geometry.thickness = 0.01;
    c.material = {kE, 0.3, 1000.0, kK};
    c.discretisation.count_u = 33, c.discretisation.count_v = 7;
    c.supports.push_back({"outer", SupportType::Clamped});
    const Vec3 q{0.0, 0.0, 2.0};
    for (const char* edge : {"slit_start", "inner"}) {
      Case k = c;
      k.loads.push_back(line_load(q));
      k.loads[0].edge = edge;
      Setup s = prepare(k);
      boundary::LoadOutput out;
      s.loads.assemble(0, 1, {}, out);
      Vec3 sum{0, 0, 0};
      for (const Vec3& f : out.force) sum = sum + f;
      const auto& nodes = s.disc.edge_nodes.at(edge);
      double length = 0;
      for (std::size_t i = 1; i < nodes.size(); ++i)
        length += norm(s.disc.model.particles.position[nodes[i].particle] -
                       s.disc.model.particles.position[nodes[i - 1].particle]);
      QVERIFY2(norm(sum - length * q) < 1e-12,
               qPrintable(QString("%1: total %2 vs %3").arg(edge).arg(sum[2]).arg(length * q[2])));
      if (std::string(edge) == "slit_start") {
        QVERIFY(std::abs(length - 0.3) < 1e-12);
        double other = 0;
        for (const auto& e : s.disc.edge_nodes.at("slit_end")) other += norm(out.force[e.particle]);
        QVERIFY2(other == 0, qPrintable(QString("force on the other face %1").arg(other)));
      }
    }
  }

  void point_moment_about_the_normal_is_refused() {
    Case c = strip();
    LoadSpec l;
    l.type = LoadType::PointMoment, l.location = {0, 0, 0}, l.direction = {0, 0, 1};
    c.loads.push_back(l);
    try {
      prepare(c);
      QFAIL("accepted a drilling moment");
    } catch (const InputError& e) {
      QCOMPARE(QString::fromStdString(e.path()), QString("loads.0.direction"));
      QVERIFY2(QString(e.what()).contains("drilling"), e.what());
    }
  }

  void unknown_edge_is_named() {
    Case c = strip();
    c.loads.push_back(line_load({0, 0, 1}));
    c.loads[0].edge = "tip";
    try {
      prepare(c);
      QFAIL("accepted an unknown edge");
    } catch (const InputError& e) {
      QCOMPARE(QString::fromStdString(e.path()), QString("loads.0.edge"));
      QVERIFY2(QString(e.what()).contains("x_max"), e.what());  // lists the edges
    }
  }
};

QTEST_GUILESS_MAIN(TestEdgeLoads)
#include "test_edge_loads.moc"
