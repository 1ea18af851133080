// run-benchmark --shard i/N, as a cluster job array runs it: each shard makes its share of the
// predictions into one shared --out and writes no leaderboard; a final run without --shard
// computes nothing new and writes the same leaderboard as an unsharded run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ft::testing::RunBuiltTool;
using ::testing::HasSubstr;

TEST(RunBenchmarkShardTest, ShardsThenAFinalRunEqualAnUnshardedRun) {
  ft::test_support::TempDir dir("bench_shard");
  const std::string d = (dir.path() / "d").string();
  ASSERT_EQ(RunBuiltTool("generate-dataset", "--out " + d +
                                                 " --split eval-id --scenes 3 --futures 3 --seed 5"
                                                 " --frames first")
                .code,
            0);
  ASSERT_EQ(
      RunBuiltTool("generate-dataset", "--out " + d + " --split train --scenes 6 --seed 5").code,
      0);
  const std::string common = "--data " + d +
                             " --methods static,nearest-neighbour,oracle-resim:bullet"
                             " --samples 6 --splits eval-id --threads 2 --out ";
  const fs::path one = dir.path() / "one", sharded = dir.path() / "sharded";
  ASSERT_EQ(RunBuiltTool("run-benchmark", common + one.string()).code, 0);

  int computed = 0;
  for (int i = 0; i < 4; ++i) {
    const auto r = RunBuiltTool("run-benchmark",
                                common + sharded.string() + " --shard " + std::to_string(i) + "/4");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("run without --shard to write the leaderboard"));
    EXPECT_FALSE(fs::exists(sharded / "leaderboard.md")) << "shard " << i;
    int n = 0;
    ASSERT_EQ(std::sscanf(r.output.substr(r.output.find(": ") + 2).c_str(), "%d", &n), 1);
    computed += n;
  }
  EXPECT_EQ(computed, 9);  // 3 methods x 3 scenes, each made by exactly one shard

  const auto final_run = RunBuiltTool("run-benchmark", common + sharded.string());
  ASSERT_EQ(final_run.code, 0) << final_run.output;
  EXPECT_THAT(final_run.output, HasSubstr("(0 predictions computed, 9 reused)"));
  EXPECT_EQ(ft::ReadFile(sharded / "leaderboard.csv"), ft::ReadFile(one / "leaderboard.csv"));

  const auto bad = RunBuiltTool("run-benchmark", common + sharded.string() + " --shard 4/4");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("--shard: expected 0 <= i < N"));
}

}  // namespace
