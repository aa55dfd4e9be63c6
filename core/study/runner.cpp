#include "core/study/runner.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "core/io/case_json.hpp"
#include "core/study/child.hpp"

namespace shellsph::study {

namespace {

// Creates `dir` and its missing parents (like mkdir -p).
void make_directory(const std::string& dir) {
  for (std::size_t slash = dir.find('/', 1); slash != std::string::npos; slash = dir.find('/', slash + 1))
    ::mkdir(dir.substr(0, slash).c_str(), 0755);  // errors show up at the last level
  if (::mkdir(dir.c_str(), 0755) == 0 || errno == EEXIST) {
    struct stat st {};
    if (::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return;
  }
  throw std::runtime_error("cannot create the output directory " + dir + ": " + std::strerror(errno));
}

std::string run_stem(const std::string& dir, std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/runs/run_%03zu", index + 1);
  return dir + buf;
}

// Status and message of a run that gave no JSON report, from how the child ended.
void describe_without_report(const ChildOutcome& o, const std::string& log, StudyRow& row) {
  if (o.stopped) {
    row.status = "stopped";
    row.message = "stopped by the user after " + number_text(o.elapsed_s, "%.1f") + " s";
  } else if (o.timed_out) {
    row.status = "timeout";
    row.message = "killed after " + number_text(o.elapsed_s, "%.0f") + " s (study --timeout)";
  } else if (!o.started || !o.error.empty()) {
    row.status = "error";
    row.message = o.error;
  } else if (o.signal != 0) {
    row.status = "crashed";
    row.message = std::string("terminated by signal ") + std::to_string(o.signal) + " (" + strsignal(o.signal) + ")";
  } else {
    row.status = "error";
    row.message = "exit status " + std::to_string(o.exit_code) + ": " + last_line(log);
  }
}

StudyRow run_one(const StudyPlan& plan, const RunnerSettings& rs, const Combination& c, std::size_t index) {
  StudyRow row;
  for (std::size_t k = 0; k < c.index.size(); ++k) row.values.push_back(plan.variations[k].values[c.index[k]]);
  ChildSpec spec;
  spec.executable = rs.executable;
  spec.args = {"run", plan.case_path};
  for (const std::string& s : plan.sets) spec.args.insert(spec.args.end(), {"--set", s});
  for (const std::string& a : c.assignments) spec.args.insert(spec.args.end(), {"--set", a});
  spec.args.push_back("--json");
  const std::string stem = run_stem(rs.output_dir, index);
  spec.stdout_path = stem + ".out", spec.stderr_path = stem + ".log";
  spec.timeout_s = rs.timeout_s;
  spec.stop = rs.stop;
  const ChildOutcome o = run_child(spec);
  row.process_s = o.elapsed_s;
  row.peak_memory_mb = o.max_rss_mb;
  const std::string report = o.timed_out || o.stopped ? "" : last_json_line(spec.stdout_path);
  if (report.empty()) {
    describe_without_report(o, spec.stderr_path, row);
    return row;
  }
  try {
    read_run_report(report, row);
  } catch (const std::exception& e) {
    row.status = "error";
    row.message = std::string("unreadable run report: ") + e.what();
  }
  return row;
}

}  // namespace

Study run_study(const StudyPlan& plan, const RunnerSettings& rs, StudyObserver* observer) {
  check_plan(plan);
  Study s;
  s.case_name = read_case(plan.case_path, plan.sets).name;
  s.command = rs.command;
  s.variations = plan.variations;
  make_directory(rs.output_dir);
  make_directory(rs.output_dir + "/runs");
  const std::vector<Combination> all = combinations(plan.variations);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (rs.stop && rs.stop->load()) break;
    if (observer) observer->on_start(i, all.size(), all[i]);
    s.rows.push_back(run_one(plan, rs, all[i], i));
    if (observer) observer->on_done(i, all.size(), s.rows.back());
  }
  return s;
}

void write_study_tables(const Study& s, const std::string& dir) {
  write_text_atomically(dir + "/study.csv", study_csv(s));
  write_text_atomically(dir + "/study.md", study_markdown(s));
}

}  // namespace shellsph::study
