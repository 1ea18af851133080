// The motion mask: its training target (which points move), the gate (p above the cut moves,
// every other point is exactly static), and the pixel-aligned features it samples at the
// query points.
#include "model/motion_mask.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"
#include "model/network.h"
#include "tests/model/tiny_model.h"

namespace ft::model {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using torch::indexing::Slice;

class MotionMaskTest : public ::testing::Test {
 protected:
  void SetUp() override {
    torch::set_num_threads(1);
    torch::manual_seed(1);
  }
};

// The normalised grid [G, G, 2] (x, y) of G points per side at the centres of G equal cells.
torch::Tensor CentresGrid(int g) {
  const torch::Tensor c = (torch::arange(g, torch::kFloat32) + 0.5) * (2.0 / g) - 1.0;
  return torch::stack({c.view({1, g}).expand({g, g}), c.view({g, 1}).expand({g, g})}, -1);
}

TEST_F(MotionMaskTest, MovingPointsAndGate) {
  // u [1, T=3, 1, 2, 2]: point 0 never moves (0.0 exactly), point 1 moves in frame 2 only
  torch::Tensor u = torch::zeros({1, 3, 1, 2, 2});
  u.index_put_({0, Slice(), 0, 0, 0}, 0.25);
  u.index_put_({0, 2, 0, 1, 1}, 0.5);
  EXPECT_TRUE(torch::equal(MovingPoints(u), torch::tensor({{{0.0f, 1.0f}}})));
  torch::Tensor gate = GateFromLogits(torch::tensor({{{-0.1f, 0.1f}}}));
  EXPECT_EQ(gate.sizes().vec(), (std::vector<int64_t>{1, 1, 1, 2, 1}));
  EXPECT_TRUE(torch::equal(gate.flatten(), torch::tensor({0.0f, 1.0f})));
  // threshold 0.25: logit(0.25) = -1.0986; -1.0 passes, -1.2 does not
  torch::Tensor low = GateFromLogits(torch::tensor({{{-1.2f, -1.0f}}}), 0.25);
  EXPECT_TRUE(torch::equal(low.flatten(), torch::tensor({0.0f, 1.0f})));
  EXPECT_TRUE(torch::equal(GateFromLogits(torch::tensor({{{-1.0f, 0.1f}}}), 0.5).flatten(),
                           torch::tensor({0.0f, 1.0f})));
}

TEST_F(MotionMaskTest, APointMovesWhenItLeavesItsFrameZeroPositionByMoreThan1e5) {
  // u [2, T=3, 1, 4, 2] around frame-0 positions that are not the query grid
  torch::Tensor u = torch::full({2, 3, 1, 4, 2}, 0.5f);
  u.index_put_({Slice(), Slice(), 0, 3, 0}, -0.7f);  // point 3 sits elsewhere, still
  u.index_put_({0, 1, 0, 0, 1}, 0.5f + 2e-5f);       // row 0: point 0 moves 2e-5 in y
  u.index_put_({0, 2, 0, 1, 0}, 0.5f + 5e-6f);       // point 1 by 5e-6 in x: static
  u.index_put_({0, 2, 0, 2, 0}, 0.5f - 0.3f);        // point 2 back by 0.3 in the last frame
  u.index_put_({1, 1, 0, 3, 1}, 0.9f);               // row 1: point 3 only
  const torch::Tensor m = MovingPoints(u);
  ASSERT_EQ(m.sizes().vec(), (std::vector<int64_t>{2, 1, 4}));
  EXPECT_EQ(m.dtype(), torch::kFloat32);
  EXPECT_TRUE(
      torch::equal(m, torch::tensor({{{1.0f, 0.0f, 1.0f, 0.0f}}, {{0.0f, 0.0f, 0.0f, 1.0f}}})));
}

TEST_F(MotionMaskTest, GatedPointsAreExactlyStaticInEveryFrame) {
  // p = sigmoid(logit) against the shipped forecaster's cut 0.3: logit(0.3) = -0.8473
  const torch::Tensor logits = torch::tensor({{{-0.86f, -0.83f}, {-5.0f, 3.0f}}});  // [1, 2, 2]
  const torch::Tensor gate = GateFromLogits(logits, 0.3);
  ASSERT_EQ(gate.sizes().vec(), (std::vector<int64_t>{1, 1, 2, 2, 1}));
  EXPECT_TRUE(torch::equal(gate.flatten(), torch::tensor({0.0f, 1.0f, 0.0f, 1.0f})));
  // applied as the sampler and the decoder apply it: grid + displacement * gate
  const torch::Tensor grid = CentresGrid(2);
  const torch::Tensor delta = torch::randn({3, 5, 2, 2, 2});  // [N, T, G, G, 2]
  const torch::Tensor u = grid + delta * gate;
  for (int iy = 0; iy < 2; ++iy)
    for (int ix = 0; ix < 2; ++ix) {
      const torch::Tensor point = u.index({Slice(), Slice(), iy, ix});
      const torch::Tensor at_rest = grid[iy][ix].expand_as(point);
      if (gate.flatten()[iy * 2 + ix].item<float>() == 0)
        EXPECT_TRUE(torch::equal(point, at_rest)) << iy << " " << ix;
      else
        EXPECT_TRUE(torch::equal(point, at_rest + delta.index({Slice(), Slice(), iy, ix})));
    }
  for (double bad : {0.0, 1.0})
    EXPECT_THAT([&] { GateFromLogits(logits, bad); },
                ThrowsMessage<InternalError>(HasSubstr("threshold")));
}

TEST_F(MotionMaskTest, FeaturesAreSampledBilinearlyWithMinusOneAndOneOnTheOuterPixelEdges) {
  // a [1, 2, 4, 4] map: channel 0 = 10 y + x, channel 1 = its negative
  torch::Tensor map = torch::empty({1, 2, 4, 4});
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      map[0][0][y][x] = 10.0 * y + x;
      map[0][1][y][x] = -(10.0 * y + x);
    }
  // a query grid at the map's pixel centres reads the map itself (the grid is (x, y))
  const torch::Tensor same = PixelFeaturesImpl::AtPoints(map, CentresGrid(4));
  ASSERT_EQ(same.sizes().vec(), (std::vector<int64_t>{1, 2, 4, 4}));
  EXPECT_TRUE(torch::allclose(same, map, 0, 1e-5));
  // 2 x 2 points sit at the corners shared by 2 x 2 pixels: their mean
  const torch::Tensor half = PixelFeaturesImpl::AtPoints(map, CentresGrid(2));
  const torch::Tensor want = torch::avg_pool2d(map, 2);
  EXPECT_TRUE(torch::allclose(half, want, 0, 1e-5));
  EXPECT_NEAR(half[0][0][1][0].item<double>(), (20 + 21 + 30 + 31) / 4.0, 1e-5);
  // the outer edges (-1, +1) and beyond read the border pixels
  const torch::Tensor edges =
      torch::tensor({-1.0f, -1.0f, 1.7f, -0.75f, -0.75f, 0.75f, 1.0f, 1.0f}).view({2, 2, 2});
  const torch::Tensor at_edges = PixelFeaturesImpl::AtPoints(map, edges)[0][0];
  EXPECT_TRUE(torch::allclose(at_edges, torch::tensor({{0.0f, 3.0f}, {30.0f, 33.0f}}), 0, 1e-5));
}

TEST_F(MotionMaskTest, MapIsAtHalfTheImageSizeFromFrameZeroOnly) {
  PixelFeatures pf(8);
  torch::NoGradGuard no_grad;
  torch::Tensor images = torch::rand({2, 2, 3, 16, 16}) * 2 - 1;
  const torch::Tensor map = pf->Map(images);
  ASSERT_EQ(map.sizes().vec(), (std::vector<int64_t>{2, 8, 8, 8}));
  images.select(1, 1).uniform_(-1, 1);  // another frame 1
  EXPECT_TRUE(torch::equal(pf->Map(images), map));
  images.select(1, 0).narrow(0, 1, 1).uniform_(-1, 1);  // another frame 0 of scene 1
  const torch::Tensor changed = pf->Map(images);
  EXPECT_TRUE(torch::equal(changed[0], map[0]));
  EXPECT_FALSE(torch::equal(changed[1], map[1]));
}

TEST_F(MotionMaskTest, OneLogitPerQueryPoint) {
  // a mask on a 16 px image with an 8 x 8 grid: one logit per point, and the logits differ
  // between points (the features are sampled where the points are)
  ModelConfig c = testing::TinyConfig();
  MotionMask mask(c);
  const torch::Tensor grid = QueryGrid(c, torch::kCPU);
  torch::NoGradGuard no_grad;
  torch::Tensor img = torch::zeros({1, 1, 3, 16, 16});
  img.index_put_({0, 0, Slice(), Slice(0, 4), Slice(0, 4)}, 1.0);
  const torch::Tensor a = mask->forward(img, grid);
  ASSERT_EQ(a.sizes().vec(), (std::vector<int64_t>{1, 8, 8}));
  EXPECT_GT((a - a[0][7][7]).abs().max().item<float>(), 1e-4);
}

}  // namespace
}  // namespace ft::model
