// The seeded bootstrap: the same seed gives the same resamples and intervals, each resample
// draws as many scenes as there are, identical values give a point, weights and zero-weight
// scenes, and the percentile rule.
#include "metrics/bootstrap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace ft::metrics {
namespace {

TEST(SceneBootstrap, TheSameSeedGivesTheSameResamplesAndAnotherSeedOthers) {
  const SceneBootstrap a(16), b(16), c(16, kBootstrapResamples, kBootstrapSeed + 1);
  int differ = 0;
  for (int r = 0; r < a.resamples(); ++r) {
    std::uint32_t drawn = 0;
    for (int s = 0; s < 16; ++s) {
      EXPECT_EQ(a.Count(r, s), b.Count(r, s));
      differ += a.Count(r, s) != c.Count(r, s);
      drawn += a.Count(r, s);
    }
    EXPECT_EQ(drawn, 16u) << "resample " << r;
  }
  EXPECT_GT(differ, 1000);
  std::vector<double> v(16);
  for (int s = 0; s < 16; ++s) v[s] = s * s;
  const Interval x = PercentileInterval(a.Means(v)), y = PercentileInterval(b.Means(v));
  EXPECT_EQ(x.lo, y.lo);
  EXPECT_EQ(x.hi, y.hi);
  // the mean of the values is 77.5; its interval lies around it
  EXPECT_LT(x.lo, 77.5);
  EXPECT_GT(x.hi, 77.5);
  EXPECT_GT(x.lo, 40.0);
  EXPECT_LT(x.hi, 120.0);
}

TEST(SceneBootstrap, IdenticalValuesGiveAPoint) {
  const SceneBootstrap b(8);
  const Interval i = PercentileInterval(b.Means(std::vector<double>(8, 0.1)));
  EXPECT_EQ(i.lo, i.hi);
  EXPECT_DOUBLE_EQ(i.lo, 0.1);
}

TEST(SceneBootstrap, WeightsCountAndScenesOfWeightZeroAreLeftOut) {
  const SceneBootstrap b(3, 50);
  const std::vector<double> values = {1.0, NAN, 3.0}, weights = {1.0, 0.0, 3.0};
  const std::vector<double> means = b.Means(values, &weights);
  for (int r = 0; r < 50; ++r) {
    const double w0 = b.Count(r, 0), w2 = 3.0 * b.Count(r, 2);
    if (w0 + w2 == 0) {
      EXPECT_TRUE(std::isnan(means[r]));
    } else {
      EXPECT_DOUBLE_EQ(means[r], (w0 * 1.0 + w2 * 3.0) / (w0 + w2));
    }
  }
  EXPECT_THROW(b.Means({1.0, 2.0}), ft::InputError);
}

TEST(PercentileInterval, InterpolatesBetweenOrderStatisticsAndSkipsNaN) {
  std::vector<double> v;
  for (int i = 100; i >= 0; --i) v.push_back(i);
  v.push_back(NAN);
  const Interval i = PercentileInterval(v);
  EXPECT_NEAR(i.lo, 2.5, 1e-12);
  EXPECT_NEAR(i.hi, 97.5, 1e-12);
  const Interval none = PercentileInterval({NAN, NAN});
  EXPECT_TRUE(std::isnan(none.lo) && std::isnan(none.hi));
  EXPECT_THROW(PercentileInterval(v, 1.0), ft::InputError);
}

}  // namespace
}  // namespace ft::metrics
