#include "core/study/child.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <climits>
#include <cstring>
#include <fstream>
#include <thread>

namespace shellsph::study {

namespace {

using Clock = std::chrono::steady_clock;

// In the child between fork and exec: only async-signal-safe calls.
[[noreturn]] void exec_child(const char* exe, char* const* argv, const char* out, const char* err) {
  const int fo = ::open(out, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int fe = ::open(err, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int fi = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (fo < 0 || fe < 0 || fi < 0) ::_exit(126);
  if (::dup2(fi, 0) < 0 || ::dup2(fo, 1) < 0 || ::dup2(fe, 2) < 0) ::_exit(126);
  ::execv(exe, argv);
  ::_exit(127);
}

void finish(ChildOutcome& o, int status, const rusage& ru, Clock::time_point t0) {
  o.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
  o.max_rss_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: kilobytes
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
}

}  // namespace

ChildOutcome run_child(const ChildSpec& spec) {
  ChildOutcome o;
  std::vector<std::string> words{spec.executable};
  words.insert(words.end(), spec.args.begin(), spec.args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const Clock::time_point t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    o.error = std::string("fork failed: ") + std::strerror(errno);
    return o;
  }
  if (pid == 0) exec_child(spec.executable.c_str(), argv.data(), spec.stdout_path.c_str(), spec.stderr_path.c_str());
  o.started = true;
  int status = 0;
  rusage ru{};
  while (true) {
    const pid_t w = ::wait4(pid, &status, WNOHANG, &ru);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) {
      o.error = std::string("waiting for the child failed: ") + std::strerror(errno);
      return o;
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    if (spec.timeout_s > 0 && elapsed > spec.timeout_s && !o.timed_out && !o.stopped) {
      o.timed_out = true;
      ::kill(pid, SIGKILL);
    }
    if (spec.stop && spec.stop->load() && !o.timed_out && !o.stopped) {
      o.stopped = true;
      ::kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  finish(o, status, ru, t0);
  if (o.exit_code == 127) o.error = "could not execute " + spec.executable;
  if (o.exit_code == 126) o.error = "could not open the output files " + spec.stdout_path + ", " + spec.stderr_path;
  return o;
}

std::string self_executable() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  return std::string(buf, static_cast<std::size_t>(n));
}

std::string last_json_line(const std::string& path) {
  std::ifstream f(path);
  std::string line, last;
  while (std::getline(f, line))
    if (!line.empty() && line[0] == '{') last = line;
  return last;
}

std::string last_line(const std::string& path) {
  std::ifstream f(path);
  std::string line, last;
  while (std::getline(f, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

}  // namespace shellsph::study
