// The checkpoints shipped in model/checkpoints, one per name of model/shipped_models.h: each
// loads through ShippedCheckpoint(), holds the model its name stands for (variant, conditioning
// frames), fits the dataset's defaults (256 px, T = 24, 32 x 32 grid), records its training on
// data of this generator version, and samples finite tracks of the right shape, reproducibly for
// a fixed seed. The generative variants give distinct futures; regression gives one prediction
// K times.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/json_io.h"
#include "core/version.h"
#include "model/track_model.h"

namespace ft::model {

// the test names show the shipped name
void PrintTo(const ShippedModel& m, std::ostream* os) { *os << m.name; }

namespace {

class ShippedCheckpointTest : public ::testing::TestWithParam<ShippedModel> {};

TEST_P(ShippedCheckpointTest, LoadsFitsTheDefaultsAndSamples) {
  const ShippedModel& shipped = GetParam();
  const auto dir = ShippedCheckpoint(shipped.name);
  ASSERT_TRUE(std::filesystem::is_regular_file(dir / "config.json")) << dir;
  const Json j = ReadJsonFile(dir / "config.json");
  ASSERT_TRUE(j.contains("training"));
  EXPECT_TRUE(j["training"].contains("command"));
  EXPECT_TRUE(j["training"].contains("git_commit"));
  EXPECT_TRUE(j["training"]["stage"].value("complete", false)) << "an unfinished training run";
  // trained on data of this generator version, at the dataset's defaults
  const TrackModel f = TrackModel::Load(dir);
  EXPECT_TRUE(f.TrainedOn().recorded);
  EXPECT_EQ(f.TrainedOn().generator_version, kVersion);
  EXPECT_EQ(f.variant(), shipped.variant);
  EXPECT_EQ(f.cond_frames(), shipped.cond_frames);
  EXPECT_EQ(f.resolution(), 256);
  EXPECT_EQ(f.frames(), 24);
  EXPECT_EQ(f.grid(), 32);
  f.CheckCompatible(24, 32, 32, 256);

  std::vector<Image8> frames;
  for (int n = 0; n < shipped.cond_frames; ++n) {
    Image8 frame{256, 256, 3, std::vector<std::uint8_t>(256 * 256 * 3)};
    for (std::size_t i = 0; i < frame.pixels.size(); ++i)
      frame.pixels[i] = static_cast<std::uint8_t>((i * 7919 + n * 31) % 253);
    frames.push_back(std::move(frame));
  }
  const int k = 2;
  const std::vector<float> a = f.Sample(frames, k, 11);
  const std::vector<float> b = f.Sample(frames, k, 11);
  const std::size_t per = 24u * 32u * 32u * 2u;
  ASSERT_EQ(a.size(), k * per);
  EXPECT_EQ(a, b);
  for (float v : a) ASSERT_TRUE(std::isfinite(v));
  const bool same = std::equal(a.begin(), a.begin() + per, a.begin() + per);
  EXPECT_EQ(same, shipped.variant == Variant::kRegression);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedCheckpointTest, ::testing::ValuesIn(ShippedModels()),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

}  // namespace
}  // namespace ft::model
