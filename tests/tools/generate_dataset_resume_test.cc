// generate-dataset killed with SIGKILL at many moments of a run (physics, rendering, PNG
// writes, records, the manifest), then run again: the result is byte-identical to an
// uninterrupted run, and a rerun of a finished command generates nothing.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;

std::vector<std::string> Args(const fs::path& out) {
  return {"--out", out.string(), "--split", "eval-id", "--scenes", "6",         "--futures",
          "3",     "--frames",   "all",     "--seed",  "21",       "--threads", "2"};
}

std::string Joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

// Starts generate-dataset, kills it with SIGKILL after `delay` (if still running); returns
// whether it was killed.
bool RunAndKill(const std::vector<std::string>& args, std::chrono::milliseconds delay) {
  const std::string tool = std::string(FT_BIN_DIR) + "/generate-dataset";
  std::vector<char*> argv{const_cast<char*>(tool.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, tool.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return false;
  std::this_thread::sleep_for(delay);
  const bool killed = ::kill(pid, SIGKILL) == 0;
  int status = 0;
  ::waitpid(pid, &status, 0);
  return killed && WIFSIGNALED(status);
}

double Seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

TEST(GenerateDatasetResumeTest, KilledRunsResumeByteIdentical) {
  ft::test_support::TempDir dir("resume");
  const fs::path reference = dir.path() / "reference";
  auto t0 = Clock::now();
  const ft::testing::ToolResult ref =
      ft::testing::RunBuiltTool("generate-dataset", Joined(Args(reference)));
  const double full = Seconds(t0);
  ASSERT_EQ(ref.code, 0) << ref.output;
  const auto expected = ft::test_support::ReadTree(reference);

  // a finished command run again keeps every scene
  const ft::testing::ToolResult again =
      ft::testing::RunBuiltTool("generate-dataset", Joined(Args(reference)));
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("all 6 scene(s) of split 'eval-id'"));
  EXPECT_THAT(again.output, HasSubstr("nothing generated"));
  EXPECT_EQ(ft::test_support::ReadTree(reference), expected);

  // 20 kill moments spread over the run, from the first scene to the manifest write
  const int kMoments = 20;
  int killed = 0;
  for (int m = 0; m < kMoments; ++m) {
    const fs::path out = dir.path() / ("killed_" + std::to_string(m));
    const auto delay =
        std::chrono::milliseconds(static_cast<int>(1000.0 * full * (m + 0.5) / kMoments));
    killed += RunAndKill(Args(out), delay) ? 1 : 0;
    t0 = Clock::now();
    const ft::testing::ToolResult rerun =
        ft::testing::RunBuiltTool("generate-dataset", Joined(Args(out)));
    const double rerun_seconds = Seconds(t0);
    ASSERT_EQ(rerun.code, 0) << rerun.output;
    EXPECT_TRUE(ft::test_support::ReadTree(out) == expected)
        << "killed after " << delay.count() << " ms";
    std::printf("kill at %5lld ms (%4.0f%% of %.2f s): rerun took %.2f s (%.0f%%)\n",
                static_cast<long long>(delay.count()), 100.0 * (m + 0.5) / kMoments, full,
                rerun_seconds, 100.0 * rerun_seconds / full);
    fs::remove_all(out);
  }
  // most moments fall inside the run (the last ones may find it finished)
  EXPECT_GE(killed, kMoments / 2);
}

}  // namespace
