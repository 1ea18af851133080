#include "metrics/kappa.h"

#include <gtest/gtest.h>

#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

TEST(KappaTest, IdenticalSamplesGiveZero) {
  const auto one = testing::RandomWalkTracks(1, 12, 6, 6, 1);
  testing::Tracks copies(5, 12, 6, 6);
  const std::int64_t n = one.View().SampleStride();
  for (int k = 0; k < 5; ++k) {
    std::copy(one.View().data, one.View().data + n, copies.Data().begin() + k * n);
  }
  EXPECT_EQ(Kappa(copies.View()), 0.0);
  EXPECT_EQ(Kappa(one.View()), 0.0);  // a single sample has no spread
}

TEST(KappaTest, TwoSamplesOffsetByPlusMinusD) {
  // X_0 = B + d, X_1 = B - d with d = (3, 4) at every frame and point: kappa = |d|^2 = 25
  testing::Tracks pair(2, 5, 3, 3);
  const std::int64_t n = pair.View().SampleStride();
  for (std::int64_t e = 0; e < n; ++e) {
    const float base = static_cast<float>((e * 53) % 241);  // integers: exact arithmetic
    const float d = e % 2 == 0 ? 3.0f : 4.0f;
    pair.Data()[e] = base + d;
    pair.Data()[n + e] = base - d;
  }
  EXPECT_EQ(Kappa(pair.View()), 25.0);
}

TEST(KappaTest, GrowsWithSpread) {
  const double narrow = Kappa(testing::RandomWalkTracks(8, 12, 6, 6, 3, 0.5).View());
  const double wide = Kappa(testing::RandomWalkTracks(8, 12, 6, 6, 3, 2.0).View());
  EXPECT_GT(narrow, 0.0);
  EXPECT_NEAR(wide / narrow, 16.0, 1e-3);  // same walks scaled by 4: variance x 16
}

}  // namespace
}  // namespace ft::metrics
