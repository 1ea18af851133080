// A short training run lowers the loss by a stated factor (tiny model, synthetic scenes of
// one moving square): the VAE's Huber reconstruction loss drops at least 1.5x in 150 steps (measured: 1.85x).
#include "model/trainer.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include "tests/model/tiny_model.h"

namespace ft::model {
namespace {

namespace fs = std::filesystem;

TEST(TrainerSlowTest, ShortRunLowersTheVaeLossAtLeast1p5x) {
  const fs::path root = fs::temp_directory_path() / ("ft_trainer_slow_" + std::to_string(::getpid()));
  fs::remove_all(root);
  TrainConfig cfg;
  cfg.data = root / "data";
  cfg.out = root / "out";
  cfg.model = testing::TinyConfig();
  cfg.threads = 2;
  cfg.log_every = 10;
  cfg.checkpoint_every = 1000;
  cfg.stages = {"vae", "forecaster"};
  cfg.vae = {150, 8, 3e-3, 10, 0.1};
  cfg.forecaster = {150, 8, 3e-3, 10, 0.1};
  testing::WriteSyntheticDataset(cfg.data, "train", 8, cfg.model);
  const auto results = Train(cfg);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_LT(results[0].final_loss * 1.5, results[0].first_loss) << "vae";
  EXPECT_LT(results[1].final_loss, results[1].first_loss) << "forecaster";
  fs::remove_all(root);
}

}  // namespace
}  // namespace ft::model
