#include "metrics/mse_min.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "metrics/best_of_k.h"
#include "metrics/mse_mean.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

TEST(MseMinTest, AveragesEachTrueFuturesClosestSample) {
  PairwiseMse m;
  m.num_pred = 2;
  m.num_gt = 3;
  m.values = {4.0, 2.5, 9.0,   // sample 0
              7.0, 3.0, 1.5};  // sample 1
  EXPECT_DOUBLE_EQ(MseMin(m), (4.0 + 2.5 + 1.5) / 3.0);
}

TEST(MseMinTest, LiesBetweenBestOfKAndMseMean) {
  const auto pred = testing::RandomWalkTracks(6, 12, 6, 6, 1);
  const auto gt = testing::RandomWalkTracks(4, 12, 6, 6, 2);
  const PairwiseMse m = ComputePairwiseMse(pred.View(), gt.View());
  EXPECT_LE(BestOfK(m), MseMin(m));
  EXPECT_LE(MseMin(m), MseMean(m));
  EXPECT_EQ(MseMin(pred.View(), gt.View()), MseMin(m));
}

TEST(MseMinTest, RejectsAnEmptyMatrix) { EXPECT_THROW(MseMin(PairwiseMse{}), ft::InputError); }

}  // namespace
}  // namespace ft::metrics
