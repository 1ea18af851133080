#include "metrics/best_of_k.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

TEST(BestOfKTest, SetContainingTheGroundTruthScoresZero) {
  const auto gt = testing::RandomWalkTracks(3, 10, 6, 6, 1);
  auto pred = testing::RandomWalkTracks(5, 10, 6, 6, 2);
  // sample 3 is an exact copy of true future 1
  const std::int64_t n = gt.View().SampleStride();
  std::copy(gt.View().Sample(1), gt.View().Sample(1) + n, pred.Data().begin() + 3 * n);
  EXPECT_EQ(BestOfK(pred.View(), gt.View()), 0.0);
}

TEST(BestOfKTest, IsTheSmallestPairwiseEntry) {
  PairwiseMse m;
  m.num_pred = 2;
  m.num_gt = 3;
  m.values = {4.0, 2.5, 9.0, 7.0, 3.0, 1.5};
  EXPECT_EQ(BestOfK(m), 1.5);
  const auto pred = testing::RandomWalkTracks(4, 10, 6, 6, 3);
  const auto gt = testing::RandomWalkTracks(3, 10, 6, 6, 4);
  const PairwiseMse real = ComputePairwiseMse(pred.View(), gt.View());
  EXPECT_EQ(BestOfK(pred.View(), gt.View()),
            *std::min_element(real.values.begin(), real.values.end()));
  EXPECT_GT(BestOfK(real), 0.0);
}

TEST(BestOfKTest, RejectsAnEmptyMatrix) { EXPECT_THROW(BestOfK(PairwiseMse{}), ft::InputError); }

}  // namespace
}  // namespace ft::metrics
