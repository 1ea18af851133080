// run-benchmark killed with SIGKILL at several moments while it makes predictions, then run
// again: the rerun reuses every prediction the killed run had finished, computes only the
// rest, and writes the same leaderboard as an uninterrupted run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using ft::testing::RunBuiltTool;
using ::testing::HasSubstr;

std::vector<std::string> BenchArgs(const fs::path& data, const fs::path& out) {
  return {"--data",    data.string(), "--methods", "static,oracle-resim:bullet,oracle-resim:ode",
          "--samples", "16",          "--splits",  "eval-id",
          "--threads", "1",           "--out",     out.string()};
}

// "(C predictions computed, R reused)" of a scoring run
std::pair<int, int> ComputedReused(const std::string& output) {
  const std::size_t at = output.find(" predictions computed, ");
  if (at == std::string::npos) return {-1, -1};
  const std::size_t open = output.rfind('(', at);
  int computed = -1, reused = -1;
  std::sscanf(output.c_str() + open, "(%d predictions computed, %d reused)", &computed, &reused);
  return {computed, reused};
}

TEST(RunBenchmarkResumeTest, KilledRunsReuseFinishedPredictions) {
  ft::test_support::TempDir dir("bench_resume");
  const fs::path data = dir.path() / "d";
  ASSERT_EQ(RunBuiltTool("generate-dataset", "--out " + data.string() +
                                                 " --split eval-id --scenes 4 --futures 16"
                                                 " --seed 9 --frames first")
                .code,
            0);
  const fs::path reference = dir.path() / "reference";
  const auto t0 = Clock::now();
  const auto ref = RunBuiltTool("run-benchmark", ft::testing::JoinArgs(BenchArgs(data, reference)));
  const auto full = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0);
  ASSERT_EQ(ref.code, 0) << ref.output;
  const auto [total, none] = ComputedReused(ref.output);
  ASSERT_EQ(total, 12) << ref.output;  // 3 methods x 4 scenes
  EXPECT_EQ(none, 0);
  const std::string expected = ft::ReadFile(reference / "leaderboard.csv");

  const int kMoments = 6;
  std::chrono::milliseconds run_length = full;
  int killed = 0, reused_somewhere = 0;
  for (int m = 0; m < kMoments; ++m) {
    const fs::path out = dir.path() / ("killed_" + std::to_string(m));
    std::chrono::milliseconds delay{0};
    const bool was_killed = ft::testing::KillAtMoment(
        "run-benchmark", BenchArgs(data, out), m, kMoments, &run_length,
        [&] { fs::remove_all(out); }, &delay);
    killed += was_killed ? 1 : 0;
    const auto rerun = RunBuiltTool("run-benchmark", ft::testing::JoinArgs(BenchArgs(data, out)));
    ASSERT_EQ(rerun.code, 0) << rerun.output;
    const auto [computed, reused] = ComputedReused(rerun.output);
    EXPECT_EQ(computed + reused, total) << rerun.output;
    reused_somewhere += reused > 0 ? 1 : 0;
    EXPECT_EQ(ft::ReadFile(out / "leaderboard.csv"), expected) << "moment " << m;
    // a finished run, run again, computes nothing
    const auto again = RunBuiltTool("run-benchmark", ft::testing::JoinArgs(BenchArgs(data, out)));
    EXPECT_THAT(again.output, HasSubstr("(0 predictions computed, 12 reused)"));
    std::printf("moment %d: rerun computed %d, reused %d\n", m, computed, reused);
    fs::remove_all(out);
  }
  EXPECT_GE(killed, kMoments - 1);
  EXPECT_GE(reused_somewhere, 1);  // the late kills left finished predictions behind
}

}  // namespace
