#include "ui/desktop/live_budget.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <thread>

#ifdef __linux__
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <unistd.h>
#endif

namespace shellsph::desktop {

namespace {

double clock_seconds(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

#ifdef __linux__
// utime + stime of one thread [s] and its name, from /proc/self/task/TID/stat.
bool thread_times(const char* tid, double& seconds, std::string& name) {
  char path[96];
  std::snprintf(path, sizeof path, "/proc/self/task/%s/stat", tid);
  FILE* f = std::fopen(path, "r");
  if (!f) return false;
  char buf[1024];
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  buf[n] = 0;
  // pid (comm) state ppid ... : comm may hold spaces, so parse after the last ')'.
  char* open = std::strchr(buf, '(');
  char* close = std::strrchr(buf, ')');
  if (!open || !close || close < open) return false;
  name.assign(open + 1, close);
  unsigned long utime = 0, stime = 0;
  // Fields after ')': state(3) ppid pgrp session tty tpgid flags minflt cminflt majflt cmajflt
  // utime(14) stime(15).
  if (std::sscanf(close + 1, " %*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &utime,
                  &stime) != 2)
    return false;
  seconds = double(utime + stime) / double(sysconf(_SC_CLK_TCK));
  return true;
}
#endif

}  // namespace

CpuSplit sample_cpu_split() {
  CpuSplit s;
  const double me = clock_seconds(CLOCK_THREAD_CPUTIME_ID);
  double rasteriser = 0;
#ifdef __linux__
  if (DIR* d = opendir("/proc/self/task")) {
    while (dirent* e = readdir(d)) {
      if (e->d_name[0] == '.') continue;
      double t = 0;
      std::string name;
      if (thread_times(e->d_name, t, name) && name.rfind("llvmpipe", 0) == 0) rasteriser += t;
    }
    closedir(d);
  }
#endif
  s.display = me + rasteriser;
  // The process's CPU includes threads that have ended (e.g. a finished OpenMP team).
  s.solver = std::max(0.0, clock_seconds(CLOCK_PROCESS_CPUTIME_ID) - s.display);
  return s;
}

void LiveBudget::start(const CpuSplit& cpu, double wall) {
  start_ = cpu;
  last_shown_ = wall - 1e9;
  last_status_ = wall - 1e9;
  not_before_ = wall - 1e9;
  // The first check measures the repaint of the run's start (controls disabled, status set).
  last_ = Last::Start;
  display_at_last_ = cpu.display;
  frames_ = 0;
  measuring_first_ = false;
}

void LiveBudget::measure(const CpuSplit& cpu) {
  const double cost = std::max(0.0, cpu.display - display_at_last_);
  switch (last_) {
    case Last::None:
      return;
    case Last::Start:  // stands for both until they are measured
      if (frame_cost_ < 0) frame_cost_ = cost;
      if (status_cost_ < 0) status_cost_ = cost;
      break;
    case Last::Frame:
      frame_cost_ = cost;  // the first frame's stands for the next until that is measured
      if (measuring_first_) first_frame_cost_ = cost;
      measuring_first_ = false;
      break;
    case Last::Status:
      status_cost_ = cost;
      break;
  }
  last_ = Last::None;
}

bool LiveBudget::fits(const CpuSplit& cpu, double cost, double wall) {
  const CpuSplit u = used(cpu);
  const double need = u.display + std::max(0.0, cost);
  if (need <= fraction_ * u.solver) return true;
  // The solver earns the missing CPU at most on every core at once.
  const double missing = need / fraction_ - u.solver;
  const double cores = std::max(1u, std::thread::hardware_concurrency());
  not_before_ = std::max(not_before_, wall + missing / cores);
  return false;
}

bool LiveBudget::due(double wall) const {
  if (mode_ != LiveMode::Unlimited && wall - last_status_ >= 5.0) return true;  // see allowStatus
  if (wall < not_before_) return false;
  const double status_interval = mode_ == LiveMode::Unlimited ? 0.1 : 1.0;
  return wall - last_shown_ >= minInterval() || wall - last_status_ >= status_interval;
}

bool LiveBudget::allowStatus(const CpuSplit& cpu, double wall) {
  const double since = wall - last_status_;
  if (mode_ == LiveMode::Unlimited) return since >= 0.1;
  if (since < 1.0) return false;
  if (since >= 5.0) return true;  // the status line never stands still for longer
  // Frames carry the status too: a status update alone leaves room for the next frame.
  const double frame = mode_ == LiveMode::Off ? 0.0 : std::max(0.0, frame_cost_);
  return fits(cpu, std::max(0.0, status_cost_) + frame, wall);
}

void LiveBudget::statusShown(double wall, const CpuSplit& cpu) {
  last_status_ = wall;
  if (last_ != Last::Frame) {  // with a frame, the frame's repaint shows it
    last_ = Last::Status;
    display_at_last_ = cpu.display;
  }
}

void LiveBudget::shown(double wall, const CpuSplit& cpu) {
  last_shown_ = wall;
  measuring_first_ = frames_++ == 0;
  last_ = Last::Frame;
  display_at_last_ = cpu.display;
}

CpuSplit LiveBudget::used(const CpuSplit& cpu) const {
  return {cpu.display - start_.display, cpu.solver - start_.solver};
}

double LiveBudget::minInterval() const {
  switch (mode_) {
    case LiveMode::Automatic:
    case LiveMode::Unlimited:
      return 0.1;
    case LiveMode::EverySecond:
      return 1.0;
    case LiveMode::EveryFiveSeconds:
      return 5.0;
    case LiveMode::Off:
      break;
  }
  return std::numeric_limits<double>::infinity();
}

double LiveBudget::nextFrameCost() const {
  if (frames_ > 0) return frame_cost_;
  if (first_frame_cost_ >= 0) return first_frame_cost_;
  return std::max(frame_cost_, first_frame_prior_);
}

bool LiveBudget::allow(const CpuSplit& cpu, double wall, double remaining) {
  if (mode_ == LiveMode::Off) return false;
  if (wall - last_shown_ < minInterval()) return false;
  if (mode_ == LiveMode::Unlimited) return true;
  // The result is drawn when the run ends: a frame shown just before would be replaced at once.
  if (remaining >= 0 && remaining < kUsefulSeconds) return false;
  // Every mode but Unlimited keeps to the budget: a fixed rate is a ceiling, not a promise.
  return fits(cpu, nextFrameCost(), wall);
}

const char* to_string(LiveMode m) {
  switch (m) {
    case LiveMode::Automatic:
      return "automatic";
    case LiveMode::EverySecond:
      return "every_second";
    case LiveMode::EveryFiveSeconds:
      return "every_5_seconds";
    case LiveMode::Unlimited:
      return "unlimited";
    case LiveMode::Off:
      break;
  }
  return "off";
}

}  // namespace shellsph::desktop
