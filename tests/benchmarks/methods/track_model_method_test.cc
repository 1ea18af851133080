// The LibTorch methods as the registry resolves them (benchmarks/methods/track_model_method.cc):
// each shipped name is a method; `forecaster-2f` resolves from a --checkpoints folder holding a
// tiny 2-frame checkpoint, reads frame 1 and samples from frames 0 and 1; a checkpoint of the other
// number of conditioning frames, or of another variant, is refused naming the folder.
#include "benchmarks/methods/track_model_method.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "core/error.h"
#include "core/png.h"
#include "model/shipped_models.h"
#include "tests/benchmarks/tiny_checkpoint.h"

namespace ft::benchmarks {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ModelMethods, EveryShippedCheckpointIsAMethod) {
  for (const model::ShippedModel& m : model::ShippedModels()) {
    EXPECT_TRUE(Methods().Contains(m.name)) << m.name;
    EXPECT_TRUE(Methods().Find(m.name).factory.in_default) << m.name;
  }
}

// Two --checkpoints folders: "right" holds forecaster (1 frame) and forecaster-2f (2 frames),
// "swapped" the same checkpoints under each other's name; "difference" holds a forecaster-2f
// trained with --frame-input difference.
class TrackModelMethod : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(testing::FreshTempDir("ft_track_model_method"));
    error_ = new std::string(testing::MakeTinySplit(*root_ / "data", "train", "all", 4, 1));
    for (int frames : {1, 2}) {
      if (error_->empty()) {
        *error_ = testing::TrainTinyForecaster(*root_ / "data", "train", frames,
                                               *root_ / ("train" + std::to_string(frames)));
      }
    }
    if (error_->empty()) {
      *error_ = testing::TrainTinyForecaster(*root_ / "data", "train", 2, *root_ / "train2d",
                                             "--frame-input difference");
    }
    if (!error_->empty()) return;
    fs::create_directories(*root_ / "difference");
    fs::copy(*root_ / "train2d/forecaster", *root_ / "difference/forecaster-2f");
    for (const auto& [folder, one, two] :
         {std::tuple<const char*, const char*, const char*>{"right", "forecaster", "forecaster-2f"},
          {"swapped", "forecaster-2f", "forecaster"}}) {
      fs::create_directories(*root_ / folder);
      fs::copy(*root_ / "train1/forecaster", *root_ / folder / one);
      fs::copy(*root_ / "train2/forecaster", *root_ / folder / two);
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete error_;
  }
  void SetUp() override { ASSERT_EQ(*error_, "") << "making the checkpoints failed"; }

  // K = 2 samples of scene 00000 of the training split, from the given frames 0 and 1
  static std::vector<float> Predict(const ResolvedMethod& m, const Image8& frame0,
                                    const Image8& frame1) {
    ForecastInput in;
    in.split = "train";
    in.scene_id = "00000";
    in.frame0 = &frame0;
    in.frame1 = &frame1;
    in.camera.width = in.camera.height = 32;
    in.frames = testing::kTinyFrames;
    in.grid_y = in.grid_x = 8;
    in.query = QueryGrid{32, 32, 8, 8}.Points();
    in.samples = 2;
    in.seed = 7;
    std::vector<float> tracks = m.make()->Predict(in);
    EXPECT_EQ(static_cast<std::int64_t>(tracks.size()), in.OutputFloats());
    for (float v : tracks) EXPECT_TRUE(std::isfinite(v));
    return tracks;
  }

  static MethodContext Context(const char* folder) {
    MethodContext c;
    c.data = *root_ / "data";
    c.checkpoints = *root_ / folder;
    return c;
  }

  static fs::path* root_;
  static std::string* error_;
};
fs::path* TrackModelMethod::root_ = nullptr;
std::string* TrackModelMethod::error_ = nullptr;

TEST_F(TrackModelMethod, TwoFramesResolvesFromTheCheckpointsFolderAndReadsFrameOne) {
  const ResolvedMethod m = ResolveMethod("forecaster-2f", Context("right"));
  EXPECT_EQ(m.name, "forecaster-2f");
  EXPECT_EQ(m.slug, "forecaster-2f");
  EXPECT_EQ(m.description, Methods().Find("forecaster-2f").description);
  EXPECT_TRUE(m.inputs.frame1);
  EXPECT_FALSE(m.privileged());
  ASSERT_TRUE(m.trained_on.has_value());
  EXPECT_TRUE(m.trained_on->recorded);

  // frames 0 and 1 of a scene of the training split give finite tracks of the asked shape
  const fs::path scene = *root_ / "data/train/00000";
  const Image8 frame0 = ReadPng(scene / "image.png");
  const Image8 frame1 = ReadPng(scene / "frames/f000/rgb_00001.png");
  Predict(m, frame0, frame1);
  EXPECT_THAT(m.cache_key_fields(ForecastInput()).dump(),
              HasSubstr((*root_ / "right/forecaster-2f").string()));

  // its 1-frame neighbour reads frame 0 only
  const ResolvedMethod one = ResolveMethod("forecaster", Context("right"));
  EXPECT_EQ(one.name, "forecaster");
  EXPECT_FALSE(one.inputs.frame1);
}

TEST_F(TrackModelMethod, ADifferenceInputCheckpointRecordsItAndItsSamplesFollowFrameOne) {
  const Json config = ReadJsonFile(*root_ / "difference/forecaster-2f/config.json");
  EXPECT_EQ(config["model"]["frame_input"], "difference");
  EXPECT_EQ(config["model"]["cond_frames"], 2);
  const ResolvedMethod m = ResolveMethod("forecaster-2f", Context("difference"));
  EXPECT_TRUE(m.inputs.frame1);
  const fs::path scene = *root_ / "data/train/00000";
  const Image8 frame0 = ReadPng(scene / "image.png");
  const Image8 frame1 = ReadPng(scene / "frames/f000/rgb_00001.png");
  ASSERT_NE(frame0.pixels, frame1.pixels);  // the scene moves between frames 0 and 1
  const std::vector<float> moving = Predict(m, frame0, frame1);
  EXPECT_EQ(Predict(m, frame0, frame1), moving);  // the same seed, the same samples
  EXPECT_NE(Predict(m, frame0, frame0), moving);  // no motion in the input, other samples
}

TEST_F(TrackModelMethod, AnotherModelThanTheNamesIsRefusedNamingItsFolder) {
  const std::string two = (*root_ / "swapped/forecaster-2f").string();
  EXPECT_THAT([] { ResolveMethod("forecaster-2f", Context("swapped")); },
              ThrowsMessage<InputError>(AllOf(
                  HasSubstr("checkpoint '" + two +
                            "' holds a forecaster model conditioned on "
                            "frame 0 (cond_frames 1); 'forecaster-2f' needs a forecaster model "
                            "conditioned on frames 0 and 1 (cond_frames 2)"),
                  HasSubstr("train-forecaster --cond-frames 2"))));
  const std::string one = (*root_ / "swapped/forecaster").string();
  EXPECT_THAT([] { ResolveMethod("forecaster", Context("swapped")); },
              ThrowsMessage<InputError>(
                  HasSubstr("checkpoint '" + one +
                            "' holds a forecaster model conditioned on "
                            "frames 0 and 1 (cond_frames 2); 'forecaster' needs a forecaster "
                            "model conditioned on frame 0 (cond_frames 1)")));

  // the latent-flow checkpoint under the regression variant's name
  const fs::path dir = *root_ / "variant";
  fs::create_directories(dir);
  fs::copy(*root_ / "train1/forecaster", dir / "regression");
  EXPECT_THAT(
      [&] {
        MethodContext c = Context("variant");
        ResolveMethod("regression", c);
      },
      ThrowsMessage<InputError>(HasSubstr("checkpoint '" + (dir / "regression").string() +
                                          "' holds a forecaster model conditioned on frame 0 "
                                          "(cond_frames 1); 'regression' needs a regression "
                                          "model conditioned on frame 0 (cond_frames 1)")));
}

}  // namespace
}  // namespace ft::benchmarks
