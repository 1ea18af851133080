#include "metrics/mse_mean.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

TEST(MseMeanTest, AveragesAllPairs) {
  PairwiseMse m;
  m.num_pred = 2;
  m.num_gt = 3;
  m.values = {4.0, 2.5, 9.0, 7.0, 3.0, 1.5};
  EXPECT_DOUBLE_EQ(MseMean(m), 27.0 / 6.0);
}

TEST(MseMeanTest, MatchesDirectAverageOfMse) {
  const auto pred = testing::RandomWalkTracks(3, 8, 5, 4, 1);
  const auto gt = testing::RandomWalkTracks(2, 8, 5, 4, 2);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 2; ++j) sum += Mse(pred.View().Sample(i), gt.View().Sample(j), 8, 20);
  }
  EXPECT_NEAR(MseMean(pred.View(), gt.View()), sum / 6.0, 1e-12 * sum);
}

TEST(MseMeanTest, RejectsAnEmptyMatrix) { EXPECT_THROW(MseMean(PairwiseMse{}), ft::InputError); }

}  // namespace
}  // namespace ft::metrics
