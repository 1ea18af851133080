#include "metrics/jaccard.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/metrics/point_track_cases.h"

namespace ft::metrics {
namespace {

using testing::PointVideo;

TEST(Jaccard, TruePositivesOverVisiblePlusFalsePositives) {
  // 2 points x frames 1, 2: four evaluated entries
  PointVideo gt(3, 2), pred(3, 2);
  // (1, 0): visible, predicted visible, close: TP
  // (2, 0): visible, predicted visible, 6 px away: FP at d <= 4 (and a miss), TP at d = 8
  pred.X(2, 0) += 6.0f;
  // (1, 1): truly occluded, predicted visible: FP
  gt.Visible(1, 1) = 0;
  // (2, 1): visible, predicted occluded: a miss, not an FP
  pred.Visible(2, 1) = 0;
  const PointTrackPair pair = testing::Pair(gt, pred);
  // visible = 3; d = 4: TP 1, FP 2 -> 1 / 5; d = 8: TP 2, FP 1 -> 2 / 4
  EXPECT_DOUBLE_EQ(Jaccard(pair, 4), 1.0 / 5.0);
  EXPECT_DOUBLE_EQ(Jaccard(pair, 8), 2.0 / 4.0);
}

TEST(Jaccard, PerfectAndEmpty) {
  PointVideo gt(4, 3), pred(4, 3);
  gt.Visible(2, 1) = pred.Visible(2, 1) = 0;
  EXPECT_DOUBLE_EQ(Jaccard(testing::Pair(gt, pred), 1), 1.0);
  PointVideo hidden(2, 1), hidden_pred(2, 1);
  hidden.Visible(1, 0) = hidden_pred.Visible(1, 0) = 0;
  EXPECT_TRUE(std::isnan(Jaccard(testing::Pair(hidden, hidden_pred), 1)));
}

}  // namespace
}  // namespace ft::metrics
