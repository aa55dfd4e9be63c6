// The live-view budget (ui/desktop/live_budget.hpp) with given CPU figures (no clock): a frame
// is allowed only while the display's CPU since the run started, plus what a frame was measured
// to cost (the first frame of a run: its own estimate), is within the fraction of the solver's,
// the mode's interval has passed and the run is not about to end; Off never, Unlimited
// whenever the interval has passed. And the CPU split of this process is sane (display = this
// thread; a busy second thread is solver).
#include <QTest>
#include <algorithm>
#include <cmath>
#include <ctime>
#include <thread>

#include "ui/desktop/live_budget.hpp"

using namespace shellsph::desktop;

class TestLiveBudget : public QObject {
  Q_OBJECT
 private slots:
  void budgetDecides() {
    LiveBudget b;
    b.start({1.0, 5.0}, 0.0);  // CPU already used before the run does not count
    b.measure({1.0, 5.0});     // the run's start cost nothing: both estimates 0
    QCOMPARE(b.frameCost(), 0.0);
    QCOMPARE(b.statusCost(), 0.0);
    QVERIFY(b.allow({1.0, 5.0}, 0.2));  // nothing used yet: 0 + 0 <= 0
    b.shown(0.2, {1.0, 5.0});
    QVERIFY(!b.allow({1.0, 6.0}, 0.25));  // interval 0.1 s not passed
    b.measure({1.2, 6.0});                // that frame cost 0.2 s
    QVERIFY(std::abs(b.frameCost() - 0.2) < 1e-12);
    QVERIFY(!b.allow({1.2, 8.0}, 0.5));  // 0.2 used fits 10 % of 3 s, but not 0.2 + 0.2 more
    QVERIFY(b.allow({1.2, 9.0}, 0.6));   // 0.2 + 0.2 <= 0.1 * 4
    const CpuSplit u = b.used({1.2, 7.0});
    QVERIFY(std::abs(u.display - 0.2) < 1e-12);
    QVERIFY(std::abs(u.solver - 2.0) < 1e-12);
  }

  // Refused at 0.5 s for 1 s of solver CPU missing: no check is worth a CPU sample before the
  // solver could have earned it on every core, except the status line's 5 s.
  void noSampleBeforeTheBudgetCanFit() {
    LiveBudget b;
    b.start({0, 0}, 0);
    b.shown(0.1, {0, 0});
    b.statusShown(0.1, {0, 0});
    b.measure({0.1, 1.0});               // a frame costs 0.1 s
    QVERIFY(!b.allow({0.1, 1.0}, 0.5));  // needs 0.2 <= 0.1 * solver: 1 s more
    const double cores = std::max(1u, std::thread::hardware_concurrency());
    QVERIFY(!b.due(0.5 + 0.9 / cores));
    QVERIFY(b.due(0.5 + 1.1 / cores));
    LiveBudget slow;  // a long wait still lets the status line move every 5 s
    slow.start({0, 0}, 0);
    slow.statusShown(0.0, {0, 0});
    slow.measure({1.0, 1.0});
    QVERIFY(!slow.allowStatus({1.0, 1.0}, 1.5));
    QVERIFY(!slow.due(4.9));
    QVERIFY(slow.due(5.0));
  }

  // The cost of a status update is measured on its own; one shown with a frame is part of the
  // frame's repaint.
  void statusCostMeasured() {
    LiveBudget b;
    b.start({0, 0}, 0);
    b.statusShown(1.0, {0.1, 2.0});
    b.measure({0.15, 2.0});
    QVERIFY(std::abs(b.statusCost() - 0.05) < 1e-12);
    QVERIFY(b.allowStatus({0.15, 2.0}, 2.1));   // 0.15 + 0.05 <= 0.2
    QVERIFY(!b.allowStatus({0.16, 2.0}, 2.1));  // 0.21 > 0.2
    b.shown(3.0, {0.2, 5.0});
    b.statusShown(3.0, {0.2, 5.0});
    b.measure({0.5, 5.0});
    QVERIFY(std::abs(b.frameCost() - 0.3) < 1e-12);
    QVERIFY(std::abs(b.statusCost() - 0.05) < 1e-12);
    // Frames first: a status update alone must leave room for a frame's 0.3 s.
    QVERIFY(!b.allowStatus({0.5, 6.0}, 4.5));  // 0.5 + 0.05 <= 0.6, but not + 0.3
    QVERIFY(b.allowStatus({0.5, 8.5}, 4.5));   // 0.5 + 0.05 + 0.3 <= 0.85
    b.setMode(LiveMode::Off);                  // no frames to leave room for
    QVERIFY(b.allowStatus({0.5, 6.0}, 4.5));
  }

  // A run's first frame is budgeted at its own estimate: the prior the window gives until a
  // first frame was measured, then that measurement, in the next run too. A run too short to
  // earn it shows no frame (the short roof: 0.3 s first frame, 3.4 s of solver CPU, 9 %).
  void firstFrameHasItsOwnEstimate() {
    LiveBudget b(0.09);
    b.setFirstFramePrior(0.3);
    b.start({0, 0}, 0);
    b.measure({0.02, 0.5});  // the run's start: 20 ms, later frames assumed as cheap
    QCOMPARE(b.nextFrameCost(), 0.3);
    QVERIFY(!b.allow({0.02, 3.0}, 0.5));  // 0.02 + 0.3 > 0.09 * 3.0 = 0.27
    QVERIFY(!b.allow({0.05, 3.4}, 3.6));  // the short roof's end: 0.35 > 0.306
    QVERIFY(b.allow({0.05, 4.0}, 4.0));   // 0.35 <= 0.36
    b.shown(4.0, {0.05, 4.0});
    b.measure({0.30, 4.1});  // the first frame cost 0.25 s: it stands for the next
    QVERIFY(std::abs(b.nextFrameCost() - 0.25) < 1e-12);
    b.shown(8.0, {0.30, 8.0});
    b.measure({0.36, 8.1});  // a later frame: 0.06 s
    QVERIFY(std::abs(b.nextFrameCost() - 0.06) < 1e-12);
    // The next run: its first frame is expected to cost what the last run's first did.
    b.start({1, 10}, 20);
    b.measure({1, 10});
    QVERIFY(std::abs(b.nextFrameCost() - 0.25) < 1e-12);
    QVERIFY(!b.allow({1.0, 12.7}, 21));  // 0.25 > 0.09 * 2.7 = 0.243
    QVERIFY(b.allow({1.0, 12.8}, 21));   // 0.25 <= 0.252
    // Without a prior the start's repaint stands for it (the budget as before).
    LiveBudget c(0.09);
    c.start({0, 0}, 0);
    c.measure({0.01, 0.1});
    QVERIFY(std::abs(c.nextFrameCost() - 0.01) < 1e-12);
  }

  // Within a second of the predicted end no frame is shown: the result is drawn then anyway.
  // Unknown (negative) remaining time: the budget alone decides; Unlimited shows it.
  void noFrameJustBeforeTheEnd() {
    LiveBudget b;
    b.start({0, 0}, 0);
    b.measure({0, 0});
    QVERIFY(!b.allow({0, 10}, 5, 0.9));
    QVERIFY(b.allow({0, 10}, 5, 1.0));
    QVERIFY(b.allow({0, 10}, 5, -1));
    b.setMode(LiveMode::Unlimited);
    QVERIFY(b.allow({0, 10}, 5, 0.1));
  }

  void modes() {
    LiveBudget b;
    b.start({0, 0}, 0);
    b.setMode(LiveMode::Off);
    QVERIFY(!b.allow({0, 100}, 100));
    b.setMode(LiveMode::Unlimited);
    QVERIFY(b.allow({50, 1}, 100));  // no CPU limit
    b.setMode(LiveMode::EverySecond);
    b.shown(10, {0, 0});
    QVERIFY(!b.allow({0, 100}, 10.5));
    QVERIFY(b.allow({0, 100}, 11.0));
    QVERIFY(!b.allow({20, 100}, 12.0));  // a ceiling under the same budget
    b.setMode(LiveMode::EveryFiveSeconds);
    QCOMPARE(b.minInterval(), 5.0);
  }

  // The status line (progress) is updated at most once a second, within the budget, and at
  // least every 5 s; Unlimited every 0.1 s.
  void statusRate() {
    LiveBudget b;
    b.start({0, 0}, 0);
    QVERIFY(b.allowStatus({0, 1}, 0.05));
    b.statusShown(0.05, {0, 1});
    QVERIFY(!b.allowStatus({0, 10}, 0.9));   // within a second
    QVERIFY(b.allowStatus({0.5, 10}, 1.1));  // 0.5 <= 10 % of 10
    QVERIFY(!b.allowStatus({2, 10}, 2.0));   // over budget
    QVERIFY(b.allowStatus({2, 10}, 5.1));    // but never more than 5 s without one
    b.setMode(LiveMode::Unlimited);
    QVERIFY(!b.allowStatus({2, 10}, 0.1));
    QVERIFY(b.allowStatus({2, 10}, 0.2));
    b.setMode(LiveMode::Off);  // no frames, but the status still moves
    QVERIFY(b.allowStatus({0, 10}, 6.0));
  }

  void cpuSplitOfThisProcess() {
    // A second thread (standing for the solver) burns 100 ms of its own CPU time, however long
    // that takes on a loaded machine; this thread burns some too.
    const CpuSplit a = sample_cpu_split();
    std::thread worker([] {
      timespec t0{}, t{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
      volatile double x = 0;
      do {
        for (int i = 0; i < 100000; ++i) x = x + std::sqrt(x + 1.0);
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
      } while (double(t.tv_sec - t0.tv_sec) + 1e-9 * double(t.tv_nsec - t0.tv_nsec) < 0.1);
    });
    worker.join();
    volatile double y = 0;
    for (int i = 0; i < 20000000; ++i) y = y + 1e-9;
    const CpuSplit b = sample_cpu_split();
    qInfo("display +%.3f s, solver +%.3f s", b.display - a.display, b.solver - a.solver);
    QVERIFY(b.display > a.display);
    QVERIFY(b.solver - a.solver >= 0.09);  // the other thread counts as solver, ended or not
    QVERIFY(b.solver - a.solver < 0.5);
  }
};

QTEST_GUILESS_MAIN(TestLiveBudget)
#include "test_gui_live_budget.moc"
