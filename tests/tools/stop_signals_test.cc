// generate-dataset stopped by SIGTERM (a scheduler's preemption, `scancel`) or SIGINT (Ctrl-C)
// while scenes are in flight: it exits with 128 + n, says the run can be resumed, and leaves no
// staging folder, temporary or lock behind; the same command then completes the dataset to the
// bytes of an uninterrupted run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::vector<std::string> Args(const fs::path& out) {
  return {"--out",     out.string(), "--split",      "eval-id", "--scenes", "6",
          "--futures", "3",          "--frames",     "all",     "--seed",   "23",
          "--threads", "2",          "--resolution", "128",     "--grid",   "16"};
}

// Whether `dir` holds a scene being written (a staging folder).
bool SceneInFlight(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().filename().string().find(".staging") != std::string::npos) return true;
  }
  return false;
}

// What a stopped run left that an uninterrupted one never leaves: staging folders,
// temporaries, lock files (a run stopped before its first scene was finished leaves no root).
std::string Leftovers(const fs::path& root) {
  std::string found;
  if (!fs::exists(root)) return found;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    if (name.find(".staging") != std::string::npos || name.find(".tmp.") != std::string::npos ||
        name.rfind(".lock", 0) == 0) {
      found += e.path().string() + "\n";
    }
  }
  return found;
}

void StopsCleanlyAndResumes(int signal, const char* name) {
  ft::test_support::TempDir dir(std::string("stop_") + name);
  const fs::path reference = dir.path() / "reference", root = dir.path() / "stopped";
  const auto ref =
      ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(Args(reference)));
  ASSERT_EQ(ref.code, 0) << ref.output;

  // the signal as soon as a scene is in flight
  const fs::path log = dir.path() / "stopped.log";
  const pid_t pid = ft::testing::SpawnBuiltTool("generate-dataset", Args(root), log.string());
  ASSERT_GT(pid, 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (!SceneInFlight(root / "eval-id") &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ::kill(pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::string output = ft::ReadFile(log);
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 128 + signal) << output;
  EXPECT_THAT(output, HasSubstr(std::string("generate-dataset: stopped by ") + name +
                                ": the files in flight were discarded"));
  EXPECT_THAT(output, HasSubstr("run the same command again to resume"));
  EXPECT_EQ(Leftovers(root), "");
  EXPECT_FALSE(fs::exists(root / "dataset.json"));

  const auto resumed =
      ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(Args(root)));
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(ft::test_support::TreeDifferences(ft::test_support::ReadTree(reference),
                                              ft::test_support::ReadTree(root)),
            "");
}

TEST(StopSignalsTest, SigtermStopsCleanlyWithExitCode143AndTheRunResumes) {
  StopsCleanlyAndResumes(SIGTERM, "SIGTERM");
}

TEST(StopSignalsTest, SigintStopsCleanlyWithExitCode130AndTheRunResumes) {
  StopsCleanlyAndResumes(SIGINT, "SIGINT");
}

}  // namespace
