#pragma once
// Runs a built tool as a user would, for the command-line tests.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace ft::testing {

struct ToolResult {
  int code;            // exit status, -1 if the tool did not exit normally
  std::string output;  // stdout + stderr
};

// Runs a shell command line and collects its stdout (add 2>&1 for stderr).
inline ToolResult RunShell(const std::string& cmd) {
  std::FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return {-1, "cannot run: " + cmd};
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// Runs `FT_BIN_DIR/<tool> <args>` through the shell and collects its output.
inline ToolResult RunBuiltTool(const std::string& tool, const std::string& args) {
  return RunShell(std::string(FT_BIN_DIR) + "/" + tool + " " + args + " 2>&1");
}

// Starts `FT_BIN_DIR/<tool> <args...>` with stdout and stderr going to `output` (a file,
// truncated; "/dev/null" to discard them). Returns its pid, or -1 when it cannot be started.
inline pid_t SpawnBuiltTool(const std::string& tool, const std::vector<std::string>& args,
                            const std::string& output = "/dev/null") {
  const std::string path = std::string(FT_BIN_DIR) + "/" + tool;
  std::vector<char*> argv{const_cast<char*>(path.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, path.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// Waits for a process SpawnBuiltTool started: its exit status, or 128 + n when signal n ended
// it.
inline int WaitForTool(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Starts `FT_BIN_DIR/<tool> <args...>` (output discarded) and kills it with SIGKILL after
// `delay` unless it ends first. Returns whether it was killed; when it ended by itself,
// `ended_after` is how long it ran.
inline bool RunKilledAfter(const std::string& tool, const std::vector<std::string>& args,
                           std::chrono::milliseconds delay,
                           std::chrono::milliseconds* ended_after) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const pid_t pid = SpawnBuiltTool(tool, args);
  if (pid < 0) return false;
  int status = 0;
  while (Clock::now() - t0 < delay) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      *ended_after = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) return true;
  *ended_after = delay;
  return false;
}

// The arguments joined by spaces, for RunBuiltTool.
inline std::string JoinArgs(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

// Kills a run of `FT_BIN_DIR/<tool> <args...>` at moment `m` of `moments` spread over
// `*run_length`, at (2m + 1) / (2 moments) of it, after `prepare()` (e.g. a fresh output
// folder). A run that ends before its moment (the machine got faster than the estimate)
// shortens `*run_length` to how long it ran, and the moment is tried again, up to 4 times.
// Returns whether a running process was killed; `*delay` is the moment last tried.
inline bool KillAtMoment(const std::string& tool, const std::vector<std::string>& args, int m,
                         int moments, std::chrono::milliseconds* run_length,
                         const std::function<void()>& prepare, std::chrono::milliseconds* delay) {
  for (int attempt = 0; attempt < 4; ++attempt) {
    prepare();
    *delay = std::chrono::milliseconds(run_length->count() * (2 * m + 1) / (2 * moments));
    std::chrono::milliseconds ended_after{0};
    if (RunKilledAfter(tool, args, *delay, &ended_after)) return true;
    *run_length = std::min(*run_length, ended_after);
  }
  return false;
}

}  // namespace ft::testing
