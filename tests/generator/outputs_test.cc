// --outputs: parsing, the manifest record, and a dataset with every output (files, shapes,
// checksums, verify), whose shared files are byte-identical to the default outputs'.
#include "generator/outputs.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "dataset/scene_files.h"
#include "generator/generate_config.h"
#include "generator/generator.h"
#include "sim/engine_registry.h"
#include "tests/support/temp_tree.h"

namespace ft::generator {
namespace {

namespace fs = std::filesystem;
using test_support::ReadTree;
using test_support::TempDir;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(OutputsTest, ParsesListsAndAll) {
  EXPECT_TRUE(ParseOutputs("rgb,mask").IsDefault());
  EXPECT_TRUE(ParseOutputs("mask,rgb").IsDefault());
  const Outputs all = ParseOutputs("all");
  EXPECT_TRUE(all.rgb && all.mask && all.depth && all.flow && all.events);
  EXPECT_EQ(OutputNames(all), (std::vector<std::string>{"rgb", "mask", "depth", "flow", "events"}));
  const Outputs depth = ParseOutputs("depth");
  EXPECT_EQ(OutputNames(depth), std::vector<std::string>{"depth"});
  EXPECT_EQ(OutputNames(ParseOutputs("events,rgb,flow")),
            (std::vector<std::string>{"rgb", "flow", "events"}));
}

TEST(OutputsTest, RejectsUnknownAndEmptyNames) {
  for (const std::string bad : {"", "rgb,,mask", "normals", "rgb,"}) {
    EXPECT_THAT([&] { ParseOutputs(bad); },
                ThrowsMessage<InputError>(HasSubstr("--outputs: expected a comma-separated list")))
        << "'" << bad << "'";
  }
}

TEST(OutputsTest, TheManifestRecordsOnlyANonDefaultList) {
  GenerateConfig c;
  EXPECT_FALSE(OutputDefiningJson(c).contains("outputs"));
  c.outputs = ParseOutputs("rgb,mask,depth");
  EXPECT_EQ(OutputDefiningJson(c)["outputs"], OrderedJson({"rgb", "mask", "depth"}));
}

class OutputsDatasetTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!sim::Engines().Contains(GetParam())) GTEST_SKIP() << GetParam() << " not built";
  }
  static GenerateConfig Config(const fs::path& out, const std::string& engine) {
    GenerateConfig c;
    c.out = out;
    c.split = "eval-id";
    c.scenes = 2;
    c.futures = 2;
    c.engine = engine;
    c.seed = 3;
    c.frames = dataset::FramesKept::kAll;
    c.resolution = 64;
    c.grid = 16;
    c.frames_per_future = 12;
    return c;
  }
};

TEST_P(OutputsDatasetTest, AllOutputsAreWrittenChecksummedAndLeaveTheRestUnchanged) {
  TempDir plain("outputs_default"), full("outputs_all");
  GenerateDataset(Config(plain.path(), GetParam()));
  GenerateConfig c = Config(full.path(), GetParam());
  c.outputs = ParseOutputs("all");
  GenerateDataset(c);

  // every file of the default dataset is in the full one with the same bytes
  const auto a = ReadTree(plain.path() / "eval-id"), b = ReadTree(full.path() / "eval-id");
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_EQ(b.at(name), bytes) << name;
  }
  EXPECT_EQ(b.size(), a.size() + 2 * 2 * 4) << "4 new files per future";

  const dataset::Manifest m = dataset::Manifest::Read(full.path());
  EXPECT_TRUE(m.Split("eval-id").has_output("flow"));
  EXPECT_FALSE(dataset::Manifest::Read(plain.path()).Split("eval-id").has_output("depth"));
  long files = 0;
  EXPECT_TRUE(dataset::VerifyDataset(full.path(), &files).empty());
  EXPECT_EQ(files, static_cast<long>(b.size()));
  for (const dataset::SceneFiles& scene : dataset::SplitScenes(m, "eval-id")) {
    for (int f = 0; f < 2; ++f) {
      const NpyArray depth = scene.ReadDepth(f);
      const NpyArray forward = scene.ReadForwardFlow(f), backward = scene.ReadBackwardFlow(f);
      const float* d = depth.Data<float>();
      long finite = 0;
      for (std::int64_t k = 0; k < depth.NumElements(); ++k)
        finite += std::isfinite(d[k]) && d[k] > 0;
      EXPECT_EQ(finite, depth.NumElements()) << "the floor fills the movi-a view";
      // forward flow is zero at the last frame, backward flow at frame 0
      const std::int64_t per_frame = 64 * 64 * 2;
      for (std::int64_t k = 0; k < per_frame; ++k) {
        ASSERT_EQ(forward.Data<float>()[11 * per_frame + k], 0.0f);
        ASSERT_EQ(backward.Data<float>()[k], 0.0f);
      }
      const OrderedJson events = scene.ReadEvents(f);
      ASSERT_FALSE(events["collisions"].empty()) << "objects land on the floor";
      const OrderedJson& e = events["collisions"][0];
      for (const char* key :
           {"frame", "time", "instances", "position", "image_position", "normal", "impulse"}) {
        EXPECT_TRUE(e.contains(key)) << key;
      }
    }
  }
}

// Shards merged are byte-identical to one run; verify sees a changed flow file; a rerun keeps
// complete scenes and regenerates the one whose events.json was removed, to the same bytes.
TEST_P(OutputsDatasetTest, ShardsMergeVerifyAndResumeCoverTheNewFiles) {
  TempDir one("outputs_one"), sharded("outputs_sharded");
  GenerateConfig c = Config(one.path(), GetParam());
  c.outputs = ParseOutputs("depth,flow,events");
  GenerateDataset(c);
  for (int i = 0; i < 2; ++i) {
    GenerateConfig s = c;
    s.out = sharded.path();
    s.shard_index = i;
    s.shard_count = 2;
    GenerateDataset(s);
  }
  dataset::MergeShardManifests(sharded.path());
  EXPECT_EQ(ReadTree(sharded.path()), ReadTree(one.path()));

  const fs::path scene = one.path() / "eval-id" / "00001";
  const auto before = ReadTree(one.path());
  {
    std::FILE* f = std::fopen((scene / dataset::FutureForwardFlowPath(1)).c_str(), "r+b");
    ASSERT_NE(f, nullptr);
    std::fseek(f, 200, SEEK_SET);
    std::fputc(0x7f, f);
    std::fclose(f);
  }
  long files = 0;
  const auto problems = dataset::VerifyDataset(one.path(), &files);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_THAT(problems[0], HasSubstr("forward_flow.npy"));

  fs::remove(scene / dataset::FutureEventsPath(0));
  const GenerateSummary rerun = GenerateDataset(c);
  EXPECT_EQ(rerun.scenes_kept, 1);
  EXPECT_EQ(rerun.scenes_written, 1);
  EXPECT_EQ(ReadTree(one.path()), before);
}

INSTANTIATE_TEST_SUITE_P(Engines, OutputsDatasetTest, ::testing::Values("bullet", "ode"));

}  // namespace
}  // namespace ft::generator
