#include "generator/generator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "core/checksum.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "generator/outputs.h"
#include "sim/engine_registry.h"
#include "tests/support/temp_tree.h"

namespace ft::generator {
namespace {

namespace fs = std::filesystem;
using test_support::ReadTree;
using test_support::TempDir;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

GenerateConfig Small(const fs::path& out, const std::string& engine) {
  GenerateConfig c;
  c.out = out;
  c.split = "eval-id";
  c.scenes = 10;
  c.futures = 3;
  c.engine = engine;
  c.seed = 17;
  c.frames = dataset::FramesKept::kNone;
  return c;
}

class GeneratorTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!sim::Engines().Contains(GetParam())) GTEST_SKIP() << GetParam() << " not built";
  }
};

TEST_P(GeneratorTest, WritesTheLayoutAndAManifestWithChecksums) {
  TempDir dir("gen_layout");
  GenerateConfig c = Small(dir.path(), GetParam());
  c.scenes = 2;
  const GenerateSummary s = GenerateDataset(c);
  EXPECT_EQ(s.scenes_written, 2);
  const Json m = ReadJsonFile(dir.path() / "dataset.json");
  EXPECT_EQ(m["format"], "futuretracks-dataset");
  const Json& split = m["splits"]["eval-id"];
  EXPECT_EQ(split["engine"]["name"], GetParam());
  ASSERT_EQ(split["scenes"].size(), 2u);
  for (const auto& scene : split["scenes"]) {
    const fs::path scene_dir = dir.path() / "eval-id" / scene["id"].get<std::string>();
    for (const auto& [name, file] : scene["files"].items()) {
      EXPECT_EQ(Sha256File(scene_dir / name), file["sha256"].get<std::string>()) << name;
    }
    const NpyArray poses = ReadNpy(scene_dir / "poses.npy");
    EXPECT_EQ(poses.dtype, DType::kFloat32);
    EXPECT_EQ(poses.shape, (std::vector<std::int64_t>{3, 24, scene["objects"].get<int>(), 7}));
    // frame 0 is the shared initial state: identical across futures
    const float* p = poses.Data<float>();
    const std::size_t per_future = static_cast<std::size_t>(24) * scene["objects"].get<int>() * 7;
    const std::size_t per_frame = per_future / 24;
    for (int f = 1; f < 3; ++f) {
      for (std::size_t k = 0; k < per_frame; ++k) ASSERT_EQ(p[f * per_future + k], p[k]);
    }
  }
  // nothing but the final names is left behind
  for (const auto& e : fs::directory_iterator(dir.path() / "eval-id")) {
    EXPECT_EQ(e.path().filename().string().find('.'), std::string::npos) << e.path();
  }
}

// What `c` generates on one worker and then on two: the two trees, and the second run's
// summary.
struct OneAndTwoWorkers {
  std::map<std::string, std::string> one, two;
  GenerateSummary two_summary;
};
OneAndTwoWorkers GenerateOnOneAndTwoWorkers(GenerateConfig c) {
  TempDir a("gen_one_worker"), b("gen_two_workers");
  OneAndTwoWorkers out;
  c.out = a.path();
  c.threads = 1;
  GenerateDataset(c);
  c.out = b.path();
  c.threads = 2;
  out.two_summary = GenerateDataset(c);
  out.one = ReadTree(a.path());
  out.two = ReadTree(b.path());
  return out;
}

TEST_P(GeneratorTest, ByteIdenticalAcrossRunsAndThreadCounts) {
  const OneAndTwoWorkers r = GenerateOnOneAndTwoWorkers(Small({}, GetParam()));
  // manifest + per scene: scene.json, poses, tracks, visible, query_objects, image, mask
  EXPECT_EQ(r.one.size(), 1u + 10u * 7u);
  EXPECT_TRUE(r.one == r.two);
}

TEST_P(GeneratorTest, EveryFrameAndMaskIsByteIdenticalAcrossThreadCounts) {
  GenerateConfig c = Small({}, GetParam());
  c.scenes = 3;
  c.futures = 2;
  c.frames = dataset::FramesKept::kAll;
  const OneAndTwoWorkers r = GenerateOnOneAndTwoWorkers(c);
  // 7 files per scene plus rgb and mask PNGs for 2 futures x 24 frames
  EXPECT_EQ(r.one.size(), 1u + 3u * (7u + 2u * 24u * 2u));
  EXPECT_TRUE(r.one == r.two);
}

TEST_P(GeneratorTest, ASceneWhoseFuturesTwoWorkersShareIsByteIdenticalToOneWorkers) {
  // one scene: its futures are all the work there is, so both workers make some of them,
  // each writing its futures' files (frames, depth, flow, events) into the one staging folder
  GenerateConfig c = Small({}, GetParam());
  c.scenes = 1;
  c.futures = 5;
  c.frames = dataset::FramesKept::kAll;
  c.outputs = ParseOutputs("all");
  const OneAndTwoWorkers r = GenerateOnOneAndTwoWorkers(c);
  EXPECT_EQ(r.two_summary.scenes_written, 1);
  // 7 files per scene; per future rgb and mask PNGs of 24 frames, depth, 2 flows, events
  EXPECT_EQ(r.one.size(), 1u + 7u + 5u * (24u * 2u + 4u));
  EXPECT_EQ(test_support::TreeDifferences(r.one, r.two), "");
}

TEST_P(GeneratorTest, SceneKGeneratedAloneIsByteIdenticalToSceneKOfARun) {
  TempDir all("gen_all"), one("gen_one");
  GenerateConfig c = Small(all.path(), GetParam());
  GenerateDataset(c);
  c.out = one.path();
  c.start = 7;
  c.scenes = 1;
  GenerateDataset(c);
  const auto ta = ReadTree(all.path() / "eval-id" / "00007");
  const auto tb = ReadTree(one.path() / "eval-id" / "00007");
  EXPECT_FALSE(ta.empty());
  EXPECT_TRUE(ta == tb);
  // and extending the lone run with the rest reproduces the whole manifest
  c.start = 0;
  c.scenes = 7;
  GenerateDataset(c);
  c.start = 8;
  c.scenes = 2;
  GenerateDataset(c);
  EXPECT_EQ(ReadFile(all.path() / "dataset.json"), ReadFile(one.path() / "dataset.json"));
}

INSTANTIATE_TEST_SUITE_P(Engines, GeneratorTest, ::testing::Values("bullet", "ode"));

struct BadConfig {
  const char* id;
  void (*mutate)(GenerateConfig*, const fs::path& dir);
  const char* message;
};

class GeneratorBadInputTest : public ::testing::TestWithParam<BadConfig> {};

TEST_P(GeneratorBadInputTest, FailsCleanlyAndLeavesNoSceneDirectory) {
  TempDir dir("gen_bad");
  GenerateConfig c = Small(dir.path() / "out", sim::Engines().entries().front().name);
  GetParam().mutate(&c, dir.path());
  EXPECT_THAT([&] { GenerateDataset(c); }, ThrowsMessage<Error>(HasSubstr(GetParam().message)));
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "eval-id" / "00000"));
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "dataset.json"));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, GeneratorBadInputTest,
    ::testing::Values(
        BadConfig{"unknown_engine", [](GenerateConfig* c, const fs::path&) { c->engine = "havok"; },
                  "unknown engine 'havok' (valid:"},
        BadConfig{"unknown_preset",
                  [](GenerateConfig* c, const fs::path&) { c->preset = "movi-z"; },
                  "unknown preset 'movi-z'"},
        BadConfig{"negative_scenes", [](GenerateConfig* c, const fs::path&) { c->scenes = -3; },
                  "--scenes: expected a count >= 1, got -3"},
        BadConfig{"negative_futures", [](GenerateConfig* c, const fs::path&) { c->futures = -1; },
                  "--futures: expected a count >= 1"},
        BadConfig{"zero_threads", [](GenerateConfig* c, const fs::path&) { c->threads = 0; },
                  "--threads"},
        BadConfig{"bad_split", [](GenerateConfig* c, const fs::path&) { c->split = "../x"; },
                  "--split"},
        BadConfig{"malformed_config",
                  [](GenerateConfig* c, const fs::path& d) {
                    WriteFileAtomic(d / "cfg.json", "{\"max_objects\": ");
                    c->config_file = d / "cfg.json";
                  },
                  "cfg.json' is not valid JSON"},
        BadConfig{"unknown_config_key",
                  [](GenerateConfig* c, const fs::path& d) {
                    WriteFileAtomic(d / "cfg.json", "{\"camera\": {\"fov\": 40}}");
                    c->config_file = d / "cfg.json";
                  },
                  "cfg.json: camera.fov: unknown key"},
        BadConfig{"missing_config",
                  [](GenerateConfig* c, const fs::path& d) { c->config_file = d / "nope.json"; },
                  "nope.json"},
        BadConfig{"unwritable_out",
                  [](GenerateConfig* c, const fs::path& d) {
                    WriteFileAtomic(d / "file", "x");  // a file where a directory must go
                    c->out = d / "file" / "out";
                  },
                  "cannot create output directory"}),
    [](const ::testing::TestParamInfo<BadConfig>& info) { return std::string(info.param.id); });

TEST(GeneratorTest, ExtendingASplitWithAnotherConfigIsRefused) {
  TempDir dir("gen_mix");
  GenerateConfig c = Small(dir.path(), sim::Engines().entries().front().name);
  c.scenes = 1;
  GenerateDataset(c);
  const auto before = ReadTree(dir.path());
  // into a new index range and over the existing scene: refused before any scene is written
  for (int start : {1, 0}) {
    c.futures = 4;
    c.start = start;
    EXPECT_THAT([&] { GenerateDataset(c); },
                ThrowsMessage<InputError>(HasSubstr("was generated with a different config")));
    EXPECT_EQ(ReadTree(dir.path()), before) << "start " << start;
  }
}

}  // namespace
}  // namespace ft::generator
