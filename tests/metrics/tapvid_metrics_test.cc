#include "metrics/tapvid_metrics.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "metrics/jaccard.h"
#include "metrics/points_within.h"
#include "tests/metrics/point_track_cases.h"

namespace ft::metrics {
namespace {

using testing::PointVideo;

TEST(TapVidMetrics, KeysAreTapVidsInOrder) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : TapVidMetrics{}.Named()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "occlusion_accuracy", "pts_within_1", "pts_within_2", "pts_within_4",
                      "pts_within_8", "pts_within_16", "jaccard_1", "jaccard_2", "jaccard_4",
                      "jaccard_8", "jaccard_16", "average_jaccard", "average_pts_within_thresh"}));
}

TEST(TapVidMetrics, ExactTracksScoreExactlyOne) {
  PointVideo gt(5, 4);
  gt.Visible(3, 2) = 0;
  gt.X(4, 1) += 20.0f;
  const TapVidResult r = ComputeTapVid({testing::Pair(gt, gt), testing::Pair(gt, gt)});
  for (const auto& [k, v] : r.mean.Named()) EXPECT_EQ(v, 1.0) << k;
}

TEST(TapVidMetrics, AveragesOverThresholdsThenOverVideos) {
  PointVideo gt(2, 2), near(2, 2), far(2, 2);
  near.X(1, 0) += 3.0f;  // within 4, 8, 16 only
  far.X(1, 0) += 100.0f;
  far.X(1, 1) += 100.0f;
  const TapVidResult r = ComputeTapVid({testing::Pair(gt, near), testing::Pair(gt, far)});
  ASSERT_EQ(r.per_video.size(), 2u);
  // video 0: pts_within = 1/2, 1/2, 1, 1, 1; jaccard = 1/3, 1/3, 1, 1, 1
  EXPECT_DOUBLE_EQ(r.per_video[0].average_pts_within_thresh, (0.5 + 0.5 + 3.0) / 5.0);
  EXPECT_DOUBLE_EQ(r.per_video[0].average_jaccard, (1.0 / 3 + 1.0 / 3 + 3.0) / 5.0);
  // video 1: nothing within, every prediction a false positive
  EXPECT_DOUBLE_EQ(r.per_video[1].average_jaccard, 0.0);
  EXPECT_DOUBLE_EQ(r.mean.pts_within[0], 0.25);
  EXPECT_DOUBLE_EQ(r.mean.occlusion_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(r.mean.average_jaccard, r.per_video[0].average_jaccard / 2.0);
}

TEST(TapVidMetrics, VideosWithAnEmptySubsetAreNotScored) {
  PointVideo gt(3, 2), pred(3, 2);
  pred.X(2, 1) += 5.0f;
  const std::vector<std::uint8_t> none = {0, 0}, second = {0, 1};
  PointTrackPair empty = testing::Pair(gt, pred), some = empty;
  empty.subset = none.data();
  some.subset = second.data();
  const TapVidResult r = ComputeTapVid({empty, some});
  EXPECT_EQ(r.scored, std::vector<int>{1});
  EXPECT_DOUBLE_EQ(r.mean.pts_within[2], 0.5);
  EXPECT_THROW(ComputeTapVid({empty}), ft::InputError);
}

}  // namespace
}  // namespace ft::metrics
