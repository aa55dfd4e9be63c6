// Supports beyond the named types: general constraints (any of u1 u2 u3 r1 r2 r3, global or
// edge-local axes, on an edge or at a point) and symmetry planes of any orientation.
//
// References:
//  - the named types are general constraints: clamped = all six, simply supported (hard) =
//    u1 u2 u3 + r2 in edge-local axes: the same answers to round-off (1e-9 relative);
//  - a plate strip (L = 1, b = 0.2, t = 0.05, E = 1 GPa, nu = 0) pinned at one end and on a
//    roller at the other by general constraints, under a uniform pressure q, against the
//    Timoshenko beam: w_mid = 5 q b L^4 / (384 E I) + q b L^2 / (8 k G A). Tolerance 1 %
//    (measured -0.25 % at 21 x 5: discretisation);
//  - point supports: the same strip on four corner points; the reactions balance the load
//    (statics: 1e-9), and the mid-span deflection is the beam's within 1.5 % (measured +0.65 %:
//    the corner points carry the end shear, a little softer than the line supports);
//  - an oblique symmetry plane: the Scordelis-Lo roof (half model: diaphragm at x = 0,
//    symmetry at mid-span, both straight edges free) against the same roof cut along its crown
//    and turned by 20 degrees, so that the crown (its symmetry plane) is oblique: the free-edge
//    deflection agrees within 0.5 % (measured 0.05 %: same spacing, the difference is the MLS
//    boundary at the cut), and the full roof is within 1 % of the converged reference
//    0.09184 m (measured +0.05 %); the same on a half cylinder (free edges at +-90 degrees)
//    cut by a plane at 45 degrees: 0.5 %.
#include <QtTest>
#include <cmath>

#include "core/model/errors.hpp"
#include "core/simulation/simulation.hpp"
#include "core/simulation/solver.hpp"
#include "helpers.hpp"
#include "strip_case.hpp"

using namespace shellsph;

namespace {

using namespace strip_case;

Case strip(int count_u = 21, int count_v = 5) {  // no supports; probes at the centre and the tip
  Case c = strip_case::plate(count_u, count_v);
  c.outputs.probes.push_back({"mid", {0, 0, 0}});
  c.outputs.probes.push_back({"tip", {kL / 2, 0, 0}});
  return c;
}

SupportSpec constraint(const std::string& edge, std::vector<std::string> fix,
                       Axes axes = Axes::Global) {
  SupportSpec s;
  s.edge = edge;
  s.type = SupportType::Constraint;
  s.fix = std::move(fix);
  s.axes = axes;
  return s;
}

SupportSpec point(const Vec3& where, std::vector<std::string> fix) {
  SupportSpec s;
  s.on = SupportTarget::Point;
  s.location = where;
  s.type = SupportType::Constraint;
  s.fix = std::move(fix);
  return s;
}

LoadSpec pressure(double q) {
  LoadSpec l;
  l.type = LoadType::Pressure;
  l.magnitude = q;
  return l;
}

Vec3 probe(const RunResult& r, int k) {
  if (r.status != RunStatus::Converged) qFatal("run not converged: %s", r.message.c_str());
  return r.histories.at(k).displacement.back();
}

double rel(double got, double want) {
  return std::abs(got - want) / std::abs(want);
}

}  // namespace

class TestSupports : public QObject {
  Q_OBJECT
 private slots:
  void named_types_are_general_constraints() {
    Case a = testing::clamped_plate(Portion::Full, 9, 1.0, 0.05, 1e4);
    a.analysis.static_method = StaticMethod::Implicit, a.analysis.nonlinear = false,
    a.analysis.tol_residual = 1e-10;
    a.outputs.probes.push_back({"c", {0.1, 0.2, 0}});
    Case b = a;
    for (auto& s : b.supports) s = constraint(s.edge, {"u1", "u2", "u3", "r1", "r2", "r3"});
    QCOMPARE(run_case(b).histories[0].displacement.back()[2],
             run_case(a).histories[0].displacement.back()[2]);
    Case c = a, d = a;
    for (auto& s : c.supports) s.type = SupportType::SimplySupported;
    for (auto& s : d.supports) s = constraint(s.edge, {"u1", "u2", "u3", "r2"}, Axes::EdgeLocal);
    const double wc = run_case(c).histories[0].displacement.back()[2];
    const double wd = run_case(d).histories[0].displacement.back()[2];
    QVERIFY2(rel(wd, wc) < 1e-9, qPrintable(QString("%1 vs %2").arg(wd).arg(wc)));
    // Fixing r1 (about the tangent) too makes it a clamped edge.
    Case e = d;
    for (auto& s : e.supports) s.fix.push_back("r1");
    QVERIFY(rel(run_case(e).histories[0].displacement.back()[2],
                run_case(a).histories[0].displacement.back()[2]) < 1e-9);
  }

  void pinned_and_roller_strip_against_beam_theory() {
    const double q = 100.0;
    const double want =
        -(5 * q * kB * std::pow(kL, 4) / (384 * kE * kI) + q * kB * kL * kL / (8 * kK * kG * kA));
    Case c = strip();
    c.supports = {constraint("x_min", {"u1", "u2", "u3"}), constraint("x_max", {"u3"})};
    c.loads.push_back(pressure(q));
    const double w = probe(run_case(c), 0)[2];
    qInfo("ROW | pinned-roller strip | mid w %.6e | beam %.6e | %+.3f %%", w, want,
          100 * (w - want) / want);
    QVERIFY2(rel(w, want) < 0.01, qPrintable(QString("%1 vs %2").arg(w).arg(want)));
  }

  void point_supports_balance_the_load() {
    const double q = 100.0;
    const double want =
        -(5 * q * kB * std::pow(kL, 4) / (384 * kE * kI) + q * kB * kL * kL / (8 * kK * kG * kA));
    Case c = strip();
    c.supports = {point({-kL / 2, -kB / 2, 0}, {"u1", "u2", "u3"}),
                  point({-kL / 2, kB / 2, 0}, {"u1", "u3"}),
                  point({kL / 2, -kB / 2, 0}, {"u2", "u3"}), point({kL / 2, kB / 2, 0}, {"u3"})};
    c.loads.push_back(pressure(q));
    Setup s = prepare(c);
    Solver solver(s);
    const Solver::ImplicitReport rep = solver.solve_implicit(1, 1e-10, 30, {});
    QVERIFY2(rep.converged, rep.message.c_str());
    Vec3 total{0, 0, 0};
    for (int k = 0; k < 4; ++k) total = total + solver.reaction_on("supports." + std::to_string(k));
    const double load = q * kL * kB;  // pressure against +z normal: -z on the shell
    QVERIFY2(std::abs(total[2] - load) < 1e-9 * load && std::abs(total[0]) < 1e-9 * load,
             qPrintable(QString("reactions (%1, %2, %3), load %4")
                            .arg(total[0])
                            .arg(total[1])
                            .arg(total[2])
                            .arg(load)));
    const int mid = boundary::nearest_particle(s.disc.model.particles, {0, 0, 0});
    const double w = solver.field_displacement(mid)[2];
    qInfo("ROW | corner-point strip | mid w %.6e | beam %.6e | %+.3f %%", w, want,
          100 * (w - want) / want);
    QVERIFY2(rel(w, want) < 0.015, qPrintable(QString("%1 vs %2").arg(w).arg(want)));
  }

  void point_support_errors_name_the_field() {
    Case c = strip();
    SupportSpec s = point({0, 0, 0}, {"u4"});
    c.supports = {constraint("x_min", {"u1", "u2", "u3", "r1", "r2"}), s};
    try {
      prepare(c);
      QFAIL("accepted u4");
    } catch (const InputError& e) {
      QCOMPARE(QString::fromStdString(e.path()), QString("supports.1.fix.0"));
      QVERIFY2(QString(e.what()).contains("u1, u2, u3, r1, r2, r3"), e.what());
    }
    c.supports[1] = point({0, 0, 0}, {"u1"});
    c.supports[1].axes = Axes::EdgeLocal;
    QVERIFY_EXCEPTION_THROWN(prepare(c), InputError);
    c.supports[1] = point({0, 0, 0}, {"u1"});
    c.supports[1].type = SupportType::Clamped;
    QVERIFY_EXCEPTION_THROWN(prepare(c), InputError);
  }

  void oblique_symmetry_plane_against_the_full_model() {
    // The roof of cases/scordelis_lo_roof.json (quarter model there), here as half models; and
    // the same construction on a half cylinder (free edges at +-90 degrees) cut at 45 degrees.
    const double g = 9.8;
    auto roof = [](double half_angle, int count_v) {
      Case c;
      c.name = "roof";
      c.geometry.type = GeometryType::Cylinder, c.geometry.portion = Portion::Half;
      c.geometry.radius = 7.62, c.geometry.length = 15.24, c.geometry.half_angle_deg = half_angle;
      c.geometry.thickness = 0.0762;
      c.material = {2.068e10, 0.0, 5766.55, 5.0 / 6};
      c.discretisation.count_u = 26, c.discretisation.count_v = count_v;
      c.analysis.static_method = StaticMethod::Implicit, c.analysis.nonlinear = false;
      c.analysis.tol_residual = 1e-10;
      c.supports = {{"x_min", SupportType::RigidDiaphragm}, {"x_max", SupportType::Symmetry}};
      return c;
    };
    struct Cut {
      double alpha_deg;  // the symmetry plane is turned by this angle (half the full roof)
      int count_cut;     // particles across the cut roof (the full roof: 2 count - 1)
    };
    for (const Cut& k : {Cut{20, 17}, Cut{45, 25}}) {
      const double alpha = k.alpha_deg * M_PI / 180, R = 7.62;
      // Full: phi in [-2 alpha, 2 alpha], gravity -z; B = free edge at mid-span.
      Case full = roof(2 * k.alpha_deg, 2 * k.count_cut - 1);
      full.loads.push_back({LoadType::Gravity, 0, false, {0, 0, -g}});
      full.outputs.probes.push_back({"B", {R, R * std::sin(2 * alpha), R * std::cos(2 * alpha)}});
      // Cut at the crown and turned by -alpha about x: phi in [-alpha, alpha], the crown at
      // phi = -alpha is the symmetry plane, normal (0, cos alpha, sin alpha); gravity turned alike.
      Case cut = roof(k.alpha_deg, k.count_cut);
      cut.loads.push_back(
          {LoadType::Gravity, 0, false, {0, g * std::sin(alpha), -g * std::cos(alpha)}});
      SupportSpec sym;
      sym.edge = "phi_min", sym.type = SupportType::SymmetryPlane;
      sym.plane_normal = {0, std::cos(alpha), std::sin(alpha)};
      cut.supports.push_back(sym);
      cut.outputs.probes.push_back({"B", {R, R * std::sin(alpha), R * std::cos(alpha)}});
      const Vec3 uf = probe(run_case(full), 0);
      const Vec3 uc = probe(run_case(cut), 0);
      const double wf = uf[2];
      const double wc = -uc[1] * std::sin(alpha) + uc[2] * std::cos(alpha);  // turned back
      qInfo("ROW | oblique symmetry %.0f deg | full %.6e | cut %.6e | %+.3f %%", k.alpha_deg, wf,
            wc, 100 * (wc - wf) / wf);
      QVERIFY2(rel(wc, wf) < 0.005,
               qPrintable(QString("%1 deg: cut %2 vs full %3").arg(k.alpha_deg).arg(wc).arg(wf)));
      if (k.alpha_deg == 20)  // the Scordelis-Lo roof
        QVERIFY2(rel(wf, -0.09184) < 0.01, qPrintable(QString("full %1").arg(wf)));
      // The named symmetry type on the same edge (plane through the edge tangent and normal)
      // is the same plane: the same answer.
      Case named = cut;
      named.supports.back() = {"phi_min", SupportType::Symmetry};
      const Vec3 un = probe(run_case(named), 0);
      QVERIFY2(norm(un - uc) < 1e-9 * norm(uc), "named symmetry differs from the symmetry plane");
    }
  }
};

QTEST_GUILESS_MAIN(TestSupports)
#include "test_supports.moc"
