// The query grid: whole-pixel cells, points at their centres, and the refusals.
#include "core/query_grid.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace ft {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(QueryGridTest, PointsSitAtTheCentresOfWholePixelCells) {
  const QueryGrid g{256, 128, 32, 8};
  EXPECT_EQ(g.CellX(), 8);
  EXPECT_EQ(g.CellY(), 16);
  EXPECT_EQ(g.X(0), 4.0);
  EXPECT_EQ(g.X(31), 252.0);  // symmetric about the frame's centre: X(G - 1 - i) = W - X(i)
  EXPECT_EQ(g.Y(7), 120.0);
  const std::vector<float> p = g.Points();
  ASSERT_EQ(p.size(), 8u * 32 * 2);
  // row-major [gy][gx], (x, y)
  EXPECT_EQ(p[(3 * 32 + 5) * 2 + 0], 44.0f);
  EXPECT_EQ(p[(3 * 32 + 5) * 2 + 1], 56.0f);
  EXPECT_EQ(SquareQueryGrid(32, 8).X(1), 6.0);
}

TEST(QueryGridTest, AGridThatDoesNotDivideTheFrameIsRefused) {
  EXPECT_TRUE((QueryGrid{64, 64, 8, 8}.Divides()));
  EXPECT_FALSE((QueryGrid{64, 64, 6, 8}.Divides()));
  const QueryGrid uneven{64, 60, 8, 8}, empty{64, 64, 0, 8};
  EXPECT_THAT(
      [&] { uneven.Check("here: "); },
      ThrowsMessage<InputError>(HasSubstr("here: grid 8x8 does not divide the resolution 64x60")));
  EXPECT_THAT([&] { empty.Check("here: "); },
              ThrowsMessage<InputError>(HasSubstr("must be positive")));
}

}  // namespace
}  // namespace ft
