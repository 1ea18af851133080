// Training: failing fast on bad input, and a short run that learns (tiny model, synthetic data).
#include "model/trainer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "model/track_model.h"
#include "tests/model/tiny_model.h"
#include "tests/support/temp_tree.h"

namespace ft::model {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class TrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_.data = root_ / "data";
    cfg_.out = root_ / "out";
    cfg_.model = testing::TinyConfig();
    cfg_.threads = 1;
    cfg_.log_every = 5;
    cfg_.checkpoint_every = 10;
    for (StageConfig* s : {&cfg_.vae, &cfg_.latent_flow, &cfg_.regression, &cfg_.raw_flow}) {
      s->steps = 10;
      s->batch_size = 4;
      s->warmup_steps = 2;
    }
  }

  const test_support::TempDir tmp_{"trainer_test"};
  const fs::path root_ = tmp_.path();
  TrainConfig cfg_;
};

TEST_F(TrainerTest, MissingDatasetFailsFast) {
  EXPECT_THAT([&] { Train(cfg_); }, ThrowsMessage<InputError>(HasSubstr("dataset.json")));
}

TEST_F(TrainerTest, EmptySplitFailsFast) {
  testing::WriteSyntheticDataset(cfg_.data, "train", 0, cfg_.model);
  EXPECT_THAT([&] { Train(cfg_); }, ThrowsMessage<InputError>(HasSubstr("has no scenes")));
}

TEST_F(TrainerTest, UnknownSplitListsTheSplits) {
  testing::WriteSyntheticDataset(cfg_.data, "eval-id", 2, cfg_.model);
  EXPECT_THAT([&] { Train(cfg_); },
              ThrowsMessage<InputError>(HasSubstr("(the dataset has: eval-id)")));
}

TEST_F(TrainerTest, MismatchedTracksFailFast) {
  ModelConfig other = cfg_.model;
  other.frames = 6;
  testing::WriteSyntheticDataset(cfg_.data, "train", 2, other);
  EXPECT_THAT([&] { Train(cfg_); },
              ThrowsMessage<InputError>(HasSubstr("the model expects float32 [F, 4, 8, 8, 2]")));
}

TEST_F(TrainerTest, UnknownStageIsAnError) {
  cfg_.stages = {"vae", "gan"};
  EXPECT_THAT([&] { Train(cfg_); }, ThrowsMessage<InputError>(HasSubstr("unknown stage 'gan'")));
}

TEST_F(TrainerTest, AllStagesWriteLoadableCheckpointsAndResumeSkipsDoneWork) {
  testing::WriteSyntheticDataset(cfg_.data, "train", 6, cfg_.model);
  const auto results = Train(cfg_);
  ASSERT_EQ(results.size(), 4u);
  for (const char* v : {"forecaster", "regression", "raw-flow"}) {
    const TrackModel f = TrackModel::Load(cfg_.out / v);
    EXPECT_EQ(f.grid(), 8);
    EXPECT_THAT(f.TrainingRecord(), HasSubstr("\"complete\": true"));
  }
  EXPECT_TRUE(fs::is_regular_file(cfg_.out / "train.log"));
  // a second run finds every stage complete and does not train again
  const auto again = Train(cfg_);
  for (std::size_t i = 0; i < results.size(); ++i)
    EXPECT_EQ(again[i].final_loss, results[i].final_loss);
  // another config on the same folder is refused
  cfg_.vae.lr = 5e-4;
  EXPECT_THAT([&] { Train(cfg_); }, ThrowsMessage<InputError>(HasSubstr("another config")));
}

TEST_F(TrainerTest, FixedSeedIsReproducibleAndResumeMatchesAnUninterruptedRun) {
  testing::WriteSyntheticDataset(cfg_.data, "train", 6, cfg_.model);
  cfg_.stages = {"regression"};
  cfg_.regression.steps = 20;
  const auto full = Train(cfg_);
  ASSERT_TRUE(full[0].complete);
  // same seed in another folder, interrupted after 10 steps and resumed
  TrainConfig b = cfg_;
  b.out = root_ / "out_b";
  b.stop_after_steps = 10;
  const auto half = Train(b);
  ASSERT_FALSE(half[0].complete);
  EXPECT_EQ(half[0].steps, 10);
  b.stop_after_steps = 0;
  const auto rest = Train(b);
  ASSERT_TRUE(rest[0].complete);
  EXPECT_DOUBLE_EQ(rest[0].final_loss, full[0].final_loss);
  Image8 frame{32, 32, 3, std::vector<std::uint8_t>(32 * 32 * 3, 90)};
  EXPECT_EQ(TrackModel::Load(cfg_.out / "regression").Sample(frame, 2, 5),
            TrackModel::Load(b.out / "regression").Sample(frame, 2, 5));
}

// The weights' moving average and flip augmentation: both are part of the resumable state
// (a resumed run ends as an uninterrupted one), and the checkpoint holds the average.
TEST_F(TrainerTest, MovingAverageAndFlipResumeLikeAnUninterruptedRun) {
  testing::WriteSyntheticDataset(cfg_.data, "train", 6, cfg_.model);
  cfg_.stages = {"regression"};
  cfg_.regression.steps = 20;
  cfg_.regression.flip = true;
  TrainConfig plain = cfg_;
  plain.out = root_ / "out_plain";
  Train(plain);
  cfg_.regression.ema_decay = 0.9;
  ASSERT_TRUE(Train(cfg_)[0].complete);
  TrainConfig b = cfg_;
  b.out = root_ / "out_b";
  b.stop_after_steps = 7;
  ASSERT_FALSE(Train(b)[0].complete);
  EXPECT_TRUE(fs::is_regular_file(b.out / "state" / "regression" / "average-7.pt"));
  b.stop_after_steps = 0;
  ASSERT_TRUE(Train(b)[0].complete);
  Image8 frame{32, 32, 3, std::vector<std::uint8_t>(32 * 32 * 3, 90)};
  const auto averaged = TrackModel::Load(cfg_.out / "regression").Sample(frame, 2, 5);
  EXPECT_EQ(averaged, TrackModel::Load(b.out / "regression").Sample(frame, 2, 5));
  EXPECT_NE(averaged, TrackModel::Load(plain.out / "regression").Sample(frame, 2, 5));
  // the record names both settings; a recipe without them records neither
  EXPECT_THAT(TrackModel::Load(cfg_.out / "regression").TrainingRecord(),
              HasSubstr("\"ema_decay\": 0.9"));
  EXPECT_THAT(TrackModel::Load(plain.out / "regression").TrainingRecord(),
              ::testing::Not(HasSubstr("ema_decay")));
  EXPECT_THAT(TrackModel::Load(plain.out / "regression").TrainingRecord(),
              HasSubstr("\"flip\": true"));
}

}  // namespace
}  // namespace ft::model
