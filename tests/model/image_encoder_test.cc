// The image encoder: token count and CNN stages from image_size, image_tokens and cnn_width;
// the tokens' row-major order; the frame-index embeddings; the frames' conversion to the
// network's input.
#include "model/image_encoder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "core/error.h"
#include "tests/model/tiny_model.h"
#include "tests/support/temp_tree.h"

namespace ft::model {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class ImageEncoderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    torch::set_num_threads(1);
    torch::manual_seed(5);
  }
};

ModelConfig Cnn(int image_size, int image_tokens, int cnn_width) {
  ModelConfig c = testing::TinyConfig();
  c.image_size = image_size;
  c.resolution = 128;
  c.grid = 8;
  c.image_tokens = image_tokens;
  c.cnn_width = cnn_width;
  return c;
}

// The output channels of the CNN's convolutions, in order.
std::vector<int64_t> ConvChannels(ImageEncoder& e) {
  std::vector<int64_t> out;
  for (const auto& p : e->named_parameters())
    if (p.key().rfind("cnn.", 0) == 0 && p.key().find(".weight") != std::string::npos)
      out.push_back(p.value().size(0));
  return out;
}

TEST_F(ImageEncoderTest, TokensAndStagesFollowImageSizeTokensAndCnnWidth) {
  struct Case {
    int image_size, image_tokens, cnn_width;
    std::vector<int64_t> channels;  // stem (4x4 and 3x3), two per stride-2 stage, 1x1 to width
  };
  const int w = 12;
  for (const Case& k : std::vector<Case>{
           {32, 8, 4, {4, 4, w}},                         // 32 / 4 = 8: the stem alone
           {32, 4, 4, {4, 4, 8, 8, w}},                   // one halving, channels doubled
           {64, 4, 4, {4, 4, 8, 8, 16, 16, w}},           // two: doubled twice
           {128, 4, 4, {4, 4, 8, 8, 16, 16, 16, 16, w}},  // three: capped at 4 cnn_width
           {128, 8, 32, {32, 32, 64, 64, 128, 128, w}},   // the shipped sizes
       }) {
    const ModelConfig c = Cnn(k.image_size, k.image_tokens, k.cnn_width);
    ASSERT_NO_THROW(Validate(c, "test"));
    ImageEncoder e(c, w, /*frames=*/1, fs::path());
    EXPECT_EQ(ConvChannels(e), k.channels) << k.image_size << " " << k.image_tokens;
    torch::NoGradGuard no_grad;
    const torch::Tensor tokens = e->forward(torch::zeros({2, 1, 3, k.image_size, k.image_size}));
    EXPECT_EQ(tokens.sizes().vec(), (std::vector<int64_t>{2, k.image_tokens * k.image_tokens, w}))
        << k.image_size << " " << k.image_tokens;
  }
}

TEST_F(ImageEncoderTest, TokensAreTheFeatureMapsCellsRowMajor) {
  // 32 px, 8 x 8 tokens: the 4x4 stem and one 3x3 convolution, so a pixel reaches the tokens
  // of its 4 x 4 cell and of the cells next to it
  const ModelConfig c = Cnn(32, 8, 4);
  ImageEncoder e(c, 8, 1, fs::path());
  torch::NoGradGuard no_grad;
  const torch::Tensor images = torch::rand({1, 1, 3, 32, 32}) * 2 - 1;
  const torch::Tensor tokens = e->forward(images);
  torch::Tensor changed_image = images.clone();
  changed_image[0][0].select(1, 0).select(1, 31).fill_(5.0);  // pixel (y 0, x 31), cell (0, 7)
  const torch::Tensor d = (e->forward(changed_image) - tokens).abs().amax(-1)[0];  // [64]
  std::set<int> changed;
  for (int i = 0; i < 64; ++i)
    if (d[i].item<double>() > 1e-6) changed.insert(i);
  // cells (0, 6), (0, 7), (1, 6), (1, 7)
  EXPECT_EQ(changed, (std::set<int>{6, 7, 14, 15}));
}

TEST_F(ImageEncoderTest, FramesDifferByTheirFrameEmbeddingAndRowsAreIndependent) {
  const ModelConfig c = Cnn(32, 4, 4);
  ImageEncoder e(c, 8, /*frames=*/2, fs::path());
  torch::NoGradGuard no_grad;
  const torch::Tensor frame = torch::rand({2, 1, 3, 32, 32}) * 2 - 1;
  const torch::Tensor two = e->forward(torch::cat({frame, frame}, 1));  // the same frame twice
  ASSERT_EQ(two.sizes().vec(), (std::vector<int64_t>{2, 2 * 16, 8}));
  const torch::Tensor emb = e->named_parameters()["frame_emb"];  // [1, 2, 1, W]
  const torch::Tensor step = (emb[0][1][0] - emb[0][0][0]).expand({2, 16, 8});
  EXPECT_TRUE(torch::allclose(two.narrow(1, 16, 16) - two.narrow(1, 0, 16), step, 1e-5, 1e-6));
  EXPECT_GT(step.abs().max().item<double>(), 0.0);
  // one frame of a two-frame encoder: the first frame's tokens
  const torch::Tensor one = e->forward(frame);
  EXPECT_EQ(one.sizes().vec(), (std::vector<int64_t>{2, 16, 8}));
  EXPECT_TRUE(torch::allclose(one, two.narrow(1, 0, 16), 1e-6, 1e-6));
  // scene 1 alone gives its row of the batch
  EXPECT_TRUE(torch::allclose(e->forward(frame.narrow(0, 1, 1)), one.narrow(0, 1, 1), 1e-5, 1e-6));
  EXPECT_THAT(
      [&] {
        e->forward(torch::zeros({1, 3, 3, 32, 32}));
      },
      ThrowsMessage<InternalError>(HasSubstr("frames 3 > 2")));
}

TEST_F(ImageEncoderTest, TheDifferenceInputIsFrameZeroAndFrameOneMinusFrameZeroAsOneImage) {
  ModelConfig c = Cnn(32, 4, 4);
  c.cond_frames = 2;
  c.frame_input = "difference";
  ImageEncoder e(c, 8, /*frames=*/2, fs::path());
  const auto params = e->named_parameters();
  EXPECT_EQ(params["cnn.0.weight"].size(1), 6);  // the stem's input channels
  EXPECT_EQ(params["frame_emb"].size(1), 1);     // one set of tokens
  torch::NoGradGuard no_grad;
  const torch::Tensor frames = torch::rand({2, 2, 3, 32, 32}) * 2 - 1;
  const torch::Tensor tokens = e->forward(frames);
  ASSERT_EQ(tokens.sizes().vec(), (std::vector<int64_t>{2, 16, 8}));
  // the same tokens by hand: the CNN on [frame 0, motion], cells row-major, plus the position
  // and frame embeddings
  auto cnn = e->named_children()["cnn"]->as<torch::nn::Sequential>();
  const auto by_hand = [&](const torch::Tensor& f0, const torch::Tensor& motion) {
    const torch::Tensor feat = cnn->forward(torch::cat({f0, motion}, 1)).flatten(2).transpose(1, 2);
    return feat + params["pos"][0] + params["frame_emb"][0][0];  // [2, 16, 8]
  };
  const torch::Tensor f0 = frames.select(1, 0);
  EXPECT_TRUE(torch::allclose(tokens, by_hand(f0, frames.select(1, 1) - f0), 1e-5, 1e-6));
  // frame 1 moves the tokens only through its difference from frame 0
  torch::Tensor still = frames.clone();
  still.select(1, 1).copy_(still.select(1, 0));
  const torch::Tensor still_tokens = e->forward(still);
  EXPECT_TRUE(torch::allclose(still_tokens, by_hand(f0, torch::zeros_like(f0)), 1e-5, 1e-6));
  EXPECT_GT((still_tokens - tokens).abs().max().item<double>(), 1e-4);
  EXPECT_THAT([&] { e->forward(frames.narrow(1, 0, 1)); },
              ThrowsMessage<InternalError>(HasSubstr("frames 1 != 2")));
  // the VAE's encoder (1 frame) of the same config keeps the 3-channel stem
  ImageEncoder vae_side(c, 8, /*frames=*/1, fs::path());
  EXPECT_EQ(vae_side->named_parameters()["cnn.0.weight"].size(1), 3);
}

TEST_F(ImageEncoderTest, AMissingTorchScriptEncoderIsAnInputErrorNamingIt) {
  ModelConfig c = testing::TinyConfig();
  c.torchscript_encoder = "no-such-encoder.pt";
  c.torchscript_channels = 4;
  c.torchscript_tokens = 2;
  const test_support::TempDir tmp("image_encoder_missing");
  const fs::path& dir = tmp.path();
  EXPECT_THAT([&] { ImageEncoder(c, 8, 1, dir); },
              ThrowsMessage<InputError>(HasSubstr("cannot load TorchScript encoder " +
                                                  (dir / "no-such-encoder.pt").string())));
}

TEST_F(ImageEncoderTest, FramesToTensorMapsBytesToMinusOneOneChannelsFirstAndAreaDownsamples) {
  // two 4 x 4 RGB frames, byte (y, x, ch) of frame f = 40 y + 10 x + ch + f
  const int r = 4;
  std::vector<std::vector<std::uint8_t>> frames(2, std::vector<std::uint8_t>(r * r * 3));
  for (int f = 0; f < 2; ++f)
    for (int y = 0; y < r; ++y)
      for (int x = 0; x < r; ++x)
        for (int ch = 0; ch < 3; ++ch) frames[f][(y * r + x) * 3 + ch] = 40 * y + 10 * x + ch + f;
  frames[1][0] = 255;  // frame 1, pixel (0, 0), red
  const std::vector<const std::uint8_t*> rgb = {frames[0].data(), frames[1].data()};
  const auto value = [&](int f, int y, int x, int ch) {
    return frames[f][(y * r + x) * 3 + ch] / 127.5 - 1.0;
  };

  const torch::Tensor full = FramesToTensor(rgb, r, r);
  ASSERT_EQ(full.sizes().vec(), (std::vector<int64_t>{1, 2, 3, r, r}));
  EXPECT_EQ(full[0][0][0][0][0].item<float>(), -1.0f);  // byte 0
  EXPECT_EQ(full[0][1][0][0][0].item<float>(), 1.0f);   // byte 255
  for (int f = 0; f < 2; ++f)
    for (int ch = 0; ch < 3; ++ch)
      for (int y = 0; y < r; ++y)
        for (int x = 0; x < r; ++x)
          EXPECT_NEAR(full[0][f][ch][y][x].item<double>(), value(f, y, x, ch), 1e-6);

  // 4 -> 2: each output pixel is the mean of its 2 x 2 block
  const torch::Tensor half = FramesToTensor(rgb, r, 2);
  ASSERT_EQ(half.sizes().vec(), (std::vector<int64_t>{1, 2, 3, 2, 2}));
  for (int f = 0; f < 2; ++f)
    for (int ch = 0; ch < 3; ++ch)
      for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
          const double want =
              (value(f, 2 * y, 2 * x, ch) + value(f, 2 * y, 2 * x + 1, ch) +
               value(f, 2 * y + 1, 2 * x, ch) + value(f, 2 * y + 1, 2 * x + 1, ch)) /
              4;
          EXPECT_NEAR(half[0][f][ch][y][x].item<double>(), want, 1e-6) << f << ch << y << x;
        }
}

}  // namespace
}  // namespace ft::model
