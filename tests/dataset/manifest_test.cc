#include "dataset/manifest.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/version.h"
#include "dataset/layout.h"
#include "generator/generator.h"
#include "tests/support/temp_tree.h"

namespace ft::dataset {
namespace {

namespace fs = std::filesystem;
using generator::GenerateConfig;
using generator::GenerateDataset;
using test_support::ReadTree;
using test_support::TempDir;
using test_support::TreeDifferences;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

GenerateConfig Tiny(const fs::path& out) {
  GenerateConfig c;
  c.out = out;
  c.split = "eval-id";
  c.scenes = 5;
  c.futures = 2;
  c.seed = 9;
  c.frames = FramesKept::kNone;
  return c;
}

std::atomic<int> g_manifest_writes{0};

int CountManifestWrites(const fs::path& path) {
  if (path.filename() == kManifestJson) ++g_manifest_writes;
  return 0;
}

TEST(ManifestTest, MergedShardsAreByteIdenticalToOneRun) {
  TempDir one("manifest_one"), sharded("manifest_sharded");
  GenerateDataset(Tiny(one.path()));
  for (int i = 0; i < 3; ++i) {
    GenerateConfig c = Tiny(sharded.path());
    c.shard_index = i;
    c.shard_count = 3;
    GenerateDataset(c);
  }
  EXPECT_TRUE(fs::exists(sharded.path() / "dataset.shard-1-of-3.json"));
  // dataset.json is written once, with every shard: a reader never sees some of them
  g_manifest_writes = 0;
  SetWriteFaultHook(&CountManifestWrites);
  EXPECT_EQ(MergeShardManifests(sharded.path()), 3);
  SetWriteFaultHook(nullptr);
  EXPECT_EQ(g_manifest_writes.load(), 1);
  EXPECT_FALSE(fs::exists(sharded.path() / "dataset.shard-1-of-3.json"));
  EXPECT_EQ(TreeDifferences(ReadTree(one.path()), ReadTree(sharded.path())), "");
  // merging again (a rerun of a merge killed after its work) changes nothing
  EXPECT_EQ(MergeShardManifests(sharded.path()), 0);
  EXPECT_EQ(TreeDifferences(ReadTree(one.path()), ReadTree(sharded.path())), "");
  TempDir empty("manifest_merge_empty");
  EXPECT_THAT([&] { MergeShardManifests(empty.path()); },
              ThrowsMessage<InputError>(HasSubstr("no dataset.shard-")));
}

// While a ManifestSnapshot lives, Read gives the manifest first read of a root, however the
// root is spelled, even after another writer extended the dataset; afterwards the new one.
TEST(ManifestTest, ASnapshotKeepsTheFirstReadManifestOfEachRoot) {
  TempDir dir("manifest_snapshot");
  GenerateConfig c = Tiny(dir.path());
  c.scenes = 2;
  GenerateDataset(c);
  {
    const ManifestSnapshot one_state;
    EXPECT_EQ(Manifest::Read(dir.path()).Split("eval-id").scenes.size(), 2u);
    c.start = 2;
    GenerateDataset(c);
    EXPECT_EQ(Manifest::Read(dir.path() / "").Split("eval-id").scenes.size(), 2u);
    EXPECT_EQ(Manifest::ReadFile(ManifestPath(dir.path())).Split("eval-id").scenes.size(), 4u);
  }
  EXPECT_EQ(Manifest::Read(dir.path()).Split("eval-id").scenes.size(), 4u);
}

// Rewrites the generator.version of the manifest at `path`.
void SetGeneratorVersion(const fs::path& path, const std::string& version) {
  OrderedJson m = ParseOrderedJson(ReadFile(path), path.string());
  m["generator"]["version"] = version;
  WriteJsonFile(path, m);
}

// A dataset holds one generator version's outputs: extending (or resuming) one made by another
// version is refused before any scene is written, and so is merging shards of two versions,
// before any of them is merged; a merge keeps the shards' own generator entry.
TEST(ManifestTest, ScenesOfAnotherGeneratorVersionAreRefused) {
  TempDir dir("manifest_version");
  GenerateDataset(Tiny(dir.path()));
  SetGeneratorVersion(ManifestPath(dir.path()), "0.0.1");
  const auto before = ReadTree(dir.path());
  for (int start : {0, 5}) {  // a rerun of the same scenes, and further scenes
    GenerateConfig c = Tiny(dir.path());
    c.start = start;
    EXPECT_THAT([&] { GenerateDataset(c); },
                ThrowsMessage<InputError>(AllOf(HasSubstr("dataset.json': generator.version is "
                                                          "0.0.1, but the scenes to add are made "
                                                          "by futuretracks " +
                                                          std::string(kVersion)),
                                                HasSubstr("write them to a new --out"))));
  }
  GenerateConfig other = Tiny(dir.path());
  other.split = "train";  // another split of the same dataset as well
  EXPECT_THAT([&] { GenerateDataset(other); }, ThrowsMessage<InputError>(HasSubstr("0.0.1")));
  EXPECT_EQ(TreeDifferences(before, ReadTree(dir.path())), "");

  TempDir sharded("manifest_version_shards");
  for (int i = 0; i < 2; ++i) {
    GenerateConfig c = Tiny(sharded.path());
    c.shard_index = i;
    c.shard_count = 2;
    GenerateDataset(c);
  }
  SetGeneratorVersion(sharded.path() / "dataset.shard-1-of-2.json", "0.0.1");
  const auto shards = ReadTree(sharded.path());
  EXPECT_THAT([&] { MergeShardManifests(sharded.path()); },
              ThrowsMessage<InputError>(HasSubstr("dataset.shard-0-of-2.json': generator.version "
                                                  "is " +
                                                  std::string(kVersion))));
  EXPECT_EQ(TreeDifferences(shards, ReadTree(sharded.path())), "");
  // both shards of 0.0.1: merged, under 0.0.1, not under this build's version
  SetGeneratorVersion(sharded.path() / "dataset.shard-0-of-2.json", "0.0.1");
  EXPECT_EQ(MergeShardManifests(sharded.path()), 2);
  const Manifest merged = Manifest::Read(sharded.path());
  EXPECT_EQ(merged.generator_version(), "0.0.1");
  EXPECT_EQ(merged.generator().at("git_commit"), kGitCommit);
}

TEST(ManifestTest, VerifyFindsChangedMissingAndExtraFiles) {
  TempDir dir("manifest_verify");
  GenerateDataset(Tiny(dir.path()));
  long files = 0;
  EXPECT_TRUE(VerifyDataset(dir.path(), &files).empty());
  EXPECT_EQ(files, 5 * 7);
  const fs::path scene = dir.path() / "eval-id" / "00003";
  { std::ofstream(scene / "tracks.npy", std::ios::app) << "x"; }
  fs::remove(scene / "mask.png");
  WriteFileAtomic(scene / "stray.txt", "x");
  const auto problems = VerifyDataset(dir.path(), &files);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("tracks.npy: sha256 differs")));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("mask.png: missing")));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("stray.txt: not in the manifest")));
}

// The typed entries hold everything the file says: written again, each scene entry gives back
// the file's bytes, and the split's render and the generator are the file's.
TEST(ManifestTest, TypedEntriesGiveBackTheFilesBytes) {
  TempDir dir("manifest_typed");
  GenerateConfig c = Tiny(dir.path());
  c.scenes = 2;
  GenerateDataset(c);
  const fs::path path = ManifestPath(dir.path());
  const OrderedJson raw = ParseOrderedJson(ReadFile(path), path.string());
  const Manifest m = Manifest::ReadFile(path);
  const SplitEntry& split = m.Split("eval-id");
  ASSERT_EQ(split.scenes.size(), 2u);
  for (std::size_t i = 0; i < split.scenes.size(); ++i) {
    EXPECT_EQ(ToJson(split.scenes[i]).dump(2), raw["splits"]["eval-id"]["scenes"][i].dump(2));
  }
  EXPECT_EQ(split.frames_kept, FramesKept::kNone);
  EXPECT_EQ(split.renderer, raw["splits"]["eval-id"]["render"]["renderer"]);
  EXPECT_EQ(m.generator().dump(), raw["generator"].dump());
  EXPECT_EQ(m.generator_version(), kVersion);
}

// config.frames is one of all, first and none; anything else is refused naming the field
TEST(ManifestTest, FramesOtherThanAllFirstOrNoneAreRejectedByName) {
  TempDir dir("manifest_frames");
  GenerateConfig c = Tiny(dir.path());
  c.scenes = 1;
  c.futures = 1;
  GenerateDataset(c);
  const fs::path path = ManifestPath(dir.path());
  OrderedJson m = ParseOrderedJson(ReadFile(path), path.string());
  m["splits"]["eval-id"]["config"]["frames"] = "some";
  WriteJsonFile(path, m);
  EXPECT_THAT([&] { Manifest::ReadFile(path); },
              ThrowsMessage<InputError>(HasSubstr(
                  "dataset.json': splits['eval-id'].config.frames: expected all, first or none, "
                  "got 'some'")));
  m["splits"]["eval-id"]["config"]["frames"] = 1;
  WriteJsonFile(path, m);
  EXPECT_THAT([&] { Manifest::ReadFile(path); },
              ThrowsMessage<InputError>(
                  HasSubstr("dataset.json': splits['eval-id'].config.frames must be a string")));
  m["splits"]["eval-id"]["config"]["frames"] = "first";
  m["splits"]["eval-id"]["render"]["renderer"] = 3;
  WriteJsonFile(path, m);
  EXPECT_THAT([&] { Manifest::ReadFile(path); },
              ThrowsMessage<InputError>(
                  HasSubstr("dataset.json': splits['eval-id'].render.renderer must be a string")));
}

TEST(ManifestTest, ANonManifestIsRejectedByName) {
  TempDir dir("manifest_bad");
  WriteFileAtomic(dir.path() / "dataset.json", "{\"hello\": 1}");
  EXPECT_THAT([&] { Manifest::ReadFile(dir.path() / "dataset.json"); },
              ThrowsMessage<InputError>(HasSubstr("is not a futuretracks dataset manifest")));
}

// Fields of another JSON type and split names that leave the root (before, nlohmann's own
// type errors escaped as internal errors, and the split was read from outside the root)
TEST(ManifestTest, FieldsOfAnotherTypeAndForeignSplitNamesAreRejectedByName) {
  const fs::path dir = fs::path(FT_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / "manifest";
  EXPECT_THAT([&] { Manifest::ReadFile(dir / "format-is-a-number.json"); },
              ThrowsMessage<InputError>(HasSubstr("is not a futuretracks dataset manifest")));
  EXPECT_THAT([&] { Manifest::ReadFile(dir / "format-version-is-a-string.json"); },
              ThrowsMessage<InputError>(HasSubstr("format_version \"1\" is not supported")));
  EXPECT_THAT([&] { Manifest::ReadFile(dir / "split-name-leaves-the-root.json"); },
              ThrowsMessage<InputError>(HasSubstr("splits['..'] is not a split name")));
}

}  // namespace
}  // namespace ft::dataset
