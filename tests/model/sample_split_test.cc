// model::SampleSplit (`train-forecaster sample`): for every scene of a split, a checkpoint's
// samples with the scene's seed SceneSeed(seed, split, index), the seed run-benchmark gives the
// scene, so the arrays equal the model sampled scene by scene; a 2-frame checkpoint reads frame
// 1 of the first future, and on a split that did not keep it the call names the missing file.
#include "model/sample_split.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/npy.h"
#include "core/rng.h"
#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "dataset/scene_files.h"
#include "model/track_model.h"
#include "tests/benchmarks/tiny_checkpoint.h"

namespace ft::model {
namespace {

namespace fs = std::filesystem;
namespace bt = ::ft::benchmarks::testing;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class SampleSplitTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(bt::FreshTempDir("ft_sample_split"));
    error_ = new std::string(bt::MakeTinySplit(*root_ / "all", "eval-id", "all", 3, 4));
    if (error_->empty()) *error_ = bt::MakeTinySplit(*root_ / "first", "eval-id", "first", 3, 4);
    if (error_->empty())
      *error_ = bt::TrainTinyForecaster(*root_ / "all", "eval-id", 2, *root_ / "two");
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete error_;
  }
  void SetUp() override { ASSERT_EQ(*error_, "") << "making the data or the checkpoint failed"; }

  static SampleSplitConfig Config(const std::string& data) {
    SampleSplitConfig c;
    c.checkpoint = *root_ / "two/forecaster";
    c.data = *root_ / data;
    c.split = "eval-id";
    c.k = 3;
    c.seed = 11;
    c.threads = 1;
    c.pred = *root_ / (data + "_pred.npy");
    c.gt = *root_ / (data + "_gt.npy");
    c.objects = *root_ / (data + "_objects.npy");
    return c;
  }

  static fs::path* root_;
  static std::string* error_;
};
fs::path* SampleSplitTest::root_ = nullptr;
std::string* SampleSplitTest::error_ = nullptr;

TEST_F(SampleSplitTest, EachSceneIsSampledWithItsSceneSeedFromFramesZeroAndOne) {
  const SampleSplitConfig c = Config("all");
  int lines = 0;
  SampleSplit(c, [&](const std::string&) { ++lines; });
  EXPECT_EQ(lines, 4);  // a line per scene, then the file written

  const NpyArray pred = ReadNpy(c.pred);
  const int t = bt::kTinyFrames, g = 8;
  ASSERT_EQ(pred.shape, (std::vector<std::int64_t>{3, 3, t, g, g, 2}));
  EXPECT_EQ(ReadNpy(c.gt).shape, (std::vector<std::int64_t>{3, 4, t, g, g, 2}));
  EXPECT_EQ(ReadNpy(c.objects).shape, (std::vector<std::int64_t>{3, g, g}));

  const TrackModel model = TrackModel::Load(c.checkpoint);
  const dataset::Manifest manifest = dataset::Manifest::Read(c.data);
  const std::vector<dataset::SceneFiles> scenes = dataset::SplitScenes(manifest, c.split);
  const std::size_t per = static_cast<std::size_t>(c.k) * t * g * g * 2;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::vector<float> expected =
        model.Sample({scenes[i].ReadImage(), scenes[i].ReadFrameRgb(0, 1)}, c.k,
                     SceneSeed(c.seed, c.split, static_cast<std::uint64_t>(scenes[i].index())));
    const float* got = pred.Data<float>() + i * per;
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), got)) << "scene " << i;
    // frame 0 given twice samples other tracks: frame 1 was read
    const std::vector<float> frame0_twice =
        model.Sample({scenes[i].ReadImage(), scenes[i].ReadImage()}, c.k,
                     SceneSeed(c.seed, c.split, static_cast<std::uint64_t>(scenes[i].index())));
    EXPECT_FALSE(std::equal(frame0_twice.begin(), frame0_twice.end(), got)) << "scene " << i;
  }
}

TEST_F(SampleSplitTest, ATwoFrameCheckpointOnASplitWithoutFrameOneNamesTheFile) {
  const SampleSplitConfig c = Config("first");
  EXPECT_THAT([&] { SampleSplit(c, [](const std::string&) {}); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(dataset::FrameRgbPath(0, 1).string()),
                                              HasSubstr("--frames all"))));
  EXPECT_FALSE(fs::exists(c.pred));
}

}  // namespace
}  // namespace ft::model
