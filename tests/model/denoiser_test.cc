// The denoiser on its own: its zero output at initialisation, its shapes per variant, and
// what it is conditioned on (each sample's t, its scene's image, the conditioning frames).
#include "model/denoiser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "core/error.h"
#include "model/network.h"
#include "tests/model/tiny_model.h"

namespace ft::model {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class DenoiserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    torch::set_num_threads(1);
    torch::manual_seed(3);
  }
  // A denoiser whose zero-initialised layers have been given weights.
  static Denoiser Perturbed(const ModelConfig& c) {
    Denoiser d(c, fs::path());
    torch::NoGradGuard no_grad;
    for (auto& p : d->parameters()) p.add_(torch::randn_like(p) * 0.05);
    return d;
  }
  static torch::Tensor Images(int b, int f, const ModelConfig& c) {
    return torch::rand({b, f, 3, c.image_size, c.image_size}) * 2 - 1;
  }
  static torch::Tensor Tokens(int n, const ModelConfig& c) {
    return torch::randn({n, c.frames, c.LatentGrid() * c.LatentGrid(), c.TokenChannels()});
  }
  // |output on images edited by `edit` - output on `images`|, elementwise
  static torch::Tensor OutputChange(Denoiser& d, const torch::Tensor& x, const torch::Tensor& t,
                                    const torch::Tensor& images,
                                    const std::function<void(torch::Tensor&)>& edit) {
    const torch::Tensor y = d->forward(x, t, d->ImageContext(images));
    torch::Tensor other = images.clone();
    edit(other);
    return (d->forward(x, t, d->ImageContext(other)) - y).abs();
  }
};

TEST_F(DenoiserTest, StartsAtExactlyZeroWithOneOutputPerTokenChannel) {
  for (Variant v : {Variant::kLatentFlow, Variant::kRawFlow, Variant::kRegression}) {
    const ModelConfig c = testing::TinyConfig(v);
    Denoiser d(c, fs::path());
    torch::NoGradGuard no_grad;
    const auto kv = d->ImageContext(Images(1, 1, c));
    EXPECT_EQ(kv.size(), static_cast<std::size_t>(c.denoiser.blocks));
    const torch::Tensor x = Tokens(3, c);
    const torch::Tensor y = d->forward(x, torch::rand({3}), kv);
    // channels: the latent's D, or a patch's r * r * 2 displacements
    EXPECT_EQ(y.sizes().vec(), (std::vector<int64_t>{3, 4, 4, v == Variant::kLatentFlow ? 4 : 32}))
        << VariantName(v);
    EXPECT_EQ(y.sizes(), x.sizes());
    EXPECT_EQ(y.abs().max().item<double>(), 0.0) << VariantName(v);
  }
}

TEST_F(DenoiserTest, EachSampleIsConditionedOnItsOwnTime) {
  const ModelConfig c = testing::TinyConfig();
  Denoiser d = Perturbed(c);
  torch::NoGradGuard no_grad;
  const auto kv = d->ImageContext(Images(1, 1, c));
  const torch::Tensor x = Tokens(1, c).expand({2, -1, -1, -1}).contiguous();  // two equal rows
  const torch::Tensor same_t = torch::tensor({0.3f, 0.3f});
  const torch::Tensor y = d->forward(x, same_t, kv);
  // the same inputs, the same output
  EXPECT_TRUE(torch::equal(d->forward(x, same_t, kv), y));
  EXPECT_TRUE(torch::allclose(y[0], y[1], 1e-6, 1e-6));
  // another t for sample 1 changes sample 1 only
  const torch::Tensor y2 = d->forward(x, torch::tensor({0.3f, 0.7f}), kv);
  EXPECT_TRUE(torch::allclose(y2[0], y[0], 1e-6, 1e-6));
  EXPECT_GT((y2[1] - y[1]).abs().max().item<double>(), 1e-4);
  // t = 0 and t = 1, the ends of the path, are told apart too
  const torch::Tensor ends = d->forward(x, torch::tensor({0.0f, 1.0f}), kv);
  EXPECT_GT((ends[0] - ends[1]).abs().max().item<double>(), 1e-4);
}

TEST_F(DenoiserTest, SamplesSeeTheirOwnScenesImage) {
  // N = 4 samples of B = 2 scenes (rows 0, 1 of scene 0; rows 2, 3 of scene 1)
  const ModelConfig c = testing::TinyConfig();
  Denoiser d = Perturbed(c);
  torch::NoGradGuard no_grad;
  const torch::Tensor images = Images(2, 1, c);
  const torch::Tensor x = Tokens(4, c);
  const torch::Tensor t = torch::rand({4});
  const torch::Tensor diff =
      OutputChange(d, x, t, images, [](torch::Tensor& im) { im[1].uniform_(-1, 1); })
          .flatten(1)
          .amax(1);
  EXPECT_LT(diff[0].item<double>(), 1e-6);
  EXPECT_LT(diff[1].item<double>(), 1e-6);
  EXPECT_GT(diff[2].item<double>(), 1e-5);
  EXPECT_GT(diff[3].item<double>(), 1e-5);
}

TEST_F(DenoiserTest, TwoConditioningFramesAreBothSeenAndNoMoreAreAccepted) {
  for (const std::string input : {"tokens", "difference"}) {
    SCOPED_TRACE(input);
    ModelConfig c = testing::TinyConfig();
    c.cond_frames = 2;
    c.frame_input = input;
    Denoiser d = Perturbed(c);
    torch::NoGradGuard no_grad;
    const torch::Tensor images = Images(1, 2, c);
    const torch::Tensor x = Tokens(1, c);
    const torch::Tensor t = torch::tensor({0.5f});
    const auto another_frame_1 = [](torch::Tensor& im) { im.select(1, 1).uniform_(-1, 1); };
    EXPECT_GT(OutputChange(d, x, t, images, another_frame_1).max().item<double>(), 1e-5);
    EXPECT_THAT([&] { d->ImageContext(Images(1, 3, c)); },
                ThrowsMessage<InternalError>(
                    HasSubstr(input == "tokens" ? "frames 3 > 2" : "frames 3 != 2")));
  }
}

TEST_F(DenoiserTest, MotionLogitsPerQueryPointOnlyWithAMask) {
  ModelConfig c = testing::TinyConfig();
  const torch::Tensor grid = QueryGrid(c, torch::kCPU);
  torch::NoGradGuard no_grad;
  Denoiser with(c, fs::path());
  EXPECT_EQ(with->MotionLogits(Images(2, 1, c), grid).sizes().vec(),
            (std::vector<int64_t>{2, c.grid, c.grid}));
  c.motion_mask_width = 0;
  Denoiser without(c, fs::path());
  EXPECT_FALSE(without->MotionLogits(Images(2, 1, c), grid).defined());
  EXPECT_LT(CountParameters(*without), CountParameters(*with));
}

}  // namespace
}  // namespace ft::model
