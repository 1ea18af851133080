#include "core/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace ft {
namespace {

TEST(RngTest, SplitMixReferenceValues) {
  // SplitMix64 seeded with 0 yields these first outputs (published reference sequence)
  Rng rng(0);
  EXPECT_EQ(rng.NextU64(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(rng.NextU64(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(rng.NextU64(), 0x06c45d188009454fULL);
}

TEST(RngTest, SeedsAreCounterBasedAndDistinct) {
  EXPECT_EQ(SceneSeed(7, "train", 3), SceneSeed(7, "train", 3));
  std::set<std::uint64_t> seen;
  for (const char* split : {"train", "eval-id", "eval-ood"}) {
    for (std::uint64_t dataset : {0ULL, 1ULL}) {
      for (std::uint64_t scene = 0; scene < 50; ++scene) {
        const std::uint64_t s = SceneSeed(dataset, split, scene);
        EXPECT_TRUE(seen.insert(s).second);
        for (std::uint64_t f = 0; f < 4; ++f) {
          EXPECT_TRUE(seen.insert(FutureSeed(s, f)).second);
          EXPECT_TRUE(seen.insert(FutureSeed(s, f, 1)).second);
        }
      }
    }
  }
}

// The range and the first two raw moments of n draws.
struct Moments {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double mean = 0;    // of x
  double second = 0;  // of x^2
};
template <typename Draw>
Moments SampleMoments(int n, Draw draw) {
  Moments m;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = draw();
    m.min = std::min(m.min, x);
    m.max = std::max(m.max, x);
    sum += x;
    sum2 += x * x;
  }
  m.mean = sum / n;
  m.second = sum2 / n;
  return m;
}

TEST(RngTest, UniformIsInRangeWithTheRightMoments) {
  Rng rng(42);
  const int n = 200000;
  const Moments m = SampleMoments(n, [&] { return rng.Uniform(); });
  ASSERT_GE(m.min, 0.0);
  ASSERT_LT(m.max, 1.0);
  // mean 1/2 and variance 1/12, within 5 standard errors
  EXPECT_NEAR(m.mean, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(m.second - m.mean * m.mean, 1.0 / 12, 5 * 0.0745 / std::sqrt(n));
}

TEST(RngTest, UniformIntCoversTheClosedRangeEvenly) {
  Rng rng(1);
  std::vector<int> counts(8, 0);
  const int n = 80000;
  for (int i = 0; i < n; ++i) {
    const auto v = rng.UniformInt(3, 10);
    ASSERT_GE(v, 3);
    ASSERT_LE(v, 10);
    ++counts[v - 3];
  }
  double chi2 = 0;
  for (int c : counts) chi2 += (c - n / 8.0) * (c - n / 8.0) / (n / 8.0);
  EXPECT_LT(chi2, 24.32);  // chi-square, 7 degrees of freedom, p = 0.001
}

TEST(RngTest, NormalHasUnitVariance) {
  Rng rng(5);
  const int n = 100000;
  const Moments m = SampleMoments(n, [&] { return rng.Normal(); });
  EXPECT_NEAR(m.mean, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(m.second, 1.0, 5 * std::sqrt(2.0 / n));
}

}  // namespace
}  // namespace ft
