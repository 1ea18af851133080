// Readers of a dataset that another process extends (more scenes of a split, a new split, shards
// and their merge) see the state before or after each step, never a mix: a reader loop checks
// that every manifest it reads lists one of the states the writer passes through, in order, and
// that every scene it lists is complete and matches it; `generate-dataset verify`, run over and
// over meanwhile, never reports a problem.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using State = std::map<std::string, std::vector<int>>;  // split -> scene indices listed

std::vector<int> Range(int n) {
  std::vector<int> v;
  for (int i = 0; i < n; ++i) v.push_back(i);
  return v;
}

// The scenes a manifest lists, with every listed scene's folder checked against it.
State ReadAndCheck(const fs::path& root, std::vector<std::string>* problems) {
  const ft::dataset::Manifest m = ft::dataset::Manifest::ReadFile(ft::dataset::ManifestPath(root));
  State state;
  for (const std::string& split : m.SplitNames()) {
    for (const ft::dataset::SceneEntry& scene : m.Split(split).scenes) {
      state[split].push_back(scene.index);
      for (std::string& p : ft::dataset::CheckSceneFolder(
               ft::dataset::SceneDir(root, split, scene.id), scene.sha256)) {
        problems->push_back(std::move(p));
      }
    }
  }
  return state;
}

TEST(ReadersTest, ReadersOfAGrowingDatasetSeeOneStateAtATime) {
  ft::test_support::TempDir dir("readers");
  const fs::path root = dir.path() / "d";
  const std::string common = " --out " + root.string() +
                             " --futures 2 --frames first --resolution 64 --grid 8 --seed 4"
                             " --threads 1";
  // the writer's steps, and the state each leaves
  const std::vector<std::vector<std::string>> steps = {
      {"--split eval-id --scenes 3" + common},
      {"--split eval-id --start 3 --scenes 3" + common},
      {"--split train --scenes 2" + common},
      {"--split extra --scenes 4 --shard 0/4" + common,
       "--split extra --scenes 4 --shard 1/4" + common,
       "--split extra --scenes 4 --shard 2/4" + common,
       "--split extra --scenes 4 --shard 3/4" + common, "merge " + root.string()}};
  const std::vector<State> states = {
      {{"eval-id", Range(3)}},
      {{"eval-id", Range(6)}},
      {{"eval-id", Range(6)}, {"train", Range(2)}},
      {{"eval-id", Range(6)}, {"extra", Range(4)}, {"train", Range(2)}}};

  std::atomic<bool> done{false};
  std::vector<std::string> writer_failures;
  std::thread writer([&] {
    for (const auto& step : steps) {
      for (const std::string& args : step) {
        const auto r = ft::testing::RunBuiltTool("generate-dataset", args);
        if (r.code != 0) writer_failures.push_back(args + ": " + r.output);
      }
    }
    done = true;
  });
  int verified = 0;
  std::thread verifier([&] {
    while (!done) {
      const auto r = ft::testing::RunBuiltTool("generate-dataset", "verify " + root.string());
      if (r.code == 0) {
        ++verified;
      } else {
        // before the first manifest
        EXPECT_THAT(r.output, HasSubstr("dataset.json' not found (not a dataset root")) << r.output;
      }
    }
  });

  std::vector<int> reads(states.size(), 0);
  std::size_t last = 0;
  while (!done) {
    if (!fs::exists(ft::dataset::ManifestPath(root))) continue;
    std::vector<std::string> problems;
    const State seen = ReadAndCheck(root, &problems);
    EXPECT_TRUE(problems.empty()) << problems.front();
    const auto it = std::find(states.begin(), states.end(), seen);
    if (it == states.end()) {
      // a failure, then the threads are joined (an ASSERT's early return would leave them
      // running, and the test would abort instead of failing)
      ADD_FAILURE() << "a manifest listing a state the writer never left";
      break;
    }
    const std::size_t k = static_cast<std::size_t>(it - states.begin());
    EXPECT_GE(k, last) << "an older state read after a newer one";
    last = k;
    ++reads[k];
  }
  writer.join();
  verifier.join();
  EXPECT_TRUE(writer_failures.empty()) << writer_failures.front();
  std::vector<std::string> problems;
  EXPECT_EQ(ReadAndCheck(root, &problems), states.back());
  EXPECT_TRUE(problems.empty());
  int states_read = 0;
  for (int n : reads) states_read += n > 0;
  std::printf("reads per state: %d %d %d %d; %d verify runs passed\n", reads[0], reads[1], reads[2],
              reads[3], verified);
  EXPECT_GE(states_read, 3);  // the reader ran while the dataset grew
  EXPECT_GT(verified, 0);
}

}  // namespace
