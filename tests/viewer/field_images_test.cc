// The viewer's depth and flow pictures (viewer/field_images.h): frames stacked in order, depth
// bright near and dark far (linear in 1 / depth), black where nothing is hit; flow in the
// previews' colours saturating at the future's largest magnitude.
#include "viewer/field_images.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "generator/flow_colours.h"

namespace ft::viewer {
namespace {

NpyArray Floats(std::vector<std::int64_t> shape, const std::vector<float>& values) {
  NpyArray a;
  a.dtype = DType::kFloat32;
  a.shape = std::move(shape);
  a.bytes.resize(values.size() * sizeof(float));
  std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
  return a;
}

TEST(FieldImagesTest, DepthIsStackedBrightNearDarkFarAndBlackWhereNothingIsHit) {
  const float inf = std::numeric_limits<float>::infinity();
  // T = 2 frames of 2 x 1 px: [2 m, 4 m], [inf, 3 m]
  const FieldImage d = DepthImage(Floats({2, 1, 2}, {2, 4, inf, 3}));
  EXPECT_EQ(d.image.width, 2);
  EXPECT_EQ(d.image.height, 2);  // T x H rows
  EXPECT_EQ(d.image.channels, 1);
  EXPECT_DOUBLE_EQ(d.lo, 2.0);
  EXPECT_DOUBLE_EQ(d.hi, 4.0);
  EXPECT_EQ(d.image.pixels[0], 255);  // the nearest
  EXPECT_EQ(d.image.pixels[1], 32);   // the farthest
  EXPECT_EQ(d.image.pixels[2], 0);    // nothing hit
  // 3 m: 1/3 lies 1/3 of the way from 1/4 to 1/2
  EXPECT_EQ(d.image.pixels[3], 32 + 223 / 3);
}

TEST(FieldImagesTest, FlowIsStackedInThePreviewsColours) {
  // T = 2 frames of 1 x 2 px: still, 8 px right; 4 px down, still
  const std::vector<float> flow = {0, 0, 8, 0, 0, 4, 0, 0};
  const FieldImage f = FlowImage(Floats({2, 1, 2, 2}, flow));
  EXPECT_EQ(f.image.width, 2);
  EXPECT_EQ(f.image.height, 2);
  EXPECT_EQ(f.image.channels, 3);
  EXPECT_DOUBLE_EQ(f.hi, 8.0);
  for (int t = 0; t < 2; ++t) {
    const Image8 frame = generator::FlowToRgb(flow.data() + 4 * t, 2, 1, 8.0);
    const std::vector<std::uint8_t> row(f.image.pixels.begin() + 6 * t,
                                        f.image.pixels.begin() + 6 * (t + 1));
    EXPECT_EQ(row, frame.pixels) << "frame " << t;
  }
  EXPECT_EQ(f.image.pixels[0], 255);  // still: white
}

}  // namespace
}  // namespace ft::viewer
