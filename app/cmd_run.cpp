// `shellsph run CASE_OR_PROJECT [-o PROJECT.h5] [--set PATH=VALUE]... [--json] [--snapshot
// FILE.png]` Reads the case (or the case stored in a project), applies the overrides with the
// case-file validation, prints the solver's stage list, runs with progress on stderr, prints the
// summary and the reference comparison, saves the project and the snapshot when asked. With --json
// the last line of stdout is one JSON object (core/io/run_report.hpp).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

#include "app/commands.hpp"
#include "app/snapshot_hook.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/case_json.hpp"
#include "core/io/project.hpp"
#include "core/io/run_report.hpp"
#include "core/model/errors.hpp"
#include "core/simulation/progress_estimate.hpp"
#include "core/simulation/simulation.hpp"

namespace shellsph::app {

namespace {

const char* kUsage =
    "usage: shellsph run CASE_OR_PROJECT [-o PROJECT.h5] [--set PATH=VALUE]... [--json]\n"
    "                    [--snapshot FILE.png]\n"
    "  CASE_OR_PROJECT  a case file (.json) or a project (.h5: its case is run again)\n"
    "  -o PROJECT.h5    save the run as a project (through a temporary file and a rename)\n"
    "  --set PATH=VALUE override a case field by its dotted JSON path, validated like the file\n"
    "                   (e.g. --set geometry.thickness=0.01 --set supports.0.type=free)\n"
    "  --json           end stdout with one line of JSON: case, particles, stress_points, steps,\n"
    "                   wall_s, probes, stages, status, message, reference, stability\n"
    "                   (nonlinear statics: verdict stable|near_singular|unstable|not_checked,\n"
    "                   negative, lowest, unloaded, ratio, message)\n"
    "  --snapshot FILE  write a PNG of the last frame (builds with rendering)\n"
    "Progress goes to stderr (percent and ETA on a terminal, plain lines otherwise).\n"
    "Exit status: 0 done, 1 numerical failure or no convergence, 2 bad input.\n";

struct Options {
  std::string input, project, snapshot;
  std::vector<std::string> overrides;
  bool json = false, project_given = false, snapshot_given = false;  // (-o "" is refused)
};

// Returns -1 to go on, else the exit code (help or a usage error).
int parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* what) -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "shellsph run: %s needs a value\n%s", what, kUsage);
        return nullptr;
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    } else if (a == "-o" || a == "--output") {
      const char* v = value("-o");
      if (!v) return kExitUsage;
      o.project = v, o.project_given = true;
    } else if (a == "--set") {
      const char* v = value("--set");
      if (!v) return kExitUsage;
      o.overrides.push_back(v);
    } else if (a.rfind("--set=", 0) == 0) {
      o.overrides.push_back(a.substr(6));
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--snapshot") {
      const char* v = value("--snapshot");
      if (!v) return kExitUsage;
      o.snapshot = v, o.snapshot_given = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "shellsph run: unknown option '%s'\n%s", a.c_str(), kUsage);
      return kExitUsage;
    } else if (o.input.empty()) {
      o.input = a;
    } else {
      std::fprintf(stderr, "shellsph run: more than one input ('%s' and '%s')\n", o.input.c_str(),
                   a.c_str());
      return kExitUsage;
    }
  }
  if (o.input.empty()) {
    std::fprintf(stderr, "shellsph run: no case given\n%s", kUsage);
    return kExitUsage;
  }
  return -1;
}

Case load_input(const Options& o) {
  if (looks_like_project(o.input)) {
    const Case stored = load_project(o.input).input;
    CaseSource source;  // the project's folder and stored surface (an imported mesh)
    source.folder = stored.geometry.folder;
    source.mesh = stored.geometry.mesh;
    source.mesh_read_as = stored.geometry.mesh_read_as;
    return case_from_json(case_to_json(stored), o.overrides, o.input, source);
  }
  return read_case(o.input, o.overrides);
}

// Progress on stderr: a self-overwriting line on a terminal, else a plain line per 10 %.
class ConsoleObserver : public RunObserver {
 public:
  explicit ConsoleObserver(std::string name)
      : name_(std::move(name)), tty_(::isatty(STDERR_FILENO) == 1) {}
  ~ConsoleObserver() override { finish(); }

  // The stages the run assembled, before its first step.
  void on_stages(const std::vector<std::string>& stages) override {
    started_ = true;
    std::printf("case %s: %zu stages\n", name_.c_str(), stages.size());
    for (std::size_t k = 0; k < stages.size(); ++k)
      std::printf("  %zu. %s\n", k + 1, stages[k].c_str());
    std::fflush(stdout);
  }

  void on_log(const std::string& line) override {
    clear_line();
    std::fprintf(stderr, "log: %s\n", line.c_str());
  }

  void on_progress(const Progress& p) override {
    const int percent = static_cast<int>(100.0 * std::min(std::max(p.fraction, 0.0), 1.0));
    if (tty_) {
      std::fprintf(stderr, "\r[%3d%%] step %ld  t = %.4g s%s  ETA %s   ", percent, p.step, p.time,
                   p.residual > 0 ? ("  residual " + short_number(p.residual)).c_str() : "",
                   eta(p.eta_s).c_str());
      std::fflush(stderr);
      open_line_ = true;
    } else if (percent >= next_percent_) {
      std::fprintf(stderr, "progress %d%% step %ld t %.6g s%s eta %s\n", percent, p.step, p.time,
                   p.residual > 0 ? (" residual " + short_number(p.residual)).c_str() : "",
                   eta(p.eta_s).c_str());
      while (next_percent_ <= percent) next_percent_ += 10;
    }
  }

  // Ends the progress display: the terminal line is closed; a log gets its last line (not when
  // the case was refused before its first step).
  void finish() {
    clear_line();
    if (!tty_ && started_ && !finished_) std::fprintf(stderr, "progress 100%% done\n");
    finished_ = true;
  }

 private:
  static std::string short_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
  }
  static std::string eta(double s) { return s > 1e7 ? "?" : format_duration(s); }
  void clear_line() {
    if (open_line_) std::fputs("\n", stderr);
    open_line_ = false;
  }

  std::string name_;
  bool tty_;
  bool open_line_ = false, finished_ = false, started_ = false;
  int next_percent_ = 0;
};

int exit_code_for(const RunResult& r) {
  switch (r.status) {
    case RunStatus::Completed:
    case RunStatus::Converged:
      if (r.stability.verdict == Stability::Unstable ||
          r.stability.verdict == Stability::NearSingular)
        std::fprintf(stderr, "shellsph run: warning: %s\n", r.stability.message.c_str());
      return kExitOk;
    case RunStatus::Failed:
      std::fprintf(stderr, "shellsph run: the run failed: %s\n", r.message.c_str());
      return kExitFailure;
    case RunStatus::StepLimit:
      std::fprintf(stderr, "shellsph run: no convergence within analysis.max_steps: %s\n",
                   r.message.c_str());
      return kExitFailure;
    case RunStatus::Stopped:
      std::fprintf(stderr, "shellsph run: stopped: %s\n", r.message.c_str());
      return kExitFailure;
  }
  return kExitFailure;
}

int run(const Options& o) {
  // Output paths first: a missing folder, or -o over the case, must not cost the whole run.
  if (o.project_given) check_output_path(o.project, "-o", {o.input});
  if (o.snapshot_given) check_output_path(o.snapshot, "--snapshot", {o.input, o.project});
  const Case c = load_input(o);
  RunResult result;
  {
    ConsoleObserver observer(c.name);
    result = run_case(c, &observer);
    observer.finish();
  }
  for (const std::string& line : run_report_lines(result)) std::printf("%s\n", line.c_str());
  int code = exit_code_for(result);
  if (!o.project.empty() || !o.snapshot.empty()) {
    const ShellModel& model = *result.model;  // the model the run built, not a second one
    if (!o.project.empty()) {
      try {
        save_project(o.project, model, result);
        std::printf("saved %s\n", o.project.c_str());
      } catch (const ProjectError& e) {  // an output problem, not bad input
        std::fprintf(stderr, "shellsph run: cannot save the project: %s\n", e.what());
        code = kExitFailure;
      }
    }
    if (!o.snapshot.empty()) {
      const int snap = snapshot_after_run(o.snapshot, model, result);
      if (code == kExitOk) code = snap;
    }
  }
  // The report's peak memory is the whole process's, the output just written included (the run
  // measured it when the solve ended).
  result.stats.peak_memory_mb = std::max(result.stats.peak_memory_mb, process_peak_memory_mb());
  if (o.json) std::printf("%s\n", run_report_json(result).c_str());
  std::fflush(stdout);
#if !defined(__SANITIZE_ADDRESS__)
  // A headless run ends here: the project is written and closed, the output flushed, so the
  // process leaves without freeing the run's memory piece by piece and running the libraries'
  // exit handlers (the kernel takes it all back at once; the roof at 0.6 m: about 0.3 ms of
  // its 20). Not after a snapshot (the GUI module's libraries are loaded), nor under
  // AddressSanitizer, whose leak check runs at exit.
  if (o.snapshot.empty()) {
    std::fflush(nullptr);
    std::_Exit(code);
  }
#endif
  return code;
}

}  // namespace

int cmd_run(int argc, char** argv) {
  Options o;
  const int parsed = parse(argc, argv, o);
  if (parsed >= 0) return parsed;
  try {
    return run(o);
  } catch (const InputError& e) {
    std::fprintf(stderr, "shellsph run: error: %s\n", e.what());
    return kExitUsage;
  } catch (const ProjectError& e) {
    std::fprintf(stderr, "shellsph run: error: %s\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shellsph run: failed: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace shellsph::app
