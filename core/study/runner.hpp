#pragma once
// Running a study: each combination of the plan is run by a child process
// (`EXE run CASE --set ... --json`), one at a time, so that wall time and peak memory are those
// of that run alone. The child's output is kept in DIR/runs/run_NNN.{out,log}.
#include <atomic>
#include <string>

#include "core/study/plan.hpp"
#include "core/study/table.hpp"

namespace shellsph::study {

struct RunnerSettings {
  std::string executable;   // the shellsph executable (self_executable() for the CLI)
  std::string output_dir;   // DIR: created if missing; runs/ inside it holds the child output
  double timeout_s = 0;     // > 0: a run longer than this is killed and reported as "timeout"
  std::string command;      // the command line, recorded in study.md
  // Non-null: a stop request (e.g. from a GUI). When *stop becomes true the running child is
  // killed, its row gets status "stopped", and no further combination is started.
  const std::atomic<bool>* stop = nullptr;
};

// Called on the caller's thread before and after each run.
class StudyObserver {
 public:
  virtual ~StudyObserver() = default;
  virtual void on_start(std::size_t index, std::size_t count, const Combination& c) {
    (void)index, (void)count, (void)c;
  }
  virtual void on_done(std::size_t index, std::size_t count, const StudyRow& row) {
    (void)index, (void)count, (void)row;
  }
};

// Checks the plan (check_plan: throws InputError before anything runs), then runs every
// combination. A run that fails, times out or crashes becomes a row with that status and a
// message; it does not stop the study. A stop request (RunnerSettings::stop) ends the study
// early: the returned Study holds the rows run so far. Throws std::runtime_error if DIR cannot be
// created.
Study run_study(const StudyPlan& plan, const RunnerSettings& settings, StudyObserver* observer = nullptr);

// Writes DIR/study.csv and DIR/study.md (each through a temporary file and a rename).
void write_study_tables(const Study& s, const std::string& dir);

}  // namespace shellsph::study
