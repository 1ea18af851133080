#include "metrics/frechet_distance.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>

#include "core/error.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

FeatureMatrix RandomFeatures(Eigen::Index n, Eigen::Index d, std::uint64_t seed) {
  testing::TestRng rng(seed);
  FeatureMatrix f(n, d);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < d; ++j) f(i, j) = rng.Normal() * (1.0 + 0.1 * j) + 0.3 * j;
  }
  return f;
}

// n samples whose sample mean is exactly `mu` and whose n - 1 covariance is exactly L L^T.
FeatureMatrix SamplesWithMoments(const Eigen::VectorXd& mu, const Eigen::MatrixXd& l,
                                 Eigen::Index n, std::uint64_t seed) {
  const Eigen::Index d = mu.size();
  Eigen::MatrixXd z = RandomFeatures(n, d, seed);
  z = z.rowwise() - z.colwise().mean();  // zero column means
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(z);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, d);
  const Eigen::MatrixXd white = std::sqrt(n - 1.0) * q;  // Z^T Z = (n - 1) I, columns centred
  FeatureMatrix x = (white * l.transpose()).rowwise() + mu.transpose();
  return x;
}

// tr sqrtm(M) for a 2 x 2 matrix with positive eigenvalues: sqrt(tr M + 2 sqrt(det M)).
double TraceSqrt2x2(const Eigen::Matrix2d& m) {
  return std::sqrt(m.trace() + 2.0 * std::sqrt(m.determinant()));
}

TEST(FrechetDistanceTest, SelfDistanceIsMinusTwoDEps) {
  // S1 = S2 = S: FD = 2 tr S - 2 tr(S + eps I) = -2 d eps, the always-added offset's trace
  const FeatureMatrix f = RandomFeatures(40, 12, 1);
  EXPECT_NEAR(FrechetDistance(ComputeMoments(f), ComputeMoments(f)), -2.0 * 12 * kFrechetEps,
              1e-10);
  // the small-set route (40 + 40 < 100 columns) gives the same
  const FeatureMatrix g = RandomFeatures(40, 100, 2);
  EXPECT_NEAR(FrechetDistance(g, g), -2.0 * 100 * kFrechetEps, 1e-9);
}

TEST(FrechetDistanceTest, IsSymmetric) {
  const FeatureMatrix a = RandomFeatures(60, 10, 3);
  const FeatureMatrix b = RandomFeatures(45, 10, 4) * 1.7;
  const double ab = FrechetDistance(a, b), ba = FrechetDistance(b, a);
  EXPECT_GT(ab, 1.0);
  EXPECT_NEAR(ab, ba, 1e-12 * ab);
}

TEST(FrechetDistanceTest, DiagonalGaussiansMatchClosedForm) {
  Eigen::VectorXd mu1(4), mu2(4), s1(4), s2(4);
  mu1 << 1.0, -2.0, 0.5, 3.0;
  mu2 << 0.0, 1.0, 0.5, -1.0;
  s1 << 4.0, 0.25, 1.0, 0.0;  // a degenerate direction too
  s2 << 1.0, 9.0, 1.0, 2.0;
  double expected = (mu1 - mu2).squaredNorm();
  for (int i = 0; i < 4; ++i) {
    expected += s1(i) + s2(i) - 2.0 * std::sqrt((s1(i) + kFrechetEps) * (s2(i) + kFrechetEps));
  }
  EXPECT_NEAR(
      FrechetDistance(mu1, s1.asDiagonal().toDenseMatrix(), mu2, s2.asDiagonal().toDenseMatrix()),
      expected, 1e-12);
}

TEST(FrechetDistanceTest, NonCommutingGaussiansFromSamplesMatchClosedForm) {
  // two 2-D Gaussians with correlated, non-commuting covariances, realised by sample sets
  // whose sample mean and (n - 1) covariance are exact
  Eigen::Vector2d mu1(1.0, 2.0), mu2(-0.5, 4.0);
  Eigen::Matrix2d c1, c2;
  c1 << 2.0, 0.8, 0.8, 1.0;
  c2 << 1.5, -0.6, -0.6, 3.0;
  const Eigen::MatrixXd l1 = c1.llt().matrixL(), l2 = c2.llt().matrixL();
  const FeatureMatrix x1 = SamplesWithMoments(mu1, l1, 50, 5);
  const FeatureMatrix x2 = SamplesWithMoments(mu2, l2, 80, 6);
  ASSERT_TRUE(ComputeMoments(x1).Covariance().isApprox(c1, 1e-12));

  const Eigen::Matrix2d eps = kFrechetEps * Eigen::Matrix2d::Identity();
  const double expected = (mu1 - mu2).squaredNorm() + c1.trace() + c2.trace() -
                          2.0 * TraceSqrt2x2((c1 + eps) * (c2 + eps));
  EXPECT_NEAR(FrechetDistance(x1, x2), expected, 1e-11);
  EXPECT_NEAR(FrechetDistance(Eigen::VectorXd(mu1), Eigen::MatrixXd(c1), Eigen::VectorXd(mu2),
                              Eigen::MatrixXd(c2)),
              expected, 1e-12);
}

TEST(FrechetDistanceTest, SmallSetRouteMatchesCovarianceRoute) {
  // 15 + 20 samples in 64 dimensions: computed in the 35-dimensional sample span
  const FeatureMatrix a = RandomFeatures(15, 64, 7);
  const FeatureMatrix b = RandomFeatures(20, 64, 8) * 0.5;
  const double full = FrechetDistance(ComputeMoments(a), ComputeMoments(b));
  EXPECT_NEAR(FrechetDistance(a, b), full, 1e-10 * std::abs(full));
  EXPECT_NEAR(FrechetDistance(a, b, 3), full - 6.0 * kFrechetEps, 1e-10 * std::abs(full));
}

TEST(FrechetDistanceTest, NullDimsAddEpsEach) {
  const FeatureMoments a = ComputeMoments(RandomFeatures(30, 8, 9));
  const FeatureMoments b = ComputeMoments(RandomFeatures(30, 8, 10));
  EXPECT_NEAR(FrechetDistance(a, b, 5), FrechetDistance(a, b) - 2.0 * 5 * kFrechetEps, 1e-12);
}

TEST(FeatureMomentsTest, MergeEqualsConcatenation) {
  const FeatureMatrix a = RandomFeatures(7, 5, 11);
  const FeatureMatrix b = RandomFeatures(12, 5, 12).array() + 3.0;
  FeatureMatrix both(19, 5);
  both << a, b;
  FeatureMoments merged;
  MergeMoments(ComputeMoments(a), &merged);
  MergeMoments(ComputeMoments(b), &merged);
  const FeatureMoments direct = ComputeMoments(both);
  EXPECT_EQ(merged.count, 19);
  EXPECT_TRUE(merged.mean.isApprox(direct.mean, 1e-13));
  EXPECT_TRUE(merged.scatter.isApprox(direct.scatter, 1e-13));
  EXPECT_TRUE(direct.Covariance().isApprox(direct.scatter / 18.0, 0.0));
}

TEST(FrechetDistanceTest, RejectsBadSizes) {
  const FeatureMatrix a = RandomFeatures(5, 3, 13), b = RandomFeatures(5, 4, 14);
  EXPECT_THAT([&] { FrechetDistance(a, b); },
              ThrowsMessage<ft::InputError>(HasSubstr("equal columns")));
  EXPECT_THAT([&] { FrechetDistance(a.topRows(1), a); },
              ThrowsMessage<ft::InputError>(HasSubstr(">= 2 rows")));
  FeatureMoments one;
  one.count = 1;
  EXPECT_THAT([&] { one.Covariance(); },
              ThrowsMessage<ft::InputError>(HasSubstr("at least 2 samples")));
}

}  // namespace
}  // namespace ft::metrics
