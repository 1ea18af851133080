// Every writing command takes its part's lock before it writes: while this test holds the lock
// of a part (core/writer_lock.h), the tool writing that part exits 2 naming the folder and this
// process as the holder, and the folder is exactly as it was; a tool writing another shard of
// the same folder runs beside it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/writer_lock.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ft::testing::RunBuiltTool;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

const char kTiny[] =
    " --split eval-id --scenes 2 --futures 2 --frames first --resolution 64"
    " --grid 8 --seed 3 --threads 1";

// What a refused tool says: the folder, that another process writes it, and this process.
::testing::Matcher<std::string> RefusedFor(const fs::path& dir) {
  return AllOf(HasSubstr("'" + dir.string() + "' is being written by another process"),
               HasSubstr("pid " + std::to_string(::getpid()) + " on host"));
}

TEST(OneWriterTest, GenerateDatasetAndMergeRefuseAHeldRootWritingNothing) {
  ft::test_support::TempDir tmp("one_writer_generate");
  const fs::path root = tmp.path() / "d";
  {
    const ft::WriterLock held(root);
    const auto before = ft::test_support::ReadTree(root);
    const auto r = RunBuiltTool("generate-dataset", "--out " + root.string() + kTiny);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_THAT(r.output, RefusedFor(root));
    const auto m = RunBuiltTool("generate-dataset", "merge " + root.string());
    EXPECT_EQ(m.code, 2) << m.output;
    EXPECT_THAT(m.output, RefusedFor(root));
    EXPECT_EQ(ft::test_support::ReadTree(root), before);
    EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1);
  }
  // shards: the one held is refused, the other runs beside it; merge waits for both
  {
    const ft::WriterLock held(root, {0, 2});
    const auto zero =
        RunBuiltTool("generate-dataset", "--out " + root.string() + kTiny + " --shard 0/2");
    EXPECT_EQ(zero.code, 2) << zero.output;
    EXPECT_THAT(zero.output, AllOf(RefusedFor(root), HasSubstr("shard 0/2")));
    const auto one =
        RunBuiltTool("generate-dataset", "--out " + root.string() + kTiny + " --shard 1/2");
    EXPECT_EQ(one.code, 0) << one.output;
    const auto merge = RunBuiltTool("generate-dataset", "merge " + root.string());
    EXPECT_EQ(merge.code, 2) << merge.output;
    EXPECT_THAT(merge.output, RefusedFor(root));
    EXPECT_FALSE(fs::exists(root / "eval-id" / "00000"));
    EXPECT_TRUE(fs::exists(root / "eval-id" / "00001"));
  }
  // once the holder has gone, the same commands finish the dataset
  EXPECT_EQ(
      RunBuiltTool("generate-dataset", "--out " + root.string() + kTiny + " --shard 0/2").code, 0);
  const auto merged = RunBuiltTool("generate-dataset", "merge " + root.string());
  EXPECT_EQ(merged.code, 0) << merged.output;
  EXPECT_EQ(RunBuiltTool("generate-dataset", "verify " + root.string()).code, 0);
  EXPECT_FALSE(fs::exists(ft::WholeFolderLockPath(root)));  // no lock file left behind
}

TEST(OneWriterTest, RunBenchmarkHoldsItsOutOrItsShardOfIt) {
  ft::test_support::TempDir tmp("one_writer_benchmark");
  const fs::path data = tmp.path() / "d", out = tmp.path() / "lb";
  ASSERT_EQ(RunBuiltTool("generate-dataset", "--out " + data.string() + kTiny).code, 0);
  const std::string run = "--data " + data.string() + " --methods static --samples 4 --out " +
                          out.string() + " --threads 1";
  {
    const ft::WriterLock held(out);
    const auto r = RunBuiltTool("run-benchmark", run);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_THAT(r.output, RefusedFor(out));
  }
  EXPECT_FALSE(fs::exists(out));  // the refused run wrote nothing into it
  {
    const ft::WriterLock held(out, {0, 2});
    const auto zero = RunBuiltTool("run-benchmark", run + " --shard 0/2");
    EXPECT_EQ(zero.code, 2) << zero.output;
    EXPECT_THAT(zero.output, RefusedFor(out));
    const auto one = RunBuiltTool("run-benchmark", run + " --shard 1/2");
    EXPECT_EQ(one.code, 0) << one.output;
    EXPECT_THAT(one.output, HasSubstr("shard 1/2: 1 predictions computed"));
  }
}

#if FT_TEST_TRAIN_FORECASTER
// train-forecaster locks the state folder of each stage it trains, so runs of other stages share
// an --out (scripts/train.sh's two chains) while a second run of a held stage is refused.
TEST(OneWriterTest, TrainForecasterRefusesAHeldStage) {
  ft::test_support::TempDir tmp("one_writer_train");
  const fs::path out = tmp.path() / "model";
  const ft::WriterLock held(out / "state" / "vae");
  const std::string args = "--data " + (tmp.path() / "none").string() + " --out " + out.string();
  const auto refused = RunBuiltTool("train-forecaster", args + " --stages vae,forecaster");
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_THAT(refused.output, RefusedFor(out / "state" / "vae"));
  // another stage gets as far as the (missing) data
  const auto beside = RunBuiltTool("train-forecaster", args + " --stages regression");
  EXPECT_EQ(beside.code, 2) << beside.output;
  EXPECT_THAT(beside.output, Not(HasSubstr("being written")));
  EXPECT_THAT(beside.output, HasSubstr((tmp.path() / "none").string()));
}
#endif

}  // namespace
