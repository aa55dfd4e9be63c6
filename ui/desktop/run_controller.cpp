#include "ui/desktop/run_controller.hpp"

#include <algorithm>
#include <exception>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace shellsph::desktop {

RunController::RunController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<shellsph::Case>();
  qRegisterMetaType<shellsph::Progress>();
  qRegisterMetaType<std::shared_ptr<const LiveUpdate>>();
  qRegisterMetaType<std::shared_ptr<const RunResult>>();
  worker_ = new RunWorker;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &RunWorker::logLine, this, &RunController::logLine);
  // Progress is coalesced: shown at the status rate of the live-view budget (flushLive).
  connect(worker_, &RunWorker::progress, this, &RunController::onWorkerProgress);
  connect(worker_, &RunWorker::update, this, &RunController::onWorkerUpdate);
  connect(worker_, &RunWorker::done, this, &RunController::onWorkerDone);
  connect(worker_, &RunWorker::pausedItself, this, &RunController::onWorkerPaused);
  live_timer_.setInterval(100);  // checks at 10 Hz; the budget decides (live_budget.hpp)
  connect(&live_timer_, &QTimer::timeout, this, &RunController::flushLive);
  thread_.setObjectName("shellsph-solver");
  thread_.start();
}

RunController::~RunController() {
  worker_->stop_flag = true;
  worker_->setPaused(false);
  thread_.quit();
  thread_.wait();
}

void RunController::setState(State s) {
  if (s == state_) return;
  state_ = s;
  emit stateChanged(s);
}

void RunController::start(const Case& c) {
  if (isBusy()) return;
  worker_->stop_flag = false;
  worker_->frames_sent = 0;
  worker_->setPaused(false);
  pending_.reset();
  pending_progress_.reset();
  live_sent_ = 0;
  eta_ = -1;
  wall_.start();
  budget_.start(sample_cpu_split(), 0.0);
  setState(State::Running);
  live_timer_.start();
  QMetaObject::invokeMethod(worker_, "run", Qt::QueuedConnection, Q_ARG(shellsph::Case, c));
}

void RunController::pause() {
  if (state_ != State::Running) return;
  worker_->setPaused(true);
  flushProgress();
  setState(State::Paused);
}

void RunController::resume() {
  if (state_ != State::Paused) return;
  worker_->setPaused(false);
  setState(State::Running);
}

void RunController::stop() {
  if (state_ != State::Running && state_ != State::Paused) return;
  worker_->stop_flag = true;
  worker_->setPaused(false);  // a paused solver must wake up to see the flag
  setState(State::Stopping);
}

long RunController::framesSent() const {
  return worker_->frames_sent.load();
}

void RunController::pauseAtFrame(long n) {
  worker_->pause_at = std::max(0L, n);
}

void RunController::onWorkerPaused() {
  flushProgress();  // the status says where it stopped
  if (state_ == State::Running) setState(State::Paused);
}

void RunController::onWorkerUpdate(std::shared_ptr<const LiveUpdate> u) {
  emit workerFrame(u);
  pending_ = std::move(u);
}

void RunController::onWorkerProgress(const Progress& p) {
  pending_progress_ = p;
  eta_ = p.eta_s;
  eta_at_ = wall_.elapsed() / 1000.0;
}

void RunController::flushProgress() {
  if (!pending_progress_) return;
  const Progress p = *pending_progress_;
  pending_progress_.reset();
  emit progress(p);
}

void RunController::flushLive() {
  if (!pending_ && !pending_progress_) return;
  const double now = wall_.elapsed() / 1000.0;
  const bool paused = state_ == State::Paused;
  if (!paused && !budget_.due(now)) return;  // no CPU sample (it reads /proc) when none is due
  const CpuSplit cpu = sample_cpu_split();
  budget_.measure(cpu);
  // A paused run is being looked at: its newest frame is shown at once, whatever the mode.
  const double remaining = eta_ < 0 ? -1.0 : std::max(0.0, eta_ - (now - eta_at_));
  if (pending_ && (paused || budget_.allow(cpu, now, remaining))) {
    budget_.shown(now, cpu);
    ++live_sent_;
    emit liveUpdate(std::move(pending_));
    pending_.reset();
    if (!paused && pending_progress_) {  // the status goes with the frame: one repaint
      budget_.statusShown(now, cpu);
      flushProgress();
    }
  } else if (pending_progress_ && !paused && budget_.allowStatus(cpu, now)) {
    budget_.statusShown(now, cpu);
    flushProgress();
  }
}

CpuSplit RunController::cpuUsed() const {
  return budget_.used(isBusy() ? sample_cpu_split() : last_cpu_);
}

void RunController::onWorkerDone(std::shared_ptr<const RunResult> result, const QString& error) {
  live_timer_.stop();
  pending_.reset();
  pending_progress_.reset();
  last_cpu_ = sample_cpu_split();
  worker_->pause_at = 0;
  setState(State::Idle);
  if (result)
    emit finished(std::move(result));
  else
    emit failed(error);
}

void RunWorker::setPaused(bool paused) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = paused;
  }
  resume_.notify_all();
}

void RunWorker::waitWhilePaused() {
  std::unique_lock<std::mutex> lock(mutex_);
  resume_.wait(lock, [this] { return !paused_ || stop_flag.load(); });
}

void RunWorker::on_log(const std::string& line) {
  emit logLine(QString::fromStdString(line));
}

void RunWorker::on_progress(const Progress& p) {
  emit progress(p);
  waitWhilePaused();
}

void RunWorker::on_frame(const Frame& frame, const RunResult& so_far) {
  auto u = std::make_shared<LiveUpdate>();
  u->frame = frame;
  // Copy the accumulated records but not the frames (the GUI shows the newest one only).
  RunResult& r = u->so_far;
  r.input = so_far.input;
  r.status = so_far.status;
  r.stats = so_far.stats;
  r.stages = so_far.stages;
  r.probes = so_far.probes;
  r.histories = so_far.histories;
  r.lines = so_far.lines;
  r.reactions = so_far.reactions;
  r.energies = so_far.energies;
  r.convergence = so_far.convergence;
  emit update(std::move(u));
  const long n = ++frames_sent;
  const long at = pause_at.load();
  if (at > 0 && n >= at) {
    pause_at = 0;
    setPaused(true);
    emit pausedItself();
  }
  waitWhilePaused();
}

void RunWorker::run(const Case& c) {
#ifdef __linux__
  // The solver yields to the GUI thread when both want the CPU (nice +5 for this thread only;
  // Qt's thread priorities do not change the scheduling of normal Linux threads).
  setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), 5);
#endif
  try {
    auto result = std::make_shared<RunResult>(run_case(c, this, &stop_flag));
    emit done(std::move(result), {});
  } catch (const std::exception& e) {
    emit done(nullptr, QString::fromStdString(e.what()));
  }
}

}  // namespace shellsph::desktop
