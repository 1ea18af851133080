// The read side of the dataset format: the manifest's typed entries and the checked loads of
// every scene file, on a generated dataset and on broken copies of it.
#include "dataset/scene_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "dataset/layout.h"
#include "generator/generator.h"
#include "tests/support/temp_tree.h"

namespace ft::dataset {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class SceneFilesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test_support::TempDir("scene_files");
    generator::GenerateConfig c;
    c.out = dir_->path();
    c.split = "eval-id";
    c.scenes = 2;
    c.futures = 3;
    c.seed = 11;
    c.frames = FramesKept::kAll;
    c.resolution = 64;
    c.grid = 8;
    c.frames_per_future = 5;
    generator::GenerateDataset(c);
  }
  static void TearDownTestSuite() { delete dir_; }
  static const fs::path& root() { return dir_->path(); }
  static test_support::TempDir* dir_;
};
test_support::TempDir* SceneFilesTest::dir_ = nullptr;

TEST_F(SceneFilesTest, ManifestEntriesAreTyped) {
  const Manifest m = Manifest::Read(root());
  EXPECT_EQ(m.path(), ManifestPath(root()));
  EXPECT_EQ(m.SplitNames(), std::vector<std::string>{"eval-id"});
  const SplitEntry& s = m.Split("eval-id");
  EXPECT_EQ(s.preset, "movi-a");
  EXPECT_EQ(s.engine, "bullet");
  EXPECT_EQ(s.futures, 3);
  EXPECT_EQ(s.frames, 5);
  EXPECT_EQ(s.grid, 8);
  EXPECT_EQ(s.width, 64);
  EXPECT_EQ(s.height, 64);
  EXPECT_TRUE(s.has_frames());
  EXPECT_EQ(s.outputs, (std::vector<std::string>{"rgb", "mask"})) << "absent: the default";
  EXPECT_TRUE(s.has_output("mask"));
  EXPECT_FALSE(s.has_output("flow"));
  ASSERT_EQ(s.scenes.size(), 2u);
  EXPECT_EQ(s.scenes[1].index, 1);
  EXPECT_EQ(s.scenes[1].id, "00001");
  EXPECT_GE(s.scenes[1].objects, 3);
  EXPECT_EQ(s.scenes[1].Sha256("tracks.npy").size(), 64u);
  EXPECT_EQ(s.scenes[1].Sha256("no-such-file"), "");
  EXPECT_THAT(
      [&] { m.Split("train"); },
      ThrowsMessage<InputError>(AllOf(HasSubstr("dataset.json"), HasSubstr("no split 'train'"),
                                      HasSubstr("the dataset has: eval-id"))));
}

TEST_F(SceneFilesTest, LoadsEveryFileWithItsShape) {
  const Manifest m = Manifest::Read(root());
  const std::vector<SceneFiles> scenes = SplitScenes(m, "eval-id");
  ASSERT_EQ(scenes.size(), 2u);
  const SceneFiles& s = scenes[0];
  s.CheckExists();
  EXPECT_EQ(s.dir(), SceneDir(root(), "eval-id", "00000"));
  const std::int64_t n = s.entry().objects;
  EXPECT_EQ(s.ReadTracks().shape, (std::vector<std::int64_t>{3, 5, 8, 8, 2}));
  EXPECT_EQ(s.ReadVisible().shape, (std::vector<std::int64_t>{3, 5, 8, 8}));
  EXPECT_EQ(s.ReadQueryObjects().shape, (std::vector<std::int64_t>{8, 8}));
  EXPECT_EQ(s.ReadPoses().shape, (std::vector<std::int64_t>{3, 5, n, 7}));
  EXPECT_EQ(s.ReadImage().channels, 3);
  EXPECT_EQ(s.ReadMask().channels, 1);
  EXPECT_TRUE(s.ReadSceneJson().contains("objects"));
  EXPECT_TRUE(s.HasFrame(2, 4));
  EXPECT_FALSE(s.HasFrame(3, 0));
  EXPECT_EQ(s.ReadFrameRgb(2, 4).width, 64);
  EXPECT_EQ(s.ReadFrameMask(2, 4).channels, 1);
}

// A copy of the dataset in which `file` of scene 00000 is replaced by `bytes`.
fs::path BrokenCopy(const fs::path& root, const std::string& name, const std::string& file,
                    const std::string& bytes) {
  const fs::path copy = root.parent_path() / (root.filename().string() + "_" + name);
  fs::remove_all(copy);
  fs::copy(root, copy, fs::copy_options::recursive);
  WriteFileAtomic(copy / "eval-id" / "00000" / file, bytes);
  return copy;
}

TEST_F(SceneFilesTest, AFileOfTheWrongShapeIsNamed) {
  // visible.npy replaced by a [Gy, Gx] array
  const fs::path copy =
      BrokenCopy(root(), "shape", kVisibleNpy,
                 ReadFile(SceneDir(root(), "eval-id", "00000") / kQueryObjectsNpy));
  const SceneFiles s = SplitScenes(Manifest::Read(copy), "eval-id")[0];
  EXPECT_THAT([&] { s.ReadVisible(); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("visible.npy"),
                                              HasSubstr("expected uint8 [3, 5, 8, 8]"),
                                              HasSubstr("got uint8 [8, 8]"))));
  EXPECT_NO_THROW(s.ReadTracks());
  fs::remove_all(copy);
}

TEST_F(SceneFilesTest, AMissingSceneFolderIsNamed) {
  const fs::path copy = BrokenCopy(root(), "missing", "scene.json", "{}");
  fs::remove_all(copy / "eval-id" / "00001");
  const SceneFiles s = SplitScenes(Manifest::Read(copy), "eval-id")[1];
  EXPECT_THAT([&] { s.CheckExists(); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("00001"), HasSubstr("missing"))));
  fs::remove_all(copy);
}

TEST_F(SceneFilesTest, MalformedManifestsNameTheField) {
  struct Case {
    const char* json;
    const char* message;
  };
  const Case cases[] = {
      {"[1]", "not a futuretracks dataset manifest"},
      {R"({"format": "futuretracks-dataset", "format_version": 9, "splits": {}})",
       "format_version 9 is not supported"},
      {R"({"format": "futuretracks-dataset", "format_version": 1, "splits": {"a": {}}})",
       "splits['a'].config must be an object"},
      {R"({"format": "futuretracks-dataset", "format_version": 1, "splits": {"a":
          {"config": {"preset": "movi-a", "frames": "all", "futures": -1, "grid": 8},
           "preset": {}, "engine": {}, "scenes": []}}})",
       "splits['a'].config.futures = -1 is out of range"},
      {R"({"format": "futuretracks-dataset", "format_version": 1, "splits": {"a":
          {"config": {"preset": "movi-a", "frames": "all", "outputs": "depth", "futures": 1,
           "grid": 8}, "preset": {}, "engine": {}, "scenes": []}}})",
       "splits['a'].config.outputs must be an array of output names"},
  };
  const fs::path dir = root().parent_path() / (root().filename().string() + "_manifests");
  fs::create_directories(dir);
  for (const Case& c : cases) {
    WriteFileAtomic(ManifestPath(dir), c.json);
    EXPECT_THAT([&] { Manifest::Read(dir); },
                ThrowsMessage<InputError>(AllOf(HasSubstr("dataset.json"), HasSubstr(c.message))))
        << c.json;
  }
  fs::remove_all(dir);
  EXPECT_THAT([&] { Manifest::Read(dir); },
              ThrowsMessage<InputError>(HasSubstr("not found (not a dataset root")));
}

}  // namespace
}  // namespace ft::dataset
