// A short training run lowers the loss by a stated factor (tiny model, synthetic scenes of
// one moving square): the VAE's Huber reconstruction loss drops at least 1.5x in 150 steps
// (measured: 1.85x), and the motion mask tells the square's points from the background's.
#include <gtest/gtest.h>

#include "dataset/manifest.h"
#include "dataset/scene_files.h"
#include "model/track_model.h"
#include "model/trainer.h"
#include "tests/model/tiny_model.h"
#include "tests/support/temp_tree.h"

namespace ft::model {
namespace {

namespace fs = std::filesystem;

TEST(TrainerSlowTest, ShortRunLowersTheVaeLossAtLeast1p5x) {
  const test_support::TempDir tmp("trainer_slow");
  const fs::path& root = tmp.path();
  TrainConfig cfg;
  cfg.data = root / "data";
  cfg.out = root / "out";
  cfg.model = testing::TinyConfig();
  cfg.threads = 2;
  cfg.log_every = 10;
  cfg.checkpoint_every = 1000;
  cfg.stages = {"vae", "forecaster"};
  cfg.vae = {150, 8, 3e-3, 10, 0.1};
  cfg.latent_flow = {150, 8, 3e-3, 10, 0.1};
  testing::WriteSyntheticDataset(cfg.data, "train", 8, cfg.model);
  const auto results = Train(cfg);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_LT(results[0].final_loss * 1.5, results[0].first_loss) << "vae";
  EXPECT_LT(results[1].final_loss, results[1].first_loss) << "forecaster";

  // the motion mask learnt which points move: in samples for the training images, a point is
  // static exactly when it is outside the scene's square (the tracks tell which)
  const TrackModel f = TrackModel::Load(cfg.out / "forecaster");
  const ModelConfig& c = cfg.model;
  const int g = c.grid, t = c.frames;
  int right = 0, all = 0;
  for (const dataset::SceneFiles& scene :
       dataset::SplitScenes(dataset::Manifest::Read(cfg.data), "train")) {
    const NpyArray truth = scene.ReadTracks();
    const float* tr = truth.Data<float>();
    const std::vector<float> s = f.Sample(scene.ReadImage(), 1, 3);
    for (int p = 0; p < g * g; ++p) {
      bool moves = false, sample_moves = false;
      for (int k = 1; k < t; ++k)
        for (int d = 0; d < 2; ++d) {
          const std::size_t at = (static_cast<std::size_t>(k) * g * g + p) * 2 + d;
          moves = moves || tr[at] != tr[p * 2 + d];
          sample_moves = sample_moves || s[at] != s[p * 2 + d];
        }
      right += moves == sample_moves;
      ++all;
    }
  }
  EXPECT_GT(right, 0.9 * all) << right << " of " << all << " points";
}

}  // namespace
}  // namespace ft::model
