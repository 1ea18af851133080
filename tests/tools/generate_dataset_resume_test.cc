// generate-dataset killed with SIGKILL at many moments of a run (physics, rendering, PNG
// writes, records, the manifest) and of a shard merge, then run again: the result is
// byte-identical to an uninterrupted run, and a rerun of a finished command generates nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;

std::vector<std::string> Args(const fs::path& out) {
  return {"--out", out.string(), "--split", "eval-id", "--scenes", "6",         "--futures",
          "3",     "--frames",   "all",     "--seed",  "21",       "--threads", "2"};
}

double Seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

TEST(GenerateDatasetResumeTest, KilledRunsResumeByteIdentical) {
  ft::test_support::TempDir dir("resume");
  const fs::path reference = dir.path() / "reference";
  auto t0 = Clock::now();
  const ft::testing::ToolResult ref =
      ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(Args(reference)));
  const double full = Seconds(t0);
  ASSERT_EQ(ref.code, 0) << ref.output;
  const auto expected = ft::test_support::ReadTree(reference);

  // a finished command run again keeps every scene
  const ft::testing::ToolResult again =
      ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(Args(reference)));
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("all 6 scene(s) of split 'eval-id'"));
  EXPECT_THAT(again.output, HasSubstr("nothing generated"));
  EXPECT_EQ(ft::test_support::ReadTree(reference), expected);

  // a run killed between writing a temporary and renaming it leaves the temporary; the rerun
  // removes it (here: a scene's record and the manifest, the scene itself gone)
  fs::remove_all(reference / "eval-id" / "00002");
  ft::WriteFileAtomic(reference / "eval-id" / ".00002.record.json.tmp.999999.0", "{\"half");
  ft::WriteFileAtomic(reference / "dataset.json.tmp.999999.1", "{\"half");
  const ft::testing::ToolResult cleaned =
      ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(Args(reference)));
  EXPECT_EQ(cleaned.code, 0) << cleaned.output;
  EXPECT_EQ(ft::test_support::TreeDifferences(expected, ft::test_support::ReadTree(reference)), "");

  // 20 kill moments spread over the run, from the first scene to the manifest write. The
  // run's length is estimated from the uninterrupted run; a run that ends before its kill
  // moment (the machine got faster) shortens the estimate and the moment is tried again.
  const int kMoments = 20;
  std::chrono::milliseconds run_length(static_cast<int>(1000.0 * full));
  int killed = 0;
  for (int m = 0; m < kMoments; ++m) {
    const fs::path out = dir.path() / ("killed_" + std::to_string(m));
    std::chrono::milliseconds delay{0};
    const bool was_killed = ft::testing::KillAtMoment(
        "generate-dataset", Args(out), m, kMoments, &run_length, [&] { fs::remove_all(out); },
        &delay);
    killed += was_killed ? 1 : 0;
    t0 = Clock::now();
    const ft::testing::ToolResult rerun =
        ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(Args(out)));
    const double rerun_seconds = Seconds(t0);
    ASSERT_EQ(rerun.code, 0) << rerun.output;
    EXPECT_EQ(ft::test_support::TreeDifferences(expected, ft::test_support::ReadTree(out)), "")
        << "killed after " << delay.count() << " ms";
    std::printf("kill at %5lld ms (%4.0f%% of %.2f s): rerun took %.2f s\n",
                static_cast<long long>(delay.count()), 100.0 * (2 * m + 1) / (2 * kMoments),
                run_length.count() / 1000.0, rerun_seconds);
    fs::remove_all(out);
  }
  // every moment but possibly the last few falls inside a run
  EXPECT_GE(killed, kMoments - 2);

  // the same dataset as 3 shards, merged: killed merges rerun to the unsharded bytes
  const fs::path shards = dir.path() / "shards";
  for (int i = 0; i < 3; ++i) {
    std::vector<std::string> args = Args(shards);
    args.insert(args.end(), {"--shard", std::to_string(i) + "/3"});
    ASSERT_EQ(ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(args)).code, 0);
  }
  const auto merge_args = [](const fs::path& root) {
    return std::vector<std::string>{"merge", root.string()};
  };
  const fs::path merged = dir.path() / "merged";
  fs::copy(shards, merged, fs::copy_options::recursive);
  t0 = Clock::now();
  ASSERT_EQ(
      ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(merge_args(merged))).code,
      0);
  const double merge_seconds = Seconds(t0);
  EXPECT_EQ(ft::test_support::TreeDifferences(expected, ft::test_support::ReadTree(merged)), "");
  // a merge with nothing left to do: the program's start-up, before the merge's own work
  t0 = Clock::now();
  const ft::testing::ToolResult noop =
      ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(merge_args(merged)));
  const double startup_seconds = Seconds(t0);
  EXPECT_EQ(noop.code, 0) << noop.output;
  EXPECT_THAT(noop.output, HasSubstr("nothing to merge"));
  EXPECT_EQ(ft::test_support::TreeDifferences(expected, ft::test_support::ReadTree(merged)), "");

  const int kMergeMoments = 8;
  int merges_killed = 0;
  for (int m = 0; m < kMergeMoments; ++m) {
    const fs::path out = dir.path() / ("merge_killed_" + std::to_string(m));
    fs::copy(shards, out, fs::copy_options::recursive);
    const double at = startup_seconds * 0.8 +
                      (merge_seconds - startup_seconds * 0.8) * (2 * m + 1) / (2 * kMergeMoments);
    std::chrono::milliseconds ended_after{0};
    merges_killed += ft::testing::RunKilledAfter(
                         "generate-dataset", merge_args(out),
                         std::chrono::milliseconds(static_cast<int>(1000.0 * at)), &ended_after)
                         ? 1
                         : 0;
    const ft::testing::ToolResult rerun =
        ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(merge_args(out)));
    ASSERT_EQ(rerun.code, 0) << rerun.output;
    EXPECT_EQ(ft::test_support::TreeDifferences(expected, ft::test_support::ReadTree(out)), "")
        << "merge killed after " << at << " s";
    fs::remove_all(out);
  }
  std::printf("merge: %.3f s (start-up %.3f s); %d of %d killed merges resumed identically\n",
              merge_seconds, startup_seconds, merges_killed, kMergeMoments);
}

}  // namespace
