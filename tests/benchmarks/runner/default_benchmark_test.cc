// The embedded default (`run-benchmark` with no arguments): its data holds eval-id on movi-a,
// eval-ood on movi-a-ood and the train split; its run scores both eval splits and the
// leaderboard made from its result lists both. Sizes are shrunk so the whole default path runs in
// seconds.
#include "benchmarks/runner/default_benchmark.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>

#include "benchmarks/runner/benchmark_runner.h"
#include "core/atomic_file.h"
#include "core/json_io.h"
#include "core/version.h"
#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "reports/leaderboard.h"
#include "tests/benchmarks/benchmark_test_data.h"

namespace ft::benchmarks {
namespace {

namespace fs = std::filesystem;
using testing::FreshTempDir;

DefaultBenchmarkConfig TinyDefault(const fs::path& root) {
  DefaultBenchmarkConfig c;
  c.cache = root / "cache";
  c.out = root / "leaderboard";
  c.threads = 2;
  c.eval_scenes = 2;
  c.ood_scenes = 2;
  c.futures = 3;
  c.train_scenes = 3;
  return c;
}

TEST(DefaultBenchmark, RunConfigScoresBothEvalSplits) {
  const DefaultBenchmarkConfig c;
  EXPECT_EQ(DefaultRunConfig(c).splits, (std::vector<std::string>{"eval-id", "eval-ood"}));
  EXPECT_EQ(DefaultRunConfig(c).train_split, "train");
  EXPECT_GT(c.ood_scenes, 0);
}

TEST(DefaultBenchmark, DataHoldsEvalOodOnTheOodPreset) {
  const fs::path root = FreshTempDir("ft_default");
  const DefaultBenchmarkConfig c = TinyDefault(root);
  ASSERT_TRUE(EnsureDefaultData(c));
  EXPECT_FALSE(EnsureDefaultData(c)) << "a complete cache must be reused";

  const dataset::Manifest m = dataset::Manifest::Read(c.cache);
  ASSERT_TRUE(m.HasSplit("eval-id"));
  ASSERT_TRUE(m.HasSplit("eval-ood"));
  ASSERT_TRUE(m.HasSplit("train"));
  EXPECT_EQ(m.Split("eval-id").preset, "movi-a");
  EXPECT_EQ(m.Split("eval-ood").preset, "movi-a-ood");
  EXPECT_EQ(m.Split("eval-ood").scenes.size(), 2u);

  // every eval-ood object is one of the OOD shapes, none a movi-a primitive
  const std::set<std::string> in_distribution = {"cube", "cylinder", "sphere"};
  int objects = 0;
  for (const dataset::SceneEntry& scene : m.Split("eval-ood").scenes) {
    const Json sj = ReadJsonFile(c.cache / "eval-ood" / scene.id / "scene.json");
    for (const auto& o : sj.at("objects")) {
      EXPECT_EQ(in_distribution.count(o.at("shape").get<std::string>()), 0u) << o.dump();
      ++objects;
    }
  }
  EXPECT_GT(objects, 0);
  fs::remove_all(root);
}

// Data made by another generator version (other outputs) is made again, not scored.
TEST(DefaultBenchmark, DataOfAnotherGeneratorVersionIsRegenerated) {
  const fs::path root = FreshTempDir("ft_default_version");
  const DefaultBenchmarkConfig c = TinyDefault(root);
  ASSERT_TRUE(EnsureDefaultData(c));
  const fs::path manifest = dataset::ManifestPath(c.cache);
  EXPECT_EQ(dataset::Manifest::Read(c.cache).generator_version(), kVersion);
  OrderedJson m = ParseOrderedJson(ReadFile(manifest), manifest.string());
  m["generator"]["version"] = "0.0.1";
  WriteJsonFile(manifest, m);
  EXPECT_TRUE(EnsureDefaultData(c)) << "data of generator 0.0.1 must not be reused";
  EXPECT_EQ(dataset::Manifest::Read(c.cache).generator_version(), kVersion);
  EXPECT_FALSE(EnsureDefaultData(c));
  fs::remove_all(root);
}

TEST(DefaultBenchmark, LeaderboardListsBothEvalSplits) {
  const fs::path root = FreshTempDir("ft_default_run");
  const DefaultBenchmarkConfig c = TinyDefault(root);
  EnsureDefaultData(c);
  RunConfig run = DefaultRunConfig(c);
  run.methods = {"static", "nearest-neighbour"};  // the default's methods are tested elsewhere
  const BenchmarkResult r = RunBenchmark(run);
  ASSERT_EQ(r.splits.size(), 2u);
  EXPECT_EQ(r.splits[0].name, "eval-id");
  EXPECT_EQ(r.splits[1].name, "eval-ood");
  EXPECT_EQ(r.splits[1].preset, "movi-a-ood");

  // the leaderboard written from it, as run-benchmark writes it
  reports::WriteLeaderboard(reports::MakeReport(r, {}), c.out);
  const Json board = ReadJsonFile(c.out / "leaderboard.json");
  std::vector<std::string> names;
  for (const auto& s : board.at("splits")) names.push_back(s.at("name").get<std::string>());
  EXPECT_EQ(names, (std::vector<std::string>{"eval-id", "eval-ood"}));
  std::ifstream md(c.out / "leaderboard.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("eval-ood"), std::string::npos);
  fs::remove_all(root);
}

}  // namespace
}  // namespace ft::benchmarks
