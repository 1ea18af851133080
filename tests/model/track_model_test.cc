// Inference API: shapes, determinism, checkpoint round trip, bad checkpoints.
#include "model/track_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"
#include "model/image_encoder.h"
#include "model/network.h"
#include "tests/model/tiny_model.h"
#include "tests/support/temp_tree.h"

namespace ft::model {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class TrackModelTest : public ::testing::TestWithParam<Variant> {
 protected:
  void SetUp() override {
    torch::manual_seed(3);
    TrackNet net(testing::TinyConfig(GetParam()), fs::path());
    // give the zero-initialised output layers some weight so samples depend on everything
    torch::NoGradGuard no_grad;
    for (auto& p : net->parameters()) p.add_(torch::randn_like(p) * 0.05);
    frame_ = Image8{32, 32, 3, std::vector<std::uint8_t>(32 * 32 * 3)};
    for (std::size_t i = 0; i < frame_.pixels.size(); ++i) frame_.pixels[i] = (i * 37) % 251;
    // centre the motion mask's logits on this frame, so that it gates about half the points
    const torch::Tensor logits = net->denoiser->MotionLogits(
        FramesToTensor({frame_.pixels.data()}, 32, 16), QueryGrid(net->config(), torch::kCPU));
    net->denoiser->named_parameters()["motion_mask.head.2.bias"].sub_(logits.median());
    SaveCheckpoint(dir_ / "ckpt", net, {{"note", "random weights"}});
  }

  const test_support::TempDir tmp_{"track_model_test"};
  const fs::path dir_ = tmp_.path();
  Image8 frame_;
};

TEST_P(TrackModelTest, SampleShapeAndRange) {
  const TrackModel f = TrackModel::Load(dir_ / "ckpt");
  EXPECT_EQ(f.variant(), GetParam());
  EXPECT_EQ(f.frames(), 4);
  EXPECT_EQ(f.grid(), 8);
  EXPECT_GT(f.NumParameters(), 1000);
  const std::vector<float> s = f.Sample(frame_, 5, 11);
  ASSERT_EQ(s.size(), 5u * 4 * 8 * 8 * 2);
  for (float v : s) ASSERT_TRUE(std::isfinite(v));
}

TEST_P(TrackModelTest, FixedSeedIsDeterministic) {
  const TrackModel f = TrackModel::Load(dir_ / "ckpt");
  const auto a = f.Sample(frame_, 3, 7);
  const auto b = f.Sample(frame_, 3, 7);
  EXPECT_EQ(a, b);
  const auto c = f.Sample(frame_, 3, 8);
  const std::size_t per = a.size() / 3;
  if (GetParam() == Variant::kRegression) {
    EXPECT_EQ(a, c);  // deterministic variant: seed-independent, K equal copies
    EXPECT_TRUE(std::equal(a.begin(), a.begin() + per, a.begin() + per));
  } else {
    EXPECT_NE(a, c);
    EXPECT_FALSE(std::equal(a.begin(), a.begin() + per, a.begin() + per));  // samples differ
  }
}

TEST_P(TrackModelTest, PointsTheMotionMaskGatesAreExactlyStaticInEverySample) {
  // the gate depends on the image only: a point is static (every frame exactly at its query
  // position) in all samples or in none; with these random weights some points are gated
  const TrackModel f = TrackModel::Load(dir_ / "ckpt");
  const int k = 4, t = 4, g = 8;
  const std::vector<float> s = f.Sample(frame_, k, 5);
  int gated = 0, moving = 0;
  for (int iy = 0; iy < g; ++iy)
    for (int ix = 0; ix < g; ++ix) {
      const float qx = 2.0f + 4.0f * ix, qy = 2.0f + 4.0f * iy;
      int static_samples = 0;
      for (int i = 0; i < k; ++i) {
        bool still = true;
        for (int f0 = 0; f0 < t; ++f0) {
          const float* p = &s[(((static_cast<std::size_t>(i) * t + f0) * g + iy) * g + ix) * 2];
          still = still && p[0] == qx && p[1] == qy;
        }
        static_samples += still;
      }
      ASSERT_TRUE(static_samples == 0 || static_samples == k) << "point " << iy << "," << ix;
      (static_samples == k ? gated : moving) += 1;
    }
  EXPECT_GT(gated, 0);
  EXPECT_GT(moving, 0);
}

TEST_P(TrackModelTest, ReconstructRoundTripsGivenFuturesOrRefusesWithoutAVae) {
  const TrackModel f = TrackModel::Load(dir_ / "ckpt");
  const int k = 3, t = 4, g = 8;
  // futures: the query grid drifting right by (i + 1) * f0 px
  std::vector<float> tracks(static_cast<std::size_t>(k) * t * g * g * 2);
  for (int i = 0; i < k; ++i)
    for (int f0 = 0; f0 < t; ++f0)
      for (int iy = 0; iy < g; ++iy)
        for (int ix = 0; ix < g; ++ix) {
          float* p = &tracks[(((static_cast<std::size_t>(i) * t + f0) * g + iy) * g + ix) * 2];
          p[0] = 2.0f + 4.0f * ix + (i + 1.0f) * f0;
          p[1] = 2.0f + 4.0f * iy;
        }
  if (GetParam() != Variant::kLatentFlow) {
    EXPECT_THAT([&] { f.Reconstruct({frame_}, tracks, k); },
                ThrowsMessage<InputError>(HasSubstr("only the forecaster has a VAE")));
    return;
  }
  const std::vector<float> r = f.Reconstruct({frame_}, tracks, k);
  ASSERT_EQ(r.size(), tracks.size());
  for (float v : r) ASSERT_TRUE(std::isfinite(v));
  EXPECT_EQ(r, f.Reconstruct({frame_}, tracks, k));  // the posterior mean: no randomness
  // different futures give different reconstructions, and the mask's static points stay put
  const std::size_t per = r.size() / k;
  EXPECT_FALSE(std::equal(r.begin(), r.begin() + per, r.begin() + per));
  const std::vector<float> s = f.Sample(frame_, 1, 5);
  int gated = 0;
  for (std::size_t j = 0; j < per; j += 2) {
    const std::size_t q = j % (static_cast<std::size_t>(g) * g * 2);  // frame 0 position
    const bool sample_static = s[j] == s[q] && s[j + 1] == s[q + 1];
    if (j >= static_cast<std::size_t>(g) * g * 2 && sample_static) {
      ++gated;
      EXPECT_EQ(r[j], s[q]);
      EXPECT_EQ(r[j + 1], s[q + 1]);
    }
  }
  EXPECT_GT(gated, 0);
  EXPECT_THAT([&] { f.Reconstruct({frame_}, std::vector<float>(7), 1); },
              ThrowsMessage<InputError>(HasSubstr("expected 1 futures")));
}

TEST(TrackModelLoadTest, CheckpointsWithoutMaskOrPointDecoderStillLoadAndSample) {
  // the first shipped checkpoints: linear patch decoder, no motion mask
  const test_support::TempDir tmp("track_model_old");
  const fs::path dir = tmp.path() / "ckpt";
  ModelConfig c = testing::TinyConfig();
  c.motion_mask_width = 0;
  c.point_decoder_width = 0;
  torch::manual_seed(4);
  TrackNet net(c, fs::path());
  SaveCheckpoint(dir, net, {{"note", "linear decoder"}});
  const TrackModel f = TrackModel::Load(dir);
  EXPECT_EQ(f.config().point_decoder_width, 0);
  Image8 frame{32, 32, 3, std::vector<std::uint8_t>(32 * 32 * 3, 90)};
  const std::vector<float> s = f.Sample(frame, 2, 1);
  ASSERT_EQ(s.size(), 2u * 4 * 8 * 8 * 2);
  for (float v : s) ASSERT_TRUE(std::isfinite(v));
}

TEST(PointDecoderTest, OneObjectsPointsMoveByOneAffineMap) {
  // with the point decoder, a point's motion is an affine map of its frame-0 position mixed
  // over cells; where every point takes the same cells (equal attention), a frame's motion is
  // one affine map, so the track matrix of all points has rank <= 3 (LRTL 0)
  ModelConfig c = testing::TinyConfig();
  torch::manual_seed(5);
  TrackNet net(c, fs::path());
  torch::NoGradGuard no_grad;
  for (auto& p : net->vae->parameters()) p.add_(torch::randn_like(p) * 0.05);
  net->vae->named_parameters()["point_query.weight"].zero_();  // equal attention for all points
  net->vae->named_parameters()["point_query.bias"].zero_();
  const torch::Tensor images = torch::rand({1, 1, 3, 16, 16}) * 2 - 1;
  const auto ctx = net->vae->ImageContext(images);
  const torch::Tensor z = torch::randn({1, 4, 4, 4});
  const torch::Tensor u =
      net->vae->Decode(z, QueryGrid(net->config(), torch::kCPU), ctx);  // [1, 4, 8, 8, 2]
  EXPECT_TRUE(
      torch::equal(u[0][0], QueryGrid(net->config(), torch::kCPU)));  // frame 0 is the query grid
  // rows: points, columns: x_0..x_3, y_0..y_3
  const torch::Tensor m =
      torch::cat({u[0].select(-1, 0).reshape({4, 64}).t(), u[0].select(-1, 1).reshape({4, 64}).t()},
                 1)
          .to(torch::kFloat64);
  const torch::Tensor sv = torch::linalg::svdvals(m, c10::nullopt);
  EXPECT_GT(sv[2].item<double>(), 1e-3);
  EXPECT_LT(sv[3].item<double>(), 1e-6 * sv[0].item<double>());
}

TEST(NoiseScaleTest, TheIntegrationStartsFromTheNoiseTimesTheScale) {
  // the same weights with noise_scale 2 sample from noise n what noise_scale 1 samples from
  // 2 n; the regression variant ignores the noise (no motion mask, so that every point moves)
  const test_support::TempDir tmp("track_model_noise_scale");
  for (Variant v : {Variant::kLatentFlow, Variant::kRawFlow, Variant::kRegression}) {
    ModelConfig c = testing::TinyConfig(v);
    c.motion_mask_width = 0;
    torch::manual_seed(6);
    TrackNet one(c, fs::path());
    c.noise_scale = 2.0;
    TrackNet two(c, fs::path());
    torch::NoGradGuard no_grad;
    for (auto& p : one->parameters()) p.add_(torch::randn_like(p) * 0.05);
    const fs::path weights = tmp.path() / (std::string(VariantName(v)) + ".pt");
    SaveModule(*one, weights);
    LoadModule(*two, weights);
    one->eval();
    two->eval();
    const torch::Tensor images = torch::rand({1, 1, 3, 16, 16}) * 2 - 1;
    const torch::Tensor noise = torch::randn(
        {3, c.frames, c.LatentGrid() * c.LatentGrid(), c.TokenChannels()}, torch::kFloat32);
    const torch::Tensor scaled = two->Sample(images, noise);
    EXPECT_TRUE(torch::allclose(scaled, one->Sample(images, noise * 2.0), 1e-5, 1e-6))
        << VariantName(v);
    EXPECT_EQ(v == Variant::kRegression, torch::equal(scaled, one->Sample(images, noise)))
        << VariantName(v);
  }
}

TEST_P(TrackModelTest, SaveLoadRoundTripGivesIdenticalSamples) {
  const TrackModel a = TrackModel::Load(dir_ / "ckpt");
  a.Save(dir_ / "copy");
  const TrackModel b = TrackModel::Load(dir_ / "copy");
  EXPECT_EQ(a.Sample(frame_, 4, 99), b.Sample(frame_, 4, 99));
  EXPECT_THAT(b.TrainingRecord(), HasSubstr("random weights"));
}

TEST_P(TrackModelTest, WrongFrameSizeIsAnInputError) {
  const TrackModel f = TrackModel::Load(dir_ / "ckpt");
  Image8 small{16, 16, 3, std::vector<std::uint8_t>(16 * 16 * 3)};
  EXPECT_THAT([&] { f.Sample(small, 2, 0); },
              ThrowsMessage<InputError>(HasSubstr("expects RGB 32x32")));
  EXPECT_THAT([&] { f.Sample(frame_, 0, 0); }, ThrowsMessage<InputError>(HasSubstr("k must")));
}

TEST_P(TrackModelTest, OtherGridOrFramesIsAClearError) {
  const TrackModel f = TrackModel::Load(dir_ / "ckpt");
  EXPECT_NO_THROW(f.CheckCompatible(4, 8, 8, 32));
  EXPECT_THAT([&] { f.CheckCompatible(24, 32, 32, 256); },
              ThrowsMessage<InputError>(HasSubstr("was trained for T=4, grid 8x8")));
}

TEST_P(TrackModelTest, CorruptedWeightsAreDetected) {
  {
    std::fstream w(dir_ / "ckpt" / "weights.pt", std::ios::in | std::ios::out | std::ios::binary);
    w.seekp(200);
    w.put('\x5a');
  }
  EXPECT_THAT([&] { TrackModel::Load(dir_ / "ckpt"); },
              ThrowsMessage<InputError>(HasSubstr("corrupted")));
}

TEST_P(TrackModelTest, ConfigOfAnotherGridDoesNotFitTheWeights) {
  // a config.json edited to another grid (checksum still matching) must not load silently
  Json j = Json::parse(ReadFile(dir_ / "ckpt" / "config.json"));
  j["model"]["grid"] = 16;
  j["model"]["grid_offset"] = 1.0;  // the query grid of 16 points on 32 px
  j["model"]["grid_stride"] = 2.0;
  WriteJsonFile(dir_ / "ckpt" / "config.json", j);
  EXPECT_THAT([&] { TrackModel::Load(dir_ / "ckpt"); },
              ThrowsMessage<InputError>(HasSubstr("another shape")));
}

TEST_P(TrackModelTest, TruncatedWeightsAreAnInputError) {
  // a truncated file whose checksum was updated: the archive itself is unreadable
  const std::string bytes = ReadFile(dir_ / "ckpt" / "weights.pt");
  WriteFileAtomic(dir_ / "ckpt" / "weights.pt", bytes.substr(0, bytes.size() / 2));
  Json j = Json::parse(ReadFile(dir_ / "ckpt" / "config.json"));
  j["weights"]["sha256"] = Sha256File(dir_ / "ckpt" / "weights.pt");
  WriteJsonFile(dir_ / "ckpt" / "config.json", j);
  EXPECT_THAT([&] { TrackModel::Load(dir_ / "ckpt"); },
              ThrowsMessage<InputError>(HasSubstr("not a readable weights file")));
}

INSTANTIATE_TEST_SUITE_P(Variants, TrackModelTest,
                         ::testing::Values(Variant::kLatentFlow, Variant::kRawFlow,
                                           Variant::kRegression),
                         [](const auto& info) {
                           std::string n = VariantName(info.param);
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

TEST(TrackModelLoadTest, MissingOrGarbageCheckpointIsAnInputError) {
  const test_support::TempDir tmp("track_model_bad");
  const fs::path dir = tmp.path() / "ckpt";
  EXPECT_THAT([&] { TrackModel::Load(dir); },
              ThrowsMessage<InputError>(HasSubstr("no config.json")));
  fs::create_directories(dir);
  WriteFileAtomic(dir / "config.json", std::string("{not json"));
  EXPECT_THAT([&] { TrackModel::Load(dir); }, ThrowsMessage<InputError>(HasSubstr("config.json")));
  WriteFileAtomic(dir / "config.json", std::string("{\"format\": \"something-else\"}"));
  EXPECT_THAT([&] { TrackModel::Load(dir); },
              ThrowsMessage<InputError>(HasSubstr("futuretracks-forecaster")));
}

}  // namespace
}  // namespace ft::model
