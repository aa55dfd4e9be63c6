// `shellsph run` and `shellsph export` through the executable, headless: exit codes and
// messages on bad input, --set overrides, the --json summary, projects and exports.
// The runs use the shipped cases at coarse resolution (--set), so they take seconds.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest/QtTest>
#include <cmath>

namespace {

struct Outcome {
  int exit_code = -1;
  QString out, err;
  QJsonObject json;  // the last stdout line, when it is a JSON object
};

const QString kCases = QStringLiteral(SHELLSPH_SOURCE_DIR "/cases/");
// The clamped plate, coarse: 6 x 6 particles on the quarter.
const QStringList kQuickPlate = {kCases + "clamped_plate.json", "--set",
                                 "discretisation.spacing=0.1"};

Outcome shellsph(const QStringList& args) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* var : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) env.remove(var);
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(SHELLSPH_EXE), args);
  Outcome o;
  if (!p.waitForFinished(110000) || p.exitStatus() != QProcess::NormalExit) {
    o.err = "did not finish normally: " + p.errorString();
    return o;
  }
  o.exit_code = p.exitCode();
  o.out = QString::fromUtf8(p.readAllStandardOutput());
  o.err = QString::fromUtf8(p.readAllStandardError());
  const QStringList lines = o.out.split('\n', Qt::SkipEmptyParts);
  if (!lines.isEmpty()) o.json = QJsonDocument::fromJson(lines.last().toUtf8()).object();
  return o;
}

}  // namespace

class TestCliRun : public QObject {
  Q_OBJECT

 private slots:
  void bad_input_names_the_field_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("fragment");
    const QString plate = kCases + "clamped_plate.json";
    QTest::newRow("negative thickness")
        << QStringList{plate, "--set", "geometry.thickness=-0.01"}
        << "geometry.thickness: -0.01 is not allowed; must be > 0 m";
    QTest::newRow("typo") << QStringList{plate, "--set", "discretisation.spacnig=0.1"}
                          << "did you mean 'spacing'?";
    QTest::newRow("edge") << QStringList{plate, "--set", "supports.0.edge=rim"}
                          << "supports.0.edge: 'rim'";
    QTest::newRow("set syntax") << QStringList{plate, "--set", "geometry.thickness"}
                                << "PATH=VALUE";
    QTest::newRow("missing file") << QStringList{"/nonexistent/case.json"}
                                  << "cannot open the case file";
    QTest::newRow("no input") << QStringList{} << "no case given";
    QTest::newRow("unknown option") << QStringList{plate, "--fast"} << "unknown option '--fast'";
    QTest::newRow("set without value") << QStringList{plate, "--set"} << "--set needs a value";
    QTest::newRow("linear solver") << QStringList{plate, "--set", "analysis.static_method=implicit",
                                                  "--set", "analysis.linear_solver=cg"}
                                   << "analysis.linear_solver: 'cg'";
    QTest::newRow("CG on an arc length")
        << QStringList{plate,
                       "--set",
                       "analysis.static_method=implicit",
                       "--set",
                       "analysis.nonlinear=true",
                       "--set",
                       "analysis.path_following=riks",
                       "--set",
                       "analysis.linear_solver=iterative"}
        << "analysis.linear_solver: 'iterative' is not allowed with arc length "
           "(analysis.path_following riks)";
  }

  void bad_input_names_the_field() {
    QFETCH(QStringList, args);
    QFETCH(QString, fragment);
    const Outcome o = shellsph(QStringList{"run"} + args);
    QCOMPARE(o.exit_code, 2);
    QVERIFY2(o.err.contains(fragment), qPrintable(o.err));
    QVERIFY2(!o.out.contains("stages"), qPrintable(o.out));  // nothing ran
  }

  void json_summary_has_the_documented_shape() {
    const Outcome o =
        shellsph(QStringList{"run"} + kQuickPlate + QStringList{"--set", "name=quick", "--json"});
    QVERIFY2(o.exit_code == 0, qPrintable(o.err));
    const QJsonObject j = o.json;
    QVERIFY2(!j.isEmpty(), qPrintable(o.out));
    QCOMPARE(j["case"].toString(), QString("quick"));  // the --set override reached the run
    for (const char* key : {"particles", "stress_points", "steps", "wall_s"})
      QVERIFY2(j[key].isDouble(), key);
    QVERIFY(j["particles"].toInt() > 0);
    QVERIFY(j["stages"].isArray() && !j["stages"].toArray().isEmpty());
    QCOMPARE(j["status"].toString().isEmpty(), false);
    const QJsonArray u = j["probes"].toObject()["centre"].toObject()["u"].toArray();
    QCOMPARE(u.size(), 3);
    QCOMPARE(j["probes"].toObject()["centre"].toObject()["rotation"].toArray().size(), 3);
    const QJsonArray ref = j["reference"].toArray();
    QVERIFY(!ref.isEmpty());
    for (const char* key : {"quantity", "expected", "computed", "rel_error", "tolerance", "pass"})
      QVERIFY2(ref[0].toObject().contains(key), key);
    // The stage list is printed before the run, and each stage is in the summary.
    for (const QJsonValue& s : j["stages"].toArray()) QVERIFY(o.out.contains(s.toString()));
    QVERIFY2(o.err.contains("progress 100%"), qPrintable(o.err));  // plain lines: not a terminal
  }

  void override_changes_the_discretisation() {
    const Outcome coarse = shellsph(QStringList{"run"} + kQuickPlate +
                                    QStringList{"--set", "discretisation.spacing=0.125", "--json"});
    const Outcome finer = shellsph(QStringList{"run"} + kQuickPlate + QStringList{"--json"});
    QVERIFY2(coarse.exit_code == 0 && finer.exit_code == 0, qPrintable(coarse.err + finer.err));
    QVERIFY(finer.json["particles"].toInt() > coarse.json["particles"].toInt());
  }

  // analysis.linear_solver from the command line: the iterative solver (CG) gives the direct
  // solver's deflection to 1e-7 relative (CG stops at a residual of 1e-10 of the load; the
  // deflection's condition is far better than K's), on the flat clamped plate and on the
  // Scordelis-Lo roof (curved: membrane and bending coupled), and the log says which ran: the
  // envelope Cholesky for the plate's 180 equations, CHOLMOD (its module loaded from beside the
  // executable) for the roof's 2,470.
  void linear_solver_is_chosen_in_the_case_data() {
    QTest::addColumn<QStringList>("model");
    QTest::addColumn<QString>("probe");
    QTest::addColumn<QString>("factor");
    QTest::newRow("clamped plate") << kQuickPlate << "centre"
                                   << "envelope Cholesky";
    QTest::newRow("Scordelis-Lo roof") << QStringList{kCases + "scordelis_lo_roof.json"} << "B"
                                       << "CHOLMOD supernodal Cholesky";
  }
  void linear_solver_is_chosen_in_the_case() {
    QFETCH(QStringList, model);
    QFETCH(QString, probe);
    QFETCH(QString, factor);
    const QStringList implicit = model + QStringList{"--set", "analysis.static_method=implicit",
                                                     "--set", "analysis.nonlinear=false", "--json"};
    const Outcome direct = shellsph(QStringList{"run"} + implicit +
                                    QStringList{"--set", "analysis.linear_solver=direct"});
    const Outcome cg = shellsph(QStringList{"run"} + implicit +
                                QStringList{"--set", "analysis.linear_solver=iterative"});
    QVERIFY2(direct.exit_code == 0 && cg.exit_code == 0, qPrintable(direct.err + cg.err));
    QVERIFY2((direct.out + direct.err).contains(factor), qPrintable(direct.err));
    QVERIFY2((cg.out + cg.err).contains("conjugate gradients"), qPrintable(cg.err));
    const double wd =
        direct.json["probes"].toObject()[probe].toObject()["u"].toArray()[2].toDouble();
    const double wc = cg.json["probes"].toObject()[probe].toObject()["u"].toArray()[2].toDouble();
    QVERIFY2(std::abs(wd) > 1e-9, qPrintable(QString::number(wd)));  // a deflection, not zero
    QVERIFY2(std::abs(wc / wd - 1) < 1e-7, qPrintable(QString("%1 vs %2").arg(wc).arg(wd)));
  }

  void project_round_trip_through_the_command_line() {
    QTemporaryDir dir;
    const QString project = dir.filePath("plate.h5");
    const Outcome run = shellsph(QStringList{"run"} + kQuickPlate + QStringList{"-o", project});
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    QVERIFY(QFile::exists(project));
    // A project is accepted as input: its case runs again (with overrides).
    const Outcome rerun = shellsph(
        {"run", project, "--set", "name=again", "--set", "discretisation.spacing=0.125", "--json"});
    QVERIFY2(rerun.exit_code == 0, qPrintable(rerun.err));
    QCOMPARE(rerun.json["case"].toString(), QString("again"));
    const Outcome exp =
        shellsph({"export", project, "--vtu", dir.filePath("vtu"), "--csv", dir.filePath("p.csv")});
    QVERIFY2(exp.exit_code == 0, qPrintable(exp.err));
    QVERIFY(QFile::exists(dir.filePath("vtu/clamped_plate.pvd")));
    QFile csv(dir.filePath("p.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QVERIFY(csv.readLine().startsWith("kind,name,frame,time_s"));
  }

  void export_errors() {
    QTemporaryDir dir;
    QFile junk(dir.filePath("junk.h5"));
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write("not a project");
    junk.close();
    Outcome o = shellsph({"export", dir.filePath("junk.h5"), "--csv", dir.filePath("x.csv")});
    QCOMPARE(o.exit_code, 2);
    QVERIFY2(o.err.contains("not a ShellSPH project"), qPrintable(o.err));
    o = shellsph({"export", dir.filePath("junk.h5")});
    QCOMPARE(o.exit_code, 2);
    QVERIFY2(o.err.contains("nothing to write"), qPrintable(o.err));
  }

  // A time step far above the stable limit must end as a reported numerical failure.
  void numerical_failure_exits_non_zero() {
    const Outcome o =
        shellsph({"run", kCases + "spherical_cap.json", "--set", "discretisation.spacing=0.04",
                  "--set", "analysis.dt_override=5e-5", "--json"});
    QCOMPARE(o.exit_code, 1);
    QVERIFY2(o.err.contains("the run failed"), qPrintable(o.err));
    QCOMPARE(o.json["status"].toString(), QString("failed"));
  }
};

QTEST_GUILESS_MAIN(TestCliRun)
#include "test_cli_run.moc"
