// The training batches: horizontal flip augmentation mirrors images and tracks together.
#include "model/train_data.h"

#include <gtest/gtest.h>

#include "tests/model/tiny_model.h"

namespace ft::model {
namespace {

// Tracks [1, T, G, G, 2] in normalised coordinates whose frame 0 is the query grid of `c` and
// whose point (iy, ix) moves by (dx, dy) pixels per frame.
torch::Tensor GridTracks(const ModelConfig& c, double dx, double dy) {
  torch::Tensor u = torch::zeros({1, c.frames, c.grid, c.grid, 2});
  auto a = u.accessor<float, 5>();
  for (int t = 0; t < c.frames; ++t)
    for (int iy = 0; iy < c.grid; ++iy)
      for (int ix = 0; ix < c.grid; ++ix) {
        const double x = c.Grid().X(ix) + dx * t * (ix + 1);
        const double y = c.Grid().Y(iy) + dy * t;
        a[0][t][iy][ix][0] = static_cast<float>(2 * x / c.resolution - 1);
        a[0][t][iy][ix][1] = static_cast<float>(2 * y / c.resolution - 1);
      }
  return u;
}

TEST(FlipRowsTest, MirrorsImageAndTracksAboutTheFrameCentreKeepingTheQueryGrid) {
  const ModelConfig c = testing::TinyConfig();
  Batch b;
  b.u = torch::cat({GridTracks(c, 0.5, 0.25), GridTracks(c, -0.75, 1.0)});
  b.images = torch::rand({2, 1, 3, c.image_size, c.image_size});
  const Batch before{b.u.clone(), b.images.clone()};
  FlipRows(&b, {true, false});

  // the row not drawn is untouched
  EXPECT_TRUE(torch::equal(b.u[1], before.u[1]));
  EXPECT_TRUE(torch::equal(b.images[1], before.images[1]));
  // the image's column x is the original's column S - 1 - x
  const int s = c.image_size;
  for (int x = 0; x < s; ++x)
    EXPECT_TRUE(torch::equal(b.images[0].select(-1, x), before.images[0].select(-1, s - 1 - x)));
  // frame 0 is again the query grid
  EXPECT_TRUE(torch::allclose(b.u[0][0], before.u[0][0], 0, 1e-6));
  // the point in column ix is the original point of column G - 1 - ix at x -> W - x, same y
  const int g = c.grid;
  auto f = b.u.accessor<float, 5>();
  auto o = before.u.accessor<float, 5>();
  for (int t = 0; t < c.frames; ++t)
    for (int iy = 0; iy < g; ++iy)
      for (int ix = 0; ix < g; ++ix) {
        const double x = (f[0][t][iy][ix][0] + 1) * c.resolution / 2;
        const double x_orig = (o[0][t][iy][g - 1 - ix][0] + 1) * c.resolution / 2;
        EXPECT_NEAR(x, c.resolution - x_orig, 1e-4);
        EXPECT_EQ(f[0][t][iy][ix][1], o[0][t][iy][g - 1 - ix][1]);
      }
  // twice is the identity
  FlipRows(&b, {true, false});
  EXPECT_TRUE(torch::equal(b.u, before.u));
  EXPECT_TRUE(torch::equal(b.images, before.images));
}

}  // namespace
}  // namespace ft::model
