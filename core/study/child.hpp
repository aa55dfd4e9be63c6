#pragma once
// Running one program as a child process (POSIX fork/exec), so that each run of a study has its
// own memory high-water mark and timing. Standard output and error go to files.
#include <atomic>
#include <string>
#include <vector>

namespace shellsph::study {

struct ChildSpec {
  std::string executable;          // absolute path of the program
  std::vector<std::string> args;   // argv[1..]; argv[0] is the executable
  std::string stdout_path, stderr_path;  // files created (truncated) for the child's output
  double timeout_s = 0;            // > 0: the child is killed (SIGKILL) after this many seconds
  // Non-null: the child is killed (SIGKILL) as soon as *stop becomes true (polled every 10 ms).
  const std::atomic<bool>* stop = nullptr;
};

struct ChildOutcome {
  bool started = false;      // false: fork or exec failed (see error)
  int exit_code = -1;        // exit status when the child exited normally, else -1
  int signal = 0;            // the signal that ended the child, 0 if it exited
  bool timed_out = false;
  bool stopped = false;      // killed because *ChildSpec::stop became true
  double elapsed_s = 0;      // s, wall time from fork to exit
  double max_rss_mb = 0;     // MB, the child's peak resident memory (getrusage ru_maxrss)
  std::string error;         // why the child could not be started
};

// Starts the child, waits for it (polling every 10 ms so that the timeout and the stop request
// can act) and returns
// how it ended. Never throws.
ChildOutcome run_child(const ChildSpec& spec);

// The running program's own executable (/proc/self/exe), or "" when it cannot be read.
std::string self_executable();

// The last line of a text file that starts with '{' (the --json report), or "".
std::string last_json_line(const std::string& path);

// The last non-empty line of a text file, or "".
std::string last_line(const std::string& path);

}  // namespace shellsph::study
