#pragma once
// Runs a case on a worker thread. The core's run_case is called with a RunObserver whose
// callbacks (on the solver thread) copy what the GUI needs and post it through queued signals;
// the GUI never touches solver data. Stop sets an atomic flag the core polls; Pause blocks the
// observer's callback on a condition variable until resumed (or stopped).
#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <QTimer>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>

#include "core/simulation/simulation.hpp"
#include "ui/desktop/live_budget.hpp"

namespace shellsph::desktop {

// A snapshot posted to the GUI: one frame and the run's accumulated records without its frames
// (histories, lines, energies, convergence), all copies.
struct LiveUpdate {
  Frame frame;
  RunResult so_far;  // frames left empty
};

class RunWorker;

class RunController : public QObject {
  Q_OBJECT
 public:
  enum class State { Idle, Running, Paused, Stopping };
  explicit RunController(QObject* parent = nullptr);
  ~RunController() override;

  State state() const { return state_; }
  bool isBusy() const { return state_ != State::Idle; }
  // How often the live view is fed (live_budget.hpp): by default as often as keeps the
  // display's CPU within 10 % of the solver's.
  void setLiveMode(LiveMode m) { budget_.setMode(m); }
  LiveMode liveMode() const { return budget_.mode(); }
  // Expected display CPU [s] of a run's first live frame before one was measured (see
  // LiveBudget::setFirstFramePrior).
  void setFirstFramePrior(double seconds) { budget_.setFirstFramePrior(seconds); }
  // Display and solver CPU time of the current (or last) run so far [s].
  CpuSplit cpuUsed() const;
  // Live updates emitted in the current (or last) run.
  long liveUpdatesSent() const { return live_sent_; }
  // Frames the worker has sent in the current (or last) run, saved and live ones: counted on
  // the worker's side, so it does not depend on how often the GUI repaints.
  long framesSent() const;
  // Pauses the run as soon as the worker has sent frame `n` (1 = the first of the run; 0 = no
  // such pause). The worker blocks right after posting that frame, so the run can be looked at
  // in exactly that state; resume() continues. Cleared when reached and when the run ends.
  void pauseAtFrame(long n);

 public slots:
  void start(const shellsph::Case& c);
  void pause();
  void resume();
  void stop();  // keeps the results computed so far

 signals:
  void stateChanged(shellsph::desktop::RunController::State state);
  void logLine(const QString& line);
  void progress(const shellsph::Progress& p);
  // Every frame the worker sends, in order (not throttled; for counting, not for rendering).
  void workerFrame(std::shared_ptr<const shellsph::desktop::LiveUpdate> update);
  // Throttled: at most one per live interval, always the newest snapshot.
  void liveUpdate(std::shared_ptr<const shellsph::desktop::LiveUpdate> update);
  void finished(std::shared_ptr<const shellsph::RunResult> result);
  void failed(const QString& message);

 private slots:
  void onWorkerUpdate(std::shared_ptr<const shellsph::desktop::LiveUpdate> update);
  void onWorkerProgress(const shellsph::Progress& p);
  void onWorkerDone(std::shared_ptr<const shellsph::RunResult> result, const QString& error);
  void flushLive();
  void onWorkerPaused();

 private:
  void setState(State s);
  QThread thread_;
  RunWorker* worker_ = nullptr;
  State state_ = State::Idle;
  QTimer live_timer_;
  QElapsedTimer wall_;
  // The limit is 10 % of the solver's CPU; the budget plans for 9 %: what the next update
  // costs is predicted from the last ones (they vary by some 20 %).
  LiveBudget budget_{0.09};
  double eta_ = -1, eta_at_ = 0;  // the newest progress's ETA [s] and when it came [s]
  CpuSplit last_cpu_;             // the split at the end of the last run
  long live_sent_ = 0;
  std::shared_ptr<const LiveUpdate> pending_;
  std::optional<Progress> pending_progress_;  // the newest progress not yet shown
  void flushProgress();                       // emits it now (if any)
};

// The object living on the worker thread. Shared control flags are owned here.
class RunWorker : public QObject, public RunObserver {
  Q_OBJECT
 public:
  std::atomic<bool> stop_flag{false};
  std::atomic<long> frames_sent{0};  // frames posted in this run
  std::atomic<long> pause_at{0};     // > 0: pause after posting this frame
  void setPaused(bool paused);

  void on_log(const std::string& line) override;
  void on_progress(const Progress& p) override;
  void on_frame(const Frame& frame, const RunResult& so_far) override;

 public slots:
  void run(const shellsph::Case& c);

 signals:
  void logLine(const QString& line);
  void progress(const shellsph::Progress& p);
  void update(std::shared_ptr<const shellsph::desktop::LiveUpdate> update);
  void done(std::shared_ptr<const shellsph::RunResult> result, const QString& error);
  void pausedItself();  // pause_at was reached

 private:
  void waitWhilePaused();
  std::mutex mutex_;
  std::condition_variable resume_;
  bool paused_ = false;
};

}  // namespace shellsph::desktop

Q_DECLARE_METATYPE(shellsph::Case)
Q_DECLARE_METATYPE(shellsph::Progress)
Q_DECLARE_METATYPE(std::shared_ptr<const shellsph::desktop::LiveUpdate>)
Q_DECLARE_METATYPE(std::shared_ptr<const shellsph::RunResult>)
