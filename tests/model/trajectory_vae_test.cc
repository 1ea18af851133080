// The trajectory VAE on its own: shapes, the posterior mean as a deterministic function of
// each future, the decoder's units (displacement_scale) and its gate.
#include "model/trajectory_vae.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "core/error.h"
#include "model/network.h"
#include "tests/model/tiny_model.h"

namespace ft::model {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using torch::indexing::Slice;

// The tiny config with the point decoder, or with the linear patch decoder.
ModelConfig Config(bool point_decoder) {
  ModelConfig c = testing::TinyConfig();
  if (!point_decoder) c.point_decoder_width = 0;
  return c;
}

class TrajectoryVaeTest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    torch::set_num_threads(1);
    torch::manual_seed(2);
    c_ = Config(GetParam());
    grid_ = QueryGrid(c_, torch::kCPU);
  }

  TrajectoryVae MakeVae(const ModelConfig& c, std::uint64_t seed = 4) {
    torch::manual_seed(seed);
    TrajectoryVae vae(c, fs::path());
    torch::NoGradGuard no_grad;
    for (auto& p : vae->parameters()) p.add_(torch::randn_like(p) * 0.05);
    vae->eval();
    return vae;
  }

  // Normalised tracks [n, T, G, G, 2] starting at the query grid.
  torch::Tensor Tracks(int n) const {
    torch::Tensor d = torch::randn({n, c_.frames, c_.grid, c_.grid, 2}) * 0.05;
    d.select(1, 0).zero_();
    return grid_ + d;
  }

  ModelConfig c_;
  torch::Tensor grid_;
};

TEST_P(TrajectoryVaeTest, EncodesToALatentPerFrameAndCellAndDecodesToTheGrid) {
  TrajectoryVae vae = MakeVae(c_);
  torch::NoGradGuard no_grad;
  const torch::Tensor images = torch::rand({2, 1, 3, c_.image_size, c_.image_size}) * 2 - 1;
  const auto ctx = vae->ImageContext(images);
  const auto [mean, logvar] = vae->Encode(Tracks(2), grid_, ctx);
  const std::vector<int64_t> latent = {2, c_.frames, c_.LatentGrid() * c_.LatentGrid(),
                                       c_.latent_channels};  // [2, 4, 4, 4]
  EXPECT_EQ(mean.sizes().vec(), latent);
  EXPECT_EQ(logvar.sizes().vec(), latent);
  const torch::Tensor u = vae->Decode(mean, grid_, ctx);
  EXPECT_EQ(u.sizes().vec(), (std::vector<int64_t>{2, c_.frames, c_.grid, c_.grid, 2}));
  EXPECT_TRUE(torch::isfinite(u).all().item<bool>());
  // the encoder's context alone cannot decode
  const auto enc_only = vae->ImageContext(images, /*for_decoding=*/false);
  EXPECT_TRUE(enc_only.decoder.empty());
  EXPECT_THAT([&] { vae->Decode(mean, grid_, enc_only); },
              ThrowsMessage<InternalError>(HasSubstr("ctx.decoder.empty()")));
}

TEST_P(TrajectoryVaeTest, PosteriorMeanIsAFunctionOfEachFutureAndItsImageAlone) {
  TrajectoryVae vae = MakeVae(c_);
  torch::NoGradGuard no_grad;
  const torch::Tensor images = torch::rand({2, 1, 3, c_.image_size, c_.image_size}) * 2 - 1;
  const torch::Tensor u = Tracks(2);
  const auto ctx = vae->ImageContext(images);
  const torch::Tensor mean = vae->Encode(u, grid_, ctx).first;
  // the same inputs give the same mean, and so the same reconstruction
  EXPECT_TRUE(torch::equal(vae->Encode(u, grid_, vae->ImageContext(images)).first, mean));
  EXPECT_TRUE(torch::equal(vae->Decode(mean, grid_, ctx), vae->Decode(mean, grid_, ctx)));
  // one scene per row: row 1 alone encodes as in the batch
  const auto ctx1 = vae->ImageContext(images.narrow(0, 1, 1));
  EXPECT_TRUE(torch::allclose(vae->Encode(u.narrow(0, 1, 1), grid_, ctx1).first,
                              mean.narrow(0, 1, 1), 1e-5, 1e-6));
  // two futures of one scene (N = 2, B = 1) do not see each other
  const torch::Tensor both = vae->Encode(u, grid_, ctx1).first;
  for (int i = 0; i < 2; ++i)
    EXPECT_TRUE(torch::allclose(both.narrow(0, i, 1),
                                vae->Encode(u.narrow(0, i, 1), grid_, ctx1).first, 1e-5, 1e-6))
        << i;
  // and nor do their decodings
  const torch::Tensor dec = vae->Decode(both, grid_, ctx1);
  for (int i = 0; i < 2; ++i)
    EXPECT_TRUE(torch::allclose(dec.narrow(0, i, 1), vae->Decode(both.narrow(0, i, 1), grid_, ctx1),
                                1e-5, 1e-6))
        << i;
  // the mean depends on the future and on the image
  EXPECT_FALSE(torch::allclose(both[0], both[1], 1e-3, 1e-4));
  EXPECT_FALSE(torch::allclose(vae->Encode(u.narrow(0, 0, 1), grid_, ctx1).first,
                               mean.narrow(0, 0, 1), 1e-3, 1e-4));
}

TEST_P(TrajectoryVaeTest, DecodedDisplacementsAreInUnitsOfTheDisplacementScale) {
  ModelConfig twice = c_;
  twice.displacement_scale = 2 * c_.displacement_scale;
  TrajectoryVae a = MakeVae(c_), b = MakeVae(twice);  // the same weights
  torch::NoGradGuard no_grad;
  const torch::Tensor images = torch::rand({1, 1, 3, c_.image_size, c_.image_size}) * 2 - 1;
  const torch::Tensor z = torch::randn({1, c_.frames, 4, c_.latent_channels});
  const torch::Tensor da = a->Decode(z, grid_, a->ImageContext(images)) - grid_;
  const torch::Tensor db = b->Decode(z, grid_, b->ImageContext(images)) - grid_;
  EXPECT_GT(da.abs().max().item<double>(), 1e-4);
  EXPECT_TRUE(torch::allclose(db, 2 * da, 1e-4, 1e-6));
}

TEST_P(TrajectoryVaeTest, GatedPointsDecodeExactlyToTheQueryGrid) {
  TrajectoryVae vae = MakeVae(c_);
  torch::NoGradGuard no_grad;
  const torch::Tensor images = torch::rand({1, 1, 3, c_.image_size, c_.image_size}) * 2 - 1;
  const auto ctx = vae->ImageContext(images);
  const torch::Tensor z = torch::randn({2, c_.frames, 4, c_.latent_channels});
  const torch::Tensor free = vae->Decode(z, grid_, ctx);
  // [1, 1, G, G, 1]: the left half of the grid static, broadcast over both samples
  torch::Tensor gate = torch::ones({1, 1, c_.grid, c_.grid, 1});
  gate.index_put_({Slice(), Slice(), Slice(), Slice(0, c_.grid / 2)}, 0.0);
  const torch::Tensor gated = vae->Decode(z, grid_, ctx, gate);
  const torch::Tensor left = gated.index({Slice(), Slice(), Slice(), Slice(0, c_.grid / 2)});
  EXPECT_TRUE(torch::equal(left, grid_.index({Slice(), Slice(0, c_.grid / 2)}).expand_as(left)));
  const auto right = [&](const torch::Tensor& t) {
    return t.index({Slice(), Slice(), Slice(), Slice(c_.grid / 2)});
  };
  EXPECT_TRUE(torch::equal(right(gated), right(free)));
  // the ungated points do move, after frame 0
  EXPECT_GT((right(free) - right(grid_.expand_as(free))).abs().max().item<double>(), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Decoders, TrajectoryVaeTest, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "PointDecoder" : "LinearDecoder";
                         });

}  // namespace
}  // namespace ft::model
