// core/study without running anything: --vary parsing and the cartesian product, the plan
// check (bad paths and values are named before any run), the order fit on synthetic power laws,
// reading the real --json report writer's output, and the CSV / Markdown tables.
//
// Tolerances: the slope of an exact power law e = C h^p fitted in double precision is exact to
// round-off (~1e-14 relative); 1e-9 leaves ample margin while any wrong formula (log base,
// sign, pairing of points) gives an O(1) error.
#include <QtTest>
#include <cmath>

#include "core/io/run_report.hpp"
#include "core/model/errors.hpp"
#include "core/study/analysis.hpp"
#include "core/study/plan.hpp"
#include "core/study/table.hpp"

using namespace shellsph;
using namespace shellsph::study;

namespace {

const std::string kPlate = SHELLSPH_SOURCE_DIR "/cases/clamped_plate.json";

// A study of two settings x three spacings with errors e = C h^p exactly, and the wall time
// growing like h^-3.
Study synthetic_study(double p_a, double p_b) {
  Study s;
  s.case_name = "synthetic";
  s.variations = {{"analysis.static_method", {"a", "b"}},
                  {"discretisation.spacing", {"0.2", "0.1", "0.05"}}};
  for (const Combination& c : combinations(s.variations)) {
    StudyRow r;
    r.values = {s.variations[0].values[c.index[0]], s.variations[1].values[c.index[1]]};
    const double h = std::stod(r.values[1]);
    const double p = c.index[0] == 0 ? p_a : p_b;
    r.status = "converged";
    r.wall_s = 1e-3 * std::pow(h, -3);
    r.quantities.push_back({"w", -1.0, -1.0 + 0.5 * std::pow(h, p), 0.5 * std::pow(h, p), true});
    s.rows.push_back(r);
  }
  return s;
}

}  // namespace

class TestStudyLogic : public QObject {
  Q_OBJECT

 private slots:
  void values_split_at_top_level_commas() {
    const Variation v = parse_variation("loads.0.direction=[0,0,-9.8], [0,0,-98],\"a,b\"");
    QCOMPARE(v.path, std::string("loads.0.direction"));
    QCOMPARE(v.values.size(), std::size_t(3));
    QCOMPARE(v.values[0], std::string("[0,0,-9.8]"));
    QCOMPARE(v.values[1], std::string("[0,0,-98]"));
    QCOMPARE(v.values[2], std::string("\"a,b\""));
  }

  void malformed_variations_are_named_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("fragment");
    QTest::newRow("no =") << "discretisation.spacing"
                          << "is not PATH=V1,V2";
    QTest::newRow("empty path") << "=1,2"
                                << "empty PATH";
    QTest::newRow("empty value") << "discretisation.spacing=0.1,,0.05"
                                 << "empty value";
    QTest::newRow("bracket") << "loads.0.direction=[0,0,1"
                             << "unbalanced";
  }
  void malformed_variations_are_named() {
    QFETCH(QString, text);
    QFETCH(QString, fragment);
    try {
      parse_variation(text.toStdString());
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.path(), std::string("--vary"));
      QVERIFY2(QString(e.what()).contains(fragment), e.what());
    }
  }

  void cartesian_product_last_fastest() {
    const std::vector<Variation> vs = {{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}};
    const std::vector<Combination> cs = combinations(vs);
    QCOMPARE(cs.size(), std::size_t(6));
    QCOMPARE(cs[0].assignments, (std::vector<std::string>{"a=1", "b=x"}));
    QCOMPARE(cs[1].assignments, (std::vector<std::string>{"a=1", "b=y"}));
    QCOMPARE(cs[3].assignments, (std::vector<std::string>{"a=2", "b=x"}));
    QCOMPARE(cs[5].index, (std::vector<std::size_t>{1, 2}));
    QCOMPARE(combinations({}).size(), std::size_t(1));
  }

  void plan_check_names_bad_path_and_value_data() {
    QTest::addColumn<QString>("vary");
    QTest::addColumn<QString>("fragment");
    QTest::newRow("typo") << "discretisation.spacnig=0.1,0.05"
                          << "--vary discretisation.spacnig=0.1";
    QTest::newRow("suggestion") << "discretisation.spacnig=0.1,0.05"
                                << "did you mean 'spacing'?";
    QTest::newRow("bad value") << "geometry.thickness=0.1,-0.01"
                               << "--vary geometry.thickness=-0.01";
    QTest::newRow("bad enum") << "analysis.static_method=velocity_smoothing,magic"
                              << "kinetic_damping";
  }
  void plan_check_names_bad_path_and_value() {
    QFETCH(QString, vary);
    QFETCH(QString, fragment);
    StudyPlan plan;
    plan.case_path = kPlate;
    plan.variations.push_back(parse_variation(vary.toStdString()));
    try {
      check_plan(plan);
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains(fragment), e.what());
    }
  }

  void plan_check_rejects_conflicts() {
    StudyPlan plan;
    plan.case_path = kPlate;
    plan.variations = {parse_variation("discretisation.spacing=0.1,0.05")};
    plan.sets = {"discretisation.spacing=0.2"};
    QVERIFY_EXCEPTION_THROWN(check_plan(plan), InputError);
    plan.sets.clear();
    plan.variations.push_back(parse_variation("discretisation.spacing=0.125"));
    QVERIFY_EXCEPTION_THROWN(check_plan(plan), InputError);
    plan.variations.pop_back();
    check_plan(plan);  // the valid plan passes
  }

  void slope_of_exact_power_law() {
    const Study s = synthetic_study(2.0, 1.5);
    const std::vector<OrderEstimate> orders = observed_orders(s);
    QCOMPARE(orders.size(), std::size_t(2));
    QCOMPARE(orders[0].setting, std::string("static_method=a"));
    QVERIFY(std::abs(orders[0].order - 2.0) < 1e-9);
    QVERIFY(std::abs(orders[0].finest_order - 2.0) < 1e-9);
    QVERIFY(std::abs(orders[1].order - 1.5) < 1e-9);
    QVERIFY(orders[0].note.empty());
    QCOMPARE(orders[0].spacing, (std::vector<double>{0.2, 0.1, 0.05}));  // coarse to fine
  }

  void non_monotone_error_is_flagged_and_failures_left_out() {
    Study s = synthetic_study(2.0, 2.0);
    s.rows[1].quantities[0].rel_error = 1.0;  // setting a, h = 0.1: worse than h = 0.2
    s.rows[5].status = "failed";              // setting b, finest: left out
    const std::vector<OrderEstimate> orders = observed_orders(s);
    QVERIFY(orders[0].note.find("not decrease") != std::string::npos);
    QCOMPARE(orders[1].spacing.size(), std::size_t(2));
    QVERIFY(std::abs(orders[1].order - 2.0) < 1e-9);
  }

  void sign_change_is_flagged() {
    Study s = synthetic_study(2.0, 2.0);
    s.rows[2].quantities[0].computed = -1.0 - 0.5 * 0.05 * 0.05;  // finest of setting a overshoots
    QVERIFY(observed_orders(s)[0].sign_changes);
    QVERIFY(observed_orders(s)[0].note.find("changes sign") != std::string::npos);
    QVERIFY(!observed_orders(s)[1].sign_changes);
  }

  void spacing_from_counts() {
    Study s;
    s.variations = {{"discretisation.count_u", {"5", "9"}}};
    StudyRow r;
    r.values = {"9"};
    QCOMPARE(row_spacing(s, r), 1.0 / 8.0);
    s.variations = {{"discretisation.mls_order", {"2"}}};
    QVERIFY(std::isnan(row_spacing(s, r)));
    QVERIFY(observed_orders(s).empty());  // no resolution varied: no order
  }

  void diagram_series_per_setting() {
    const Study s = synthetic_study(2.0, 1.0);
    const std::vector<WorkPrecisionSeries> ws = work_precision_series(s);
    QCOMPARE(ws.size(), std::size_t(2));
    QCOMPARE(ws[0].label, std::string("static_method=a"));
    QCOMPARE(ws[0].wall_s.size(), std::size_t(3));
    QCOMPARE(ws[1].rel_error[2], 0.5 * 0.05);
    QVERIFY(work_precision_series(s, "other").empty());
  }

  void reads_the_real_run_report() {
    RunResult r;
    r.input.name = "x";
    r.status = RunStatus::Converged;
    r.stats.particles = 36, r.stats.stress_points = 100, r.stats.steps = 1234, r.stats.wall_s = 0.5;
    r.stats.dt = 1e-6, r.stats.dt_stable = 1.25e-6, r.stats.peak_memory_mb = 12.5;
    r.reference.push_back({"centre deflection", -2.0, -1.9, 0.05, 0.01, false, "src"});
    r.reference.push_back({"gone", 1.0, std::nan(""), std::nan(""), 0.01, false, "src"});
    StudyRow row;
    row.peak_memory_mb = 74;  // what wait4 gave: the study's own pages shared until exec
    read_run_report(run_report_json(r), row);
    QCOMPARE(row.peak_memory_mb, 12.5);  // the run's own high-water mark
    QCOMPARE(row.particles, 36L);
    QCOMPARE(row.steps, 1234L);
    QCOMPARE(row.wall_s, 0.5);
    QCOMPARE(row.dt_stable, 1.25e-6);
    QCOMPARE(row.status, std::string("converged"));
    QCOMPARE(row.quantities.size(), std::size_t(2));
    QCOMPARE(row.quantities[0].computed, -1.9);
    QVERIFY(row.quantities[0].measured);
    QVERIFY(!row.quantities[1].measured);  // null in the report: not a number in the table
    QVERIFY_EXCEPTION_THROWN(read_run_report("not json", row), std::runtime_error);
  }

  void csv_and_markdown_tables() {
    Study s = synthetic_study(2.0, 1.0);
    s.rows[2].status = "failed";
    s.rows[2].message = "numerical failure at step 7: energy balance, with a comma";
    const std::string csv = study_csv(s);
    const QStringList lines = QString::fromStdString(csv).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 7);
    QVERIFY2(lines[0].startsWith(
                 "analysis.static_method,discretisation.spacing,particles,stress_points,steps,"
                 "wall_s,process_s,peak_memory_mb,dt,w computed,w rel_error,status,message"),
             qPrintable(lines[0]));
    QVERIFY2(lines[3].contains("\"numerical failure at step 7: energy balance, with a comma\""),
             qPrintable(lines[3]));
    QVERIFY2(lines[1].startsWith("a,0.2,"), qPrintable(lines[1]));
    const std::string md = study_markdown(s);
    QVERIFY(md.find("| analysis.static_method | discretisation.spacing |") != std::string::npos);
    QVERIFY(md.find("-2.00") != std::string::npos);  // (computed - expected) / expected = 0.02 / -1
    QVERIFY(md.find("## Observed convergence order") != std::string::npos);
    QVERIFY(md.find("numerical failure at step 7") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TestStudyLogic)
#include "test_study_logic.moc"
