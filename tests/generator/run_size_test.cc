// The sizes of a run from its flags: the arrays of a scene with 64 futures on a 2048 grid, the
// disk of every kept frame and optional output, a shard's share, and the refusals that name the
// flags at fault.
#include "generator/run_size.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include "core/error.h"
#include "core/malloc_policy.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace ft::generator {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

GenerateConfig Config(int scenes, int futures, int resolution, int grid,
                      dataset::FramesKept frames) {
  GenerateConfig c;
  c.split = "eval-id";
  c.scenes = scenes;
  c.futures = futures;
  c.resolution = resolution;
  c.grid = grid;
  c.frames = frames;
  return c;
}

std::int64_t Part(const std::vector<std::pair<std::string, std::int64_t>>& parts,
                  const std::string& name) {
  for (const auto& [n, bytes] : parts) {
    if (n == name) return bytes;
  }
  return -1;
}

TEST(RunSizeTest, SixtyFourFuturesOnA2048GridNeedTensOfGigabytesPerScene) {
  const GenerateConfig c = Config(1, 64, 2048, 2048, dataset::FramesKept::kNone);
  const RunSize s = EstimateRunSize(c, ResolvePreset(c));
  // float32 [64, 24, 2048, 2048, 2] and uint8 [64, 24, 2048, 2048]
  EXPECT_EQ(Part(s.scene_arrays, "tracks"), 64LL * 24 * 2048 * 2048 * 2 * 4);
  EXPECT_EQ(Part(s.scene_arrays, "visibility"), 64LL * 24 * 2048 * 2048);
  EXPECT_EQ(Part(s.scene_files, "tracks.npy"), 128 + 64LL * 24 * 2048 * 2048 * 2 * 4);
  EXPECT_GT(s.per_worker, 58'000'000'000);
  EXPECT_EQ(s.workers, 1);
  EXPECT_THAT(
      [&] {
        CheckRunFits(c, s, {6'000'000'000, "ulimit -v"});
      },
      ThrowsMessage<InputError>(
          AllOf(HasSubstr("--futures 64 --frames-per-future 24 --grid 2048 --resolution 2048: one "
                          "scene needs 59.2 GB"),
                HasSubstr("tracks 51.5 GB, visibility 6.4 GB"),
                HasSubstr("more than the 6.0 GB allowed by ulimit -v; lower --futures, --grid"))));
  EXPECT_NO_THROW(CheckRunFits(c, s, {100'000'000'000, "this machine's memory"}));
}

TEST(RunSizeTest, TooManyWorkersAreRefusedNamingThreads) {
  GenerateConfig c = Config(8, 16, 512, 512, dataset::FramesKept::kFirst);
  c.threads = 8;
  const RunSize s = EstimateRunSize(c, ResolvePreset(c));
  EXPECT_EQ(s.workers, 8);
  const std::int64_t two = 200'000'000 + 2 * s.per_worker + 1;
  EXPECT_THAT(
      [&] {
        CheckRunFits(c, s, {two, "--max-memory"});
      },
      ThrowsMessage<InputError>(AllOf(HasSubstr("--threads 8: 8 workers need"),
                                      HasSubstr("allowed by --max-memory"),
                                      HasSubstr("use --threads 2 or fewer"))));
  c.threads = 2;
  EXPECT_NO_THROW(CheckRunFits(c, EstimateRunSize(c, ResolvePreset(c)), {two, "--max-memory"}));
}

TEST(RunSizeTest, DiskCountsKeptFramesOptionalOutputsAndTheShardsScenes) {
  GenerateConfig c = Config(10, 4, 256, 32, dataset::FramesKept::kFirst);
  const RunSize first = EstimateRunSize(c, ResolvePreset(c));
  EXPECT_EQ(first.scenes, 10);
  c.frames = dataset::FramesKept::kAll;
  c.outputs = ParseOutputs("all");
  const RunSize all = EstimateRunSize(c, ResolvePreset(c));
  EXPECT_EQ(Part(all.scene_files, "frame PNGs"), 4LL * 24 * 256 * 256 * 3);
  EXPECT_EQ(Part(all.scene_files, "depth.npy"), 4 * (128 + 24LL * 256 * 256 * 4));
  EXPECT_EQ(Part(all.scene_files, "flow .npy"), 4 * 2 * (128 + 24LL * 256 * 256 * 8));
  EXPECT_GT(all.disk, first.disk + 10 * 4LL * 24 * 256 * 256 * 4);
  EXPECT_GT(all.rendering, first.rendering);
  c.shard_index = 1;
  c.shard_count = 3;  // scenes 1, 4, 7
  EXPECT_EQ(EstimateRunSize(c, ResolvePreset(c)).scenes, 3);
  EXPECT_EQ(DiskWarning(all, all.disk, "d"), "");
  EXPECT_EQ(DiskWarning(all, -1, "d"), "");
  EXPECT_THAT(DiskWarning(all, all.disk - 1, "d"), HasSubstr("and the file system of 'd' has"));
  EXPECT_THAT(DescribeRunSize(all), AllOf(HasSubstr("memory per worker: "),
                                          HasSubstr("disk: at most "), HasSubstr("10 scene(s)")));
}

// The estimate bounds what a real run takes: the peak resident memory of generate-dataset on a
// 256 x 256 grid (tracks 100 MB of one scene's arrays), read from the kernel's account.
TEST(RunSizeTest, TheEstimateBoundsARealRunsPeakMemoryAndDisk) {
  if (!MallocIsGlibcs()) {
    // a sanitizer's shadow memory and quarantine are not the program's, and its run is slow
    GTEST_SKIP() << "measures the program's own memory: not under a sanitizer";
  }
  test_support::TempDir dir("run_size_peak");
  GenerateConfig c = Config(1, 8, 256, 256, dataset::FramesKept::kFirst);
  c.out = dir.path() / "d";
  const RunSize s = EstimateRunSize(c, ResolvePreset(c));
  const pid_t pid = testing::SpawnBuiltTool(
      "generate-dataset",
      {"--out", c.out.string(), "--split", "eval-id", "--scenes", "1", "--futures", "8",
       "--resolution", "256", "--grid", "256", "--frames", "first", "--threads", "1"});
  ASSERT_GT(pid, 0);
  int status = 0;
  struct rusage usage {};
  ASSERT_EQ(::wait4(pid, &status, 0, &usage), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const std::int64_t peak = std::int64_t{usage.ru_maxrss} * 1024;
  EXPECT_LT(peak, s.process) << "peak " << peak << ", estimated " << s.process;
  std::int64_t written = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(c.out / "eval-id")) {
    if (e.is_regular_file()) written += static_cast<std::int64_t>(e.file_size());
  }
  EXPECT_LT(written, s.disk);
  EXPECT_GT(written, s.disk / 2);  // the arrays dominate, and are counted exactly
}

}  // namespace
}  // namespace ft::generator
