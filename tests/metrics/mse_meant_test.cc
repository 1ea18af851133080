#include "metrics/mse_meant.h"

#include <gtest/gtest.h>

#include "metrics/mse_mean.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

TEST(MseMeanTTest, NoMoreThanMseMean) {
  // Jensen: ||mean_i P_i - G||^2 <= mean_i ||P_i - G||^2, for every seed
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto pred = testing::RandomWalkTracks(6, 10, 6, 6, seed);
    const auto gt = testing::RandomWalkTracks(3, 10, 6, 6, 100 + seed);
    const double meant = MseMeanT(pred.View(), gt.View());
    const double mean = MseMean(pred.View(), gt.View());
    EXPECT_GT(meant, 0.0);
    EXPECT_LT(meant, mean) << "seed " << seed;
  }
}

TEST(MseMeanTTest, SymmetricSamplesAverageToTheTruth) {
  // samples G + d and G - d: their mean is G, so mse_meant = 0 while mse_mean = |d|^2
  testing::Tracks gt(1, 7, 4, 4), pred(2, 7, 4, 4);
  const std::int64_t n = gt.View().SampleStride();
  for (std::int64_t e = 0; e < n; ++e) {
    gt.Data()[e] = static_cast<float>((e * 37) % 251);  // integers: every sum below is exact
    const float d = e % 2 == 0 ? 0.75f : -0.5f;
    pred.Data()[e] = gt.Data()[e] + d;
    pred.Data()[n + e] = gt.Data()[e] - d;
  }
  EXPECT_EQ(MseMeanT(pred.View(), gt.View()), 0.0);
  EXPECT_DOUBLE_EQ(MseMean(pred.View(), gt.View()), 0.75 * 0.75 + 0.5 * 0.5);
}

TEST(MseMeanTTest, SingleSampleEqualsMseMean) {
  const auto pred = testing::RandomWalkTracks(1, 9, 5, 5, 8);
  const auto gt = testing::RandomWalkTracks(4, 9, 5, 5, 9);
  EXPECT_NEAR(MseMeanT(pred.View(), gt.View()), MseMean(pred.View(), gt.View()), 1e-9);
  EXPECT_EQ(MseMeanT(pred.View(), gt.View(), 1), MseMeanT(pred.View(), gt.View(), 3));
}

TEST(MeanTrajectoryTest, AveragesSamplesPointwise) {
  testing::Tracks t(2, 2, 1, 1);
  t.Data() = {1.0f, 2.0f, 3.0f, 4.0f, 3.0f, 6.0f, -3.0f, 0.0f};
  EXPECT_EQ(MeanTrajectory(t.View()), (std::vector<double>{2.0, 4.0, 0.0, 2.0}));
}

}  // namespace
}  // namespace ft::metrics
