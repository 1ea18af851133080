#include "metrics/points_within.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/metrics/point_track_cases.h"

namespace ft::metrics {
namespace {

using testing::PointVideo;

TEST(PointsWithin, FractionOfVisibleEntriesWithinTheThreshold) {
  PointVideo gt(3, 2), pred(3, 2);
  pred.X(1, 0) += 1.5f;   // within 2, not within 1
  pred.Y(2, 0) += 3.0f;   // within 4
  pred.X(1, 1) += 10.0f;  // within 16
  gt.Visible(2, 1) = 0;   // not counted (truly occluded) though far away
  pred.X(2, 1) += 50.0f;
  pred.Visible(1, 0) = 0;  // predicted visibility is ignored
  const PointTrackPair pair = testing::Pair(gt, pred);
  EXPECT_DOUBLE_EQ(PointsWithin(pair, 1), 0.0 / 3.0);
  EXPECT_DOUBLE_EQ(PointsWithin(pair, 2), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(PointsWithin(pair, 4), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(PointsWithin(pair, 16), 3.0 / 3.0);
}

TEST(PointsWithin, NothingVisibleIsNaN) {
  PointVideo gt(2, 1), pred(2, 1);
  gt.Visible(1, 0) = 0;
  EXPECT_TRUE(std::isnan(PointsWithin(testing::Pair(gt, pred), 4)));
}

}  // namespace
}  // namespace ft::metrics
