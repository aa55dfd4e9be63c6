#pragma once
// Running a case. The core knows nothing of threads or GUIs: it reports through a RunObserver
// (called on the solver's thread) and polls a stop request between steps.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/model/case.hpp"
#include "core/model/shell_model.hpp"
#include "core/simulation/result.hpp"

namespace shellsph {

struct Progress {
  long step = 0;
  double time = 0.0;      // s, simulated (or pseudo) time
  double fraction = 0.0;  // 0..1 estimate of completion
  double residual = 0.0;  // static: current relative residual
  double steps_per_second = 0.0;
  double eta_s = 0.0;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_log(const std::string& line) { (void)line; }
  // Called once before the first step with the stages the run assembled, in order.
  virtual void on_stages(const std::vector<std::string>& stages) { (void)stages; }
  // Called every few hundred steps (at most ~20 times per second of wall time).
  virtual void on_progress(const Progress& p) { (void)p; }
  // Called for each saved frame, with the result accumulated so far (probe histories etc.).
  // Both are copies owned by the caller of the callback for its duration only.
  virtual void on_frame(const Frame& frame, const RunResult& so_far) {
    (void)frame;
    (void)so_far;
  }
};

// What a preview draws: the discretised model only (particles, stress points, edges,
// triangles; no MLS tables, no kernel). Throws InputError for a case it cannot discretise.
// A run carries the model it used (RunResult::model): build it once.
ShellModel build_preview(const Case& c);

// Run the case to completion (or until *stop becomes true). Throws InputError for bad input;
// a numerical blow-up does not throw: it ends the run with status Failed, a message naming the
// step, the quantity and the likely cause, and keeps only finite frames.
RunResult run_case(const Case& c, RunObserver* observer = nullptr,
                   const std::atomic<bool>* stop = nullptr);

// The process's resident high-water mark so far (VmHWM), MB; 0 where /proc is missing.
double process_peak_memory_mb();

}  // namespace shellsph
