#include "metrics/occlusion_accuracy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/metrics/point_track_cases.h"

namespace ft::metrics {
namespace {

using testing::PointVideo;

TEST(OcclusionAccuracy, CountsAgreementOnFramesAfterTheQuery) {
  PointVideo gt(3, 2), pred(3, 2);
  pred.Visible(0, 0) = 0;  // frame 0 is never evaluated
  pred.Visible(1, 0) = 0;  // disagrees
  gt.Visible(2, 1) = 0;    // disagrees
  gt.Visible(1, 1) = 0;    // agrees: both occluded
  pred.Visible(1, 1) = 0;
  pred.X(2, 0) += 100.0f;  // positions do not matter
  EXPECT_DOUBLE_EQ(OcclusionAccuracy(testing::Pair(gt, pred)), 2.0 / 4.0);
}

TEST(OcclusionAccuracy, OnASubsetAndEmpty) {
  PointVideo gt(3, 2), pred(3, 2);
  pred.Visible(1, 0) = 0;
  PointTrackPair pair = testing::Pair(gt, pred);
  const std::vector<std::uint8_t> second = {0, 1}, none = {0, 0};
  pair.subset = second.data();
  EXPECT_DOUBLE_EQ(OcclusionAccuracy(pair), 1.0);
  pair.subset = none.data();
  EXPECT_TRUE(std::isnan(OcclusionAccuracy(pair)));
}

}  // namespace
}  // namespace ft::metrics
