#include "metrics/point_tracks.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/metrics/point_track_cases.h"

namespace ft::metrics {
namespace {

using testing::PointVideo;

TEST(PointTracks, WithinIsStrictAndScaled) {
  PointVideo gt(2, 1), pred(2, 1);
  pred.X(1, 0) = gt.X(1, 0) + 3.0f;
  pred.Y(1, 0) = gt.Y(1, 0) + 4.0f;  // 5 px away
  PointTrackPair pair = testing::Pair(gt, pred);
  EXPECT_FALSE(pair.Within(1, 0, 5.0));  // strictly closer than the threshold
  EXPECT_TRUE(pair.Within(1, 0, 5.0001));
  pair.scale_x = pair.scale_y = 0.5;  // a 512 x 512 frame: 2.5 px in the 256 frame
  EXPECT_TRUE(pair.Within(1, 0, 4.0));
  EXPECT_FALSE(pair.Within(1, 0, 2.0));
}

TEST(PointTracks, EvaluatedEntriesLeaveOutFrameZeroAndTheSubset) {
  PointVideo gt(5, 3), pred(5, 3);
  PointTrackPair pair = testing::Pair(gt, pred);
  EXPECT_EQ(EvaluatedEntries(pair), 4 * 3);
  const std::vector<std::uint8_t> subset = {1, 0, 1};
  pair.subset = subset.data();
  EXPECT_EQ(EvaluatedEntries(pair), 4 * 2);
}

TEST(PointTracks, MovingPointsLeaveAOnePixelDiscAtSomeFrame) {
  PointVideo gt(4, 3);
  gt.X(2, 0) += 1.5f;  // moves, comes back
  gt.X(3, 0) -= 1.5f;
  gt.Y(3, 1) += 0.9f;  // stays within 1 px
  gt.X(1, 2) += 1.0f;  // 1.0 px exactly is not "above 1 px"
  EXPECT_EQ(MovingPoints(gt.View(), 1.0, 1.0), (std::vector<std::uint8_t>{1, 0, 0}));
  // in a 128 px wide frame (x scaled by 2) points 1 and 2 move too
  gt.X(3, 1) += 0.9f;
  EXPECT_EQ(MovingPoints(gt.View(), 2.0, 1.0), (std::vector<std::uint8_t>{1, 1, 1}));
}

TEST(PointTracks, MalformedPairsThrow) {
  PointVideo a(3, 2), b(3, 3), c(1, 2);
  EXPECT_THROW(CheckPointTrackPair(testing::Pair(a, b)), ft::InputError);
  EXPECT_THROW(CheckPointTrackPair(testing::Pair(c, c)), ft::InputError);
  EXPECT_THROW(CheckPointTrackPair(PointTrackPair{}), ft::InputError);
  EXPECT_NO_THROW(CheckPointTrackPair(testing::Pair(a, a)));
}

}  // namespace
}  // namespace ft::metrics
