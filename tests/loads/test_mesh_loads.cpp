// The loads and supports of issue 14 on an imported surface (geometry type mesh): a line load, an
// edge moment and a general constraint on edges named in the file, pressure on a region named in
// the file and on a box, against beam theory and against the equivalent named forms.
//
// The surface: the cantilever strip of test_edge_loads (L = 1 m along x in [-0.5, 0.5], b = 0.2 m,
// t = 0.05 m, E = 1 GPa, nu = 0, Timoshenko beam theory as the reference) written as an OBJ file,
// 20 x 4 square cells each cut into two triangles along alternating diagonals (particles at the
// 21 x 5 nodes, three stress points per triangle). Named in the file: the edges `root`
// (x = -0.5) and `tip` (x = 0.5) as OBJ lines, the regions `inner` (x < 0) and `outer` (x > 0)
// as face groups. Linear static, implicit.
//
// Tolerances: beam theory 1 % (measured figures in the ROW lines; the same tolerance as the
// parametric strip in test_edge_loads: the gap is discretisation error of a 21 x 5 particle set);
// forms that assemble the same equations (edge-local vs global axes, a constraint fixing all six
// components vs clamped, a region vs the box holding the same triangles) 1e-9 relative: the
// solver's tolerance on the residual is 1e-10.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/model/errors.hpp"
#include "core/simulation/simulation.hpp"
#include "core/validate/validate_case.hpp"
#include "strip_case.hpp"
#include "tests/support/result_row.hpp"

using namespace shellsph;
namespace fs = std::filesystem;

namespace {

using namespace strip_case;
constexpr int kNx = 20, kNy = 4;

void write_strip_obj(const fs::path& file) {
  std::ofstream o(file);
  for (int j = 0; j <= kNy; ++j)
    for (int i = 0; i <= kNx; ++i)
      o << "v " << -kL / 2 + kL * i / kNx << " " << -kB / 2 + kB * j / kNy << " 0\n";
  auto id = [](int i, int j) { return j * (kNx + 1) + i + 1; };
  for (const char* group : {"inner", "outer"}) {
    o << "g " << group << "\n";
    const bool outer = group[0] == 'o';
    for (int j = 0; j < kNy; ++j)
      for (int i = outer ? kNx / 2 : 0; i < (outer ? kNx : kNx / 2); ++i) {
        const int p = id(i, j), q = id(i + 1, j), r = id(i + 1, j + 1), s = id(i, j + 1);
        if ((i + j) % 2 == 0)
          o << "f " << p << " " << q << " " << r << "\nf " << p << " " << r << " " << s << "\n";
        else
          o << "f " << p << " " << q << " " << s << "\nf " << q << " " << r << " " << s << "\n";
      }
  }
  for (auto [name, i] : {std::pair{"root", 0}, std::pair{"tip", kNx}}) {
    o << "g " << name << "\nl";
    for (int j = 0; j <= kNy; ++j) o << " " << id(i, j);
    o << "\n";
  }
}

Case strip(const fs::path& obj) {
  Case c;
  c.name = "mesh_strip";
  c.geometry.type = GeometryType::Mesh;
  c.geometry.mesh_file = obj.string();
  c.discretisation.spacing = kL / kNx;
  c = strip_case::with_strip_model(c);
  c.supports.push_back({"root", SupportType::Clamped});
  c.outputs.probes.push_back({"tip", {kL / 2, 0, 0}});
  return c;
}

LoadSpec line_load(const Vec3& q, Axes axes = Axes::Global) {
  LoadSpec l;
  l.type = LoadType::LineLoad, l.edge = "tip", l.direction = q, l.axes = axes;
  return l;
}

struct Tip {
  double w;    // final z displacement at the tip probe
  double n_z;  // z component of the surface normal (the file's orientation: +1 or -1)
  RunStats stats;
};

Tip tip(const Case& c) {
  const RunResult r = run_case(c);
  if (r.status != RunStatus::Converged) qFatal("run not converged: %s", r.message.c_str());
  return {r.histories.at(0).displacement.back()[2], r.model->particles.normal.at(0)[2], r.stats};
}

double rel(double got, double want) {
  return std::abs(got - want) / std::abs(want);
}

}  // namespace

class TestMeshLoads : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  fs::path obj_;

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    obj_ = fs::path(tmp_.path().toStdString()) / "strip.obj";
    write_strip_obj(obj_);
    // The names of the file are the case's edges and regions (the validator reads them).
    const Case c = strip(obj_);
    const std::vector<std::string> edges = edge_names(c), regions = region_names(c);
    for (const char* e : {"root", "tip"})
      QVERIFY2(std::find(edges.begin(), edges.end(), e) != edges.end(), e);
    QCOMPARE(regions, (std::vector<std::string>{"inner", "outer"}));
  }

  void line_load_on_a_named_edge() {
    // Tip shear P as a line load P / b on the file's edge `tip`: Timoshenko's tip deflection.
    const double P = 1.0;
    const double want = -(P * kL * kL * kL / (3 * kE * kI) + P * kL / (kK * kG * kA));
    Case c = strip(obj_);
    c.loads.push_back(line_load({0, 0, -P / kB}));
    const Tip g = tip(c);
    testing_rows::print_row("OBJ strip, line load on the file's edge tip", g.stats, g.w, want,
                            0.01);
    QVERIFY2(rel(g.w, want) < 0.01, qPrintable(QString("%1 vs beam %2").arg(g.w).arg(want)));
    // Edge-local axes: component 3 is the surface normal (its sign is the file's orientation).
    Case l = strip(obj_);
    l.loads.push_back(line_load({0, 0, -P / kB * g.n_z}, Axes::EdgeLocal));
    const double wl = tip(l).w;
    QVERIFY2(rel(wl, g.w) < 1e-9, qPrintable(QString("edge-local %1 vs %2").arg(wl).arg(g.w)));
  }

  void edge_moment_on_a_named_edge() {
    // A tip moment M (per length M / b): w = -M L^2 / (2 E I) for the normal +z; positive turns
    // the normal towards the outward edge normal, so the sign follows the file's orientation.
    const double M = 10.0;
    Case c = strip(obj_);
    LoadSpec l;
    l.type = LoadType::EdgeMoment, l.edge = "tip", l.magnitude = M / kB;
    c.loads.push_back(l);
    const Tip t = tip(c);
    const double want = -t.n_z * M * kL * kL / (2 * kE * kI);
    testing_rows::print_row("OBJ strip, edge moment on the file's edge tip", t.stats, t.w, want,
                            0.01);
    QVERIFY2(rel(t.w, want) < 0.01, qPrintable(QString("%1 vs beam %2").arg(t.w).arg(want)));
  }

  void general_constraint_on_a_named_edge() {
    // All six components fixed in edge-local axes (and in global axes) is the clamped support.
    Case clamped = strip(obj_);
    clamped.loads.push_back(line_load({0, 0, -5.0}));
    const double want = tip(clamped).w;
    for (Axes axes : {Axes::EdgeLocal, Axes::Global}) {
      Case c = clamped;
      c.supports[0].type = SupportType::Constraint;
      c.supports[0].fix = {"u1", "u2", "u3", "r1", "r2", "r3"};
      c.supports[0].axes = axes;
      const double w = tip(c).w;
      QVERIFY2(rel(w, want) < 1e-9,
               qPrintable(QString("constraint %1 vs clamped %2").arg(w).arg(want)));
    }
    // r3 (edge-local: about the surface normal) is the drilling rotation the shell does not
    // have: leaving it out is the same support.
    Case five = clamped;
    five.supports[0].type = SupportType::Constraint;
    five.supports[0].fix = {"u1", "u2", "u3", "r1", "r2"};
    five.supports[0].axes = Axes::EdgeLocal;
    const double w5 = tip(five).w;
    QVERIFY2(rel(w5, want) < 1e-9, qPrintable(QString("five %1 vs clamped %2").arg(w5).arg(want)));
  }

  void pressure_on_a_named_region() {
    // Pressure q on the region `outer` (x > 0): a cantilever under w = q b over [a, L], a = L/2:
    // tip w = w (3 L^4 - 4 a^3 L + a^4) / (24 E I) + w ((L - a) a + (L - a)^2 / 2) / (k G A),
    // against the normal: its sign follows the file's orientation.
    const double q = 50.0, w = q * kB, a = kL / 2;
    const double beam =
        w * (3 * std::pow(kL, 4) - 4 * a * a * a * kL + std::pow(a, 4)) / (24 * kE * kI) +
        w * ((kL - a) * a + 0.5 * (kL - a) * (kL - a)) / (kK * kG * kA);
    Case c = strip(obj_);
    LoadSpec l;
    l.type = LoadType::Pressure, l.magnitude = q, l.area = LoadArea::Region, l.region = "outer";
    c.loads.push_back(l);
    const Tip t = tip(c);
    const double want = -t.n_z * beam;
    testing_rows::print_row("OBJ strip, pressure on the file's region outer", t.stats, t.w, want,
                            0.01);
    QVERIFY2(rel(t.w, want) < 0.01, qPrintable(QString("%1 vs beam %2").arg(t.w).arg(want)));
    // The box x >= 0 holds exactly the stress points of the region's triangles.
    Case b = c;
    b.loads[0].area = LoadArea::Box, b.loads[0].box_min = {0, -1, -1},
    b.loads[0].box_max = {1, 1, 1};
    const double wb = tip(b).w;
    QVERIFY2(rel(wb, t.w) < 1e-9, qPrintable(QString("box %1 vs region %2").arg(wb).arg(t.w)));
  }

  void bad_names_are_refused_naming_the_field() {
    Case c = strip(obj_);
    LoadSpec l;
    l.type = LoadType::Pressure, l.magnitude = 1, l.area = LoadArea::Region, l.region = "roof";
    c.loads.push_back(l);
    try {
      validate_case(c);
      QFAIL("accepted an unknown region");
    } catch (const InputError& e) {
      QCOMPARE(QString::fromStdString(e.path()), QString("loads.0.region"));
      QVERIFY2(QString(e.what()).contains("'roof'") && QString(e.what()).contains("inner, outer"),
               e.what());
    }
    Case d = strip(obj_);
    d.loads.push_back(line_load({0, 0, 1}));
    d.loads[0].edge = "x_max";
    try {
      validate_case(d);
      QFAIL("accepted an unknown edge");
    } catch (const InputError& e) {
      QCOMPARE(QString::fromStdString(e.path()), QString("loads.0.edge"));
      QVERIFY2(QString(e.what()).contains("tip"), e.what());  // lists the file's edges
    }
  }
};

QTEST_GUILESS_MAIN(TestMeshLoads)
#include "test_mesh_loads.moc"
