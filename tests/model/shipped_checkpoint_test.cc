// The checkpoints shipped in model/checkpoints: each loads through ShippedCheckpoint(), fits
// the dataset's defaults (256 px, T = 24, 32 x 32 grid), records its training, and samples
// finite tracks of the right shape, reproducibly for a fixed seed. The generative variants
// give distinct futures; regression gives one prediction K times.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/json_io.h"
#include "model/track_model.h"

namespace ft::model {
namespace {

class ShippedCheckpointTest : public ::testing::TestWithParam<Variant> {};

TEST_P(ShippedCheckpointTest, LoadsFitsTheDefaultsAndSamples) {
  const auto dir = ShippedCheckpoint(VariantName(GetParam()));
  ASSERT_TRUE(std::filesystem::is_regular_file(dir / "config.json")) << dir;
  const Json j = ReadJsonFile(dir / "config.json");
  ASSERT_TRUE(j.contains("training"));
  EXPECT_TRUE(j["training"].contains("command"));
  EXPECT_TRUE(j["training"].contains("git_commit"));
  EXPECT_TRUE(j["training"]["stage"].value("complete", false)) << "an unfinished training run";

  const TrackModel f = TrackModel::Load(dir);
  EXPECT_EQ(f.variant(), GetParam());
  EXPECT_EQ(f.resolution(), 256);
  EXPECT_EQ(f.frames(), 24);
  EXPECT_EQ(f.grid(), 32);
  f.CheckCompatible(24, 32, 32, 256);

  Image8 frame{256, 256, 3, std::vector<std::uint8_t>(256 * 256 * 3)};
  for (std::size_t i = 0; i < frame.pixels.size(); ++i) frame.pixels[i] = (i * 7919) % 253;
  const int k = 2;
  const std::vector<float> a = f.Sample(frame, k, 11);
  const std::vector<float> b = f.Sample(frame, k, 11);
  const std::size_t per = 24u * 32u * 32u * 2u;
  ASSERT_EQ(a.size(), k * per);
  EXPECT_EQ(a, b);
  for (float v : a) ASSERT_TRUE(std::isfinite(v));
  const bool same = std::equal(a.begin(), a.begin() + per, a.begin() + per);
  EXPECT_EQ(same, GetParam() == Variant::kRegression);
}

INSTANTIATE_TEST_SUITE_P(Variants, ShippedCheckpointTest,
                         ::testing::Values(Variant::kLatentFlow, Variant::kRegression,
                                           Variant::kRawFlow),
                         [](const auto& info) {
                           std::string n = VariantName(info.param);
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

}  // namespace
}  // namespace ft::model
