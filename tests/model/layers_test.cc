// The transformers' building blocks: RMSNorm, the time embedding's sinusoids, attention's
// symmetries and head layout, what a factorised block mixes, its modulation at
// initialisation, and the grid patchify.
#include "model/layers.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace ft::model {
namespace {

namespace F = torch::nn::functional;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class LayersTest : public ::testing::Test {
 protected:
  void SetUp() override {
    torch::set_num_threads(1);
    torch::manual_seed(7);
  }
};

// Adds noise to every parameter, so that zero- or constant-initialised ones matter.
void Perturb(torch::nn::Module& m, double scale = 0.3) {
  torch::NoGradGuard no_grad;
  for (auto& p : m.parameters()) p.add_(torch::randn_like(p) * scale);
}

torch::Tensor Param(torch::nn::Module& m, const std::string& name) {
  return m.named_parameters()[name];
}

// Largest absolute difference per token: [..., W] -> [...].
torch::Tensor TokenDiff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().amax(-1);
}

TEST_F(LayersTest, RmsNormDividesEachVectorByItsRms) {
  const torch::Tensor x = torch::tensor({{3.0f, 4.0f}, {-2.0f, -2.0f}});
  const double rms = std::sqrt(12.5);
  const torch::Tensor want = torch::tensor({{3 / rms, 4 / rms}, {-1.0, -1.0}}).to(torch::kFloat32);
  EXPECT_TRUE(torch::allclose(RmsNorm(x), want, 1e-5, 1e-6));
  // scale-invariant, and the output has unit RMS
  const torch::Tensor r = torch::randn({5, 16});
  EXPECT_TRUE(torch::allclose(RmsNorm(r * 7.5), RmsNorm(r), 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(RmsNorm(r).pow(2).mean(-1), torch::ones({5}), 1e-5, 1e-5));
}

TEST_F(LayersTest, TimeEmbeddingUsesCosAndSinOf1000tAtGeometricFrequencies) {
  // width 8 = 2 F with F = 4: with identity linear layers the output is silu(emb)
  TimeEmbedding te(8, 4);
  {
    torch::NoGradGuard no_grad;
    for (const char* fc : {"fc1", "fc2"}) {
      Param(*te, std::string(fc) + ".weight").copy_(torch::eye(8));
      Param(*te, std::string(fc) + ".bias").zero_();
    }
  }
  const std::vector<double> ts = {0.0, 1e-3, 0.5, 0.0371};
  const torch::Tensor out = te->forward(torch::tensor(ts).to(torch::kFloat32));
  ASSERT_EQ(out.sizes().vec(), (std::vector<int64_t>{4, 8}));
  const auto silu = [](double v) { return v / (1 + std::exp(-v)); };
  for (std::size_t n = 0; n < ts.size(); ++n)
    for (int i = 0; i < 4; ++i) {
      // frequency 10000^(-i/4): 1, 0.1, 0.01, 0.001
      const double arg = 1000 * ts[n] * std::pow(10.0, -i);
      EXPECT_NEAR(out[n][i].item<double>(), silu(std::cos(arg)), 1e-4) << n << " " << i;
      EXPECT_NEAR(out[n][4 + i].item<double>(), silu(std::sin(arg)), 1e-4) << n << " " << i;
    }
}

TEST_F(LayersTest, SelfAttentionIsEquivariantToTokenOrderAndKeepsBatchesApart) {
  Attention a(8, 2, /*cross=*/false);
  Perturb(*a);
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({2, 5, 8});
  const torch::Tensor perm = torch::tensor({3, 0, 4, 1, 2}, torch::kLong);
  const torch::Tensor y = a->SelfAttend(x);
  ASSERT_EQ(y.sizes(), x.sizes());
  EXPECT_TRUE(
      torch::allclose(a->SelfAttend(x.index_select(1, perm)), y.index_select(1, perm), 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(a->SelfAttend(x.narrow(0, 1, 1)), y.narrow(0, 1, 1), 1e-5, 1e-6));
  // the tokens interact: changing one changes the others' outputs
  torch::Tensor x2 = x.clone();
  x2[0][0].add_(1.0);
  EXPECT_GT(TokenDiff(a->SelfAttend(x2), y)[0][4].item<double>(), 1e-4);
}

// With a zero query gain every score is 0, the attention is uniform, and every token's output
// is out(mean of the values): a check of the q/k/v split and the heads' layout.
TEST_F(LayersTest, UniformAttentionGivesEveryTokenTheMeanOfTheValues) {
  const int w = 8;
  Attention self(w, 2, /*cross=*/false), cross(w, 2, /*cross=*/true);
  Perturb(*self);
  Perturb(*cross);
  torch::NoGradGuard no_grad;
  Param(*self, "q_gain").zero_();
  Param(*cross, "q_gain").zero_();
  const auto out = [](torch::nn::Module& m, const torch::Tensor& v) {
    return F::linear(v, Param(m, "out.weight"), Param(m, "out.bias"));
  };

  const torch::Tensor x = torch::randn({2, 5, w});
  // the values are the third part of qkv
  const torch::Tensor v_self = F::linear(x.mean(1), Param(*self, "qkv.weight").narrow(0, 2 * w, w),
                                         Param(*self, "qkv.bias").narrow(0, 2 * w, w));
  const torch::Tensor want_self = out(*self, v_self).unsqueeze(1).expand({2, 5, w});
  EXPECT_TRUE(torch::allclose(self->SelfAttend(x), want_self, 1e-5, 1e-5));

  // cross: the values are the second part of kv, from the image tokens
  const torch::Tensor img = torch::randn({2, 6, w});
  const torch::Tensor v_cross = F::linear(img.mean(1), Param(*cross, "kv.weight").narrow(0, w, w),
                                          Param(*cross, "kv.bias").narrow(0, w, w));
  const torch::Tensor want_cross = out(*cross, v_cross).unsqueeze(1).expand({2, 5, w});
  EXPECT_TRUE(
      torch::allclose(cross->CrossAttend(x, cross->ImageKeysValues(img)), want_cross, 1e-5, 1e-5));
}

TEST_F(LayersTest, CrossAttentionIgnoresImageTokenOrderAndKeepsScenesApart) {
  Attention a(8, 2, /*cross=*/true);
  Perturb(*a);
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({2, 5, 8});
  const torch::Tensor img = torch::randn({2, 6, 8});
  const ImageKv kv = a->ImageKeysValues(img);
  ASSERT_EQ(kv.k.sizes().vec(), (std::vector<int64_t>{2, 2, 6, 4}));
  ASSERT_EQ(kv.v.sizes().vec(), (std::vector<int64_t>{2, 2, 6, 4}));
  const torch::Tensor y = a->CrossAttend(x, kv);
  ASSERT_EQ(y.sizes(), x.sizes());
  // a set of image tokens: their order does not matter
  const torch::Tensor perm = torch::tensor({5, 2, 0, 1, 4, 3}, torch::kLong);
  EXPECT_TRUE(torch::allclose(a->CrossAttend(x, a->ImageKeysValues(img.index_select(1, perm))), y,
                              1e-5, 1e-6));
  // each query on its own: permuting the queries permutes the outputs, and one query's output
  // does not depend on the others
  const torch::Tensor qperm = torch::tensor({4, 2, 0, 3, 1}, torch::kLong);
  EXPECT_TRUE(torch::allclose(a->CrossAttend(x.index_select(1, qperm), kv),
                              y.index_select(1, qperm), 1e-5, 1e-6));
  torch::Tensor x2 = x.clone();
  x2[0][0].add_(1.0);
  const torch::Tensor d = TokenDiff(a->CrossAttend(x2, kv), y);
  EXPECT_GT(d[0][0].item<double>(), 1e-4);
  EXPECT_LT(d.flatten().narrow(0, 1, 9).max().item<double>(), 1e-6);
  // scene 0's queries see scene 0's image only
  torch::Tensor img2 = img.clone();
  img2[1].add_(1.0);
  const torch::Tensor d2 = TokenDiff(a->CrossAttend(x, a->ImageKeysValues(img2)), y);
  EXPECT_LT(d2[0].max().item<double>(), 1e-6);
  EXPECT_GT(d2[1].min().item<double>(), 1e-5);
}

// Which tokens of a [1, T, S, W] block output change when input token (t = 0, s = 0) does.
torch::Tensor ChangedBy00(SpatioTemporalBlock& block, int t, int s, int w) {
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({1, t, s, w});
  const ImageKv kv = block->ImageKeysValues(torch::randn({1, 5, w}));
  torch::Tensor x2 = x.clone();
  x2[0][0][0].add_(1.0);
  const torch::Tensor d =
      TokenDiff(block->forward(x2, torch::Tensor(), kv), block->forward(x, torch::Tensor(), kv))[0];
  EXPECT_GT(d.max().item<double>(), 1e-4);
  return d > 1e-6;  // [T, S]
}

TEST_F(LayersTest, SpatialBlockMixesCellsOfAFrameTemporalBlockFramesOfACell) {
  const int t = 3, s = 4, w = 8;
  SpatioTemporalBlock spatial(w, 2, 2, /*temporal=*/false, /*adaptive=*/false);
  SpatioTemporalBlock temporal(w, 2, 2, /*temporal=*/true, /*adaptive=*/false);
  Perturb(*spatial);
  Perturb(*temporal);
  torch::Tensor frame0 = torch::zeros({t, s}, torch::kBool), cell0 = frame0.clone();
  frame0.select(0, 0).fill_(true);
  cell0.select(1, 0).fill_(true);
  EXPECT_TRUE(torch::equal(ChangedBy00(spatial, t, s, w), frame0));
  EXPECT_TRUE(torch::equal(ChangedBy00(temporal, t, s, w), cell0));
}

TEST_F(LayersTest, BlockWithZeroGatesIsTheIdentity) {
  // constants: (shift, scale, gate) x (self, cross, mlp); the gates are rows 2, 5 and 8
  SpatioTemporalBlock block(8, 2, 2, /*temporal=*/false, /*adaptive=*/false);
  Perturb(*block);
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({2, 3, 4, 8});
  const ImageKv kv = block->ImageKeysValues(torch::randn({1, 5, 8}));
  EXPECT_FALSE(torch::equal(block->forward(x, torch::Tensor(), kv), x));
  torch::Tensor constants = Param(*block, "constants");
  for (int g : {2, 5, 8}) constants[0][g].zero_();
  EXPECT_TRUE(torch::equal(block->forward(x, torch::Tensor(), kv), x));
}

TEST_F(LayersTest, AdaptiveBlockStartsAsTheConstantOneWhateverTheCondition) {
  const int w = 8;
  // the same seed gives both blocks the same attention and MLP weights (registered first)
  torch::manual_seed(11);
  SpatioTemporalBlock adaptive(w, 2, 2, /*temporal=*/true, /*adaptive=*/true);
  torch::manual_seed(11);
  SpatioTemporalBlock constant(w, 2, 2, /*temporal=*/true, /*adaptive=*/false);
  torch::NoGradGuard no_grad;
  // initial modulation: shifts and scales 0, gates 0.1
  torch::Tensor want = torch::zeros({9, w});
  for (int g : {2, 5, 8}) want[g].fill_(0.1);
  EXPECT_TRUE(torch::equal(Param(*constant, "constants")[0], want));
  EXPECT_TRUE(torch::equal(Param(*adaptive, "modulation.bias").view({9, w}), want));
  EXPECT_EQ(Param(*adaptive, "modulation.weight").abs().max().item<double>(), 0.0);

  const torch::Tensor x = torch::randn({2, 3, 4, w});
  const torch::Tensor img = torch::randn({1, 5, w});
  const torch::Tensor y0 = constant->forward(x, torch::Tensor(), constant->ImageKeysValues(img));
  const ImageKv kv = adaptive->ImageKeysValues(img);
  const torch::Tensor cond = torch::randn({2, w});
  EXPECT_TRUE(torch::allclose(adaptive->forward(x, cond, kv), y0, 1e-6, 1e-6));
  EXPECT_TRUE(torch::allclose(adaptive->forward(x, cond * 5, kv), y0, 1e-6, 1e-6));
  // once the modulation has weights, each sample is modulated by its own condition
  Param(*adaptive, "modulation.weight").normal_(0, 0.2);
  const torch::Tensor y = adaptive->forward(x, cond, kv);
  EXPECT_GT((y - y0).abs().max().item<double>(), 1e-4);
  torch::Tensor cond2 = cond.clone();
  cond2[1].add_(1.0);
  const torch::Tensor y2 = adaptive->forward(x, cond2, kv);
  EXPECT_TRUE(torch::allclose(y2[0], y[0], 1e-6, 1e-6));
  EXPECT_GT((y2[1] - y[1]).abs().max().item<double>(), 1e-4);
}

TEST_F(LayersTest, BlockSamplesAttendToTheirOwnScenesImage) {
  // N = 4 samples of B = 2 scenes: samples 0, 1 of scene 0, samples 2, 3 of scene 1
  SpatioTemporalBlock block(8, 2, 2, /*temporal=*/false, /*adaptive=*/false);
  Perturb(*block);
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({4, 2, 3, 8});
  const torch::Tensor img = torch::randn({2, 5, 8});
  const torch::Tensor y = block->forward(x, torch::Tensor(), block->ImageKeysValues(img));
  torch::Tensor img2 = img.clone();
  img2[1].add_(1.0);
  const torch::Tensor d =
      TokenDiff(block->forward(x, torch::Tensor(), block->ImageKeysValues(img2)), y)
          .flatten(1)
          .amax(1);  // per sample
  EXPECT_LT(d[0].item<double>(), 1e-6);
  EXPECT_LT(d[1].item<double>(), 1e-6);
  EXPECT_GT(d[2].item<double>(), 1e-5);
  EXPECT_GT(d[3].item<double>(), 1e-5);
  EXPECT_THAT(
      [&] { block->forward(x.narrow(0, 0, 3), torch::Tensor(), block->ImageKeysValues(img)); },
      ThrowsMessage<InternalError>(HasSubstr("samples 3 not a multiple of scenes 2")));
}

TEST_F(LayersTest, TransformerStartsSpatialAlternatesAndNormalisesItsOutput) {
  const int t = 3, s = 4, w = 8;
  torch::NoGradGuard no_grad;
  const torch::Tensor img = torch::randn({1, 5, w});
  const torch::Tensor x = torch::randn({2, t, s, w});
  torch::Tensor x2 = x.clone();
  x2[0][0][0].add_(1.0);
  for (int blocks : {1, 2}) {
    SpatioTemporalTransformer net(w, 2, blocks, 2, t, s, /*adaptive=*/false);
    Perturb(*net);
    const std::vector<ImageKv> kv = net->ImageKeysValues(img.expand({2, 5, w}));
    ASSERT_EQ(kv.size(), static_cast<std::size_t>(blocks));
    const torch::Tensor y = net->forward(x, torch::Tensor(), kv);
    ASSERT_EQ(y.sizes(), x.sizes());
    EXPECT_TRUE(torch::allclose(y.pow(2).mean(-1), torch::ones({2, t, s}), 1e-4, 1e-4));
    // one (spatial) block reaches the cells of the changed token's frame; two reach every token
    const torch::Tensor changed = TokenDiff(net->forward(x2, torch::Tensor(), kv), y)[0] > 1e-6;
    if (blocks == 1)
      EXPECT_TRUE(torch::equal(changed.any(1), torch::tensor({1, 0, 0}).to(torch::kBool)));
    else
      EXPECT_TRUE(changed.all().item<bool>());
    EXPECT_THAT([&] { net->forward(x, torch::Tensor(), {}); },
                ThrowsMessage<InternalError>(HasSubstr("kv.size()")));
  }
}

TEST_F(LayersTest, PatchifyGroupsEachPatchsPointsRowMajorAndUnpatchifyInvertsIt) {
  // [N, T, G, G, C] = [2, 3, 4, 4, 2], r = 2: 4 tokens of 2 * 2 * 2 channels per frame
  const int n = 2, t = 3, g = 4, c = 2, r = 2, gl = g / r;
  const torch::Tensor x = torch::arange(n * t * g * g * c, torch::kFloat32).view({n, t, g, g, c});
  const torch::Tensor tokens = PatchifyGrid(x, r);
  ASSERT_EQ(tokens.sizes().vec(), (std::vector<int64_t>{n, t, gl * gl, r * r * c}));
  auto xa = x.accessor<float, 5>();
  auto ta = tokens.accessor<float, 4>();
  for (int in = 0; in < n; ++in)
    for (int it = 0; it < t; ++it)
      for (int cy = 0; cy < gl; ++cy)
        for (int cx = 0; cx < gl; ++cx)
          for (int py = 0; py < r; ++py)
            for (int px = 0; px < r; ++px)
              for (int ic = 0; ic < c; ++ic)
                ASSERT_EQ(ta[in][it][cy * gl + cx][(py * r + px) * c + ic],
                          xa[in][it][cy * r + py][cx * r + px][ic]);
  EXPECT_TRUE(torch::equal(UnpatchifyGrid(tokens, r, g, c), x));
}

}  // namespace
}  // namespace ft::model
