#include "metrics/fvmd_features.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <utility>
#include <vector>

#include "core/error.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// ---- single votes: angle bins and weights

struct BinCase {
  double fx, fy;
  int bin;
};

void PrintTo(const BinCase& c, std::ostream* os) {
  *os << "f=(" << c.fx << "," << c.fy << ")->bin" << c.bin;
}

class FvmdAngleBinTest : public ::testing::TestWithParam<BinCase> {};

TEST_P(FvmdAngleBinTest, BinsAtan2OfXThenY) {
  EXPECT_EQ(FvmdAngleBin(GetParam().fx, GetParam().fy), GetParam().bin)
      << "f = (" << GetParam().fx << ", " << GetParam().fy << ")";
}

// ang = atan2(fx, fy): 0 along +y, pi/2 along +x; bin = floor((ang + pi) / (pi / 4))
INSTANTIATE_TEST_SUITE_P(Directions, FvmdAngleBinTest,
                         ::testing::Values(BinCase{0.0, 1.0, 4},  // +y: ang 0 -> bin 4 (exact edge)
                                           BinCase{0.3, 1.0, 4},  // ang ~0.29
                                           BinCase{1.0, 0.5, 5},  // ang ~1.11
                                           BinCase{1.0, -0.2, 6},   // ang ~1.77
                                           BinCase{0.2, -1.0, 7},   // ang ~2.94
                                           BinCase{0.0, -1.0, 7},   // ang = pi -> 8, clamped to 7
                                           BinCase{-0.2, -1.0, 0},  // ang ~-2.94
                                           BinCase{-1.0, -0.2, 1},  // ang ~-1.77
                                           BinCase{-1.0, 0.5, 2},   // ang ~-1.11
                                           BinCase{-0.3, 1.0, 3},   // ang ~-0.29
                                           BinCase{0.0, 0.0, 4}));  // atan2(0, 0) = 0

TEST(FvmdVoteTest, WeightIsCeilLog2OfClampedMagnitude) {
  EXPECT_EQ(FvmdVoteEighths(0.0, 0.0), 0);   // a zero vector votes 0
  EXPECT_EQ(FvmdVoteEighths(0.01, 0.0), 1);  // log2(1.01) > 0 -> 1
  EXPECT_EQ(FvmdVoteEighths(0.0, 1.0), 1);   // log2(2) = 1 exactly
  EXPECT_EQ(FvmdVoteEighths(3.0, 4.0), 3);   // |f| = 5: log2(6) = 2.58 -> 3
  EXPECT_EQ(FvmdVoteEighths(7.0, 0.0), 3);   // log2(8) = 3 exactly
  EXPECT_EQ(FvmdVoteEighths(-7.5, 0.0), 4);
  EXPECT_EQ(FvmdVoteEighths(200.0, 0.0), 8);  // log2(201) = 7.65 -> 8
  EXPECT_EQ(FvmdVoteEighths(0.0, -1e6), 8);   // clamped at 255 -> log2(256) = 8
}

// The formulas of docs/metrics.md evaluated literally (NumPy semantics for the floored quotient).
int LiteralBin(double fx, double fy) {
  const double a = std::atan2(fx, fy) + M_PI, w = 2.0 * M_PI / 8.0;
  // numpy's floor_divide: quotient of the exact remainder, snapped to the nearest integer
  const double div = (a - std::fmod(a, w)) / w;
  double q = std::floor(div);
  if (div - q > 0.5) q += 1.0;
  return static_cast<int>(std::clamp(q, 0.0, 7.0));
}
int LiteralEighths(double fx, double fy) {
  const double m = std::sqrt(fx * fx + fy * fy);
  return static_cast<int>(std::ceil(std::clamp(std::log2(std::min(m, 255.0) + 1.0), 0.0, 8.0)));
}

TEST(FvmdVoteTest, FastPathsMatchTheLiteralFormulas) {
  testing::TestRng rng(99);
  std::vector<std::pair<double, double>> cases;
  for (int i = 0; i < 200000; ++i) {
    const double scale = std::pow(10.0, 6.0 * rng.Uniform() - 3.0);
    cases.emplace_back(scale * rng.Normal(), scale * rng.Normal());
  }
  // bin edges and their neighbours: axes, diagonals, powers of two in the magnitude
  for (double v : {1e-300, 1e-20, 0.3, 1.0, 2.0, 3.0, 7.0, 254.0, 255.0, 1e6}) {
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        const double x = sx * v, y = sy * v;
        for (double dx : {x, std::nextafter(x, 0.0), std::nextafter(x, 2 * x)}) {
          cases.emplace_back(dx, y);
          cases.emplace_back(dx, 0.0);
          cases.emplace_back(0.0, dx);
          cases.emplace_back(dx, -0.0);
          cases.emplace_back(dx, 1e-17 * y);
          cases.emplace_back(1e-17 * y, dx);
        }
      }
    }
  }
  for (const auto& [fx, fy] : cases) {
    ASSERT_EQ(FvmdAngleBin(fx, fy), LiteralBin(fx, fy)) << fx << ", " << fy;
    ASSERT_EQ(FvmdVoteEighths(fx, fy), LiteralEighths(fx, fy)) << fx << ", " << fy;
  }
}

TEST(FvmdFeaturesTest, ClipsAreSixteenFrameWindowsWithStrideOne) {
  EXPECT_EQ(FvmdClipsPerSample(15), 0);
  EXPECT_EQ(FvmdClipsPerSample(16), 1);
  EXPECT_EQ(FvmdClipsPerSample(24), 9);
  const auto tracks = testing::RandomWalkTracks(3, 18, 8, 8, 1);
  const FeatureMatrix f = FvmdFeatures(tracks.View(), FvmdAccel::kReference);
  EXPECT_EQ(f.rows(), 3 * 3);
  EXPECT_EQ(f.cols(), kFvmdFeatureDim);
}

// ---- constant velocity: every vote in the predicted bin with the predicted weight

struct ConstantVelocityCase {
  double vx, vy;
  int bin;      // floor((atan2(vx, vy) + pi) / (pi / 4))
  int eighths;  // ceil(log2(|v| + 1))
};

void PrintTo(const ConstantVelocityCase& c, std::ostream* os) {
  *os << "v=(" << c.vx << "," << c.vy << ")->bin" << c.bin << ",w" << c.eighths << "/8";
}

class FvmdConstantVelocityTest : public ::testing::TestWithParam<ConstantVelocityCase> {};

TEST_P(FvmdConstantVelocityTest, AllVotesInPredictedBin) {
  const ConstantVelocityCase c = GetParam();
  ASSERT_EQ(FvmdAngleBin(c.vx, c.vy), c.bin);
  ASSERT_EQ(FvmdVoteEighths(c.vx, c.vy), c.eighths);
  // 12 x 12 grid: 3 x 3 points per cell; T = 17: 2 clips
  const auto tracks = testing::ConstantVelocityTracks(2, 17, 12, 12, c.vx, c.vy);
  const double w = c.eighths / 8.0;
  const double points_per_cell = 9.0;
  for (FvmdAccel accel : {FvmdAccel::kReference, FvmdAccel::kSecondDifference}) {
    const FeatureMatrix f = FvmdFeatures(tracks.View(), accel);
    for (Eigen::Index row = 0; row < f.rows(); ++row) {
      for (int field = 0; field < 2; ++field) {
        for (int b = 0; b < kFvmdTimeBlocks; ++b) {
          // frames voting in this block: v[0] = 0; a[0] = a[1] = 0; 2nd difference: all 0
          int frames = kFvmdCubeFrames - (b == 0 ? (field == 0 ? 1 : 2) : 0);
          if (field == 1 && accel == FvmdAccel::kSecondDifference) frames = 0;
          for (int cell = 0; cell < 16; ++cell) {
            for (int bin = 0; bin < kFvmdAngleBins; ++bin) {
              const double expected = bin == c.bin ? frames * points_per_cell * w : 0.0;
              EXPECT_EQ(f(row, field * kFvmdFieldDim + (b * 16 + cell) * 8 + bin), expected)
                  << "accel " << FvmdAccelName(accel) << " row " << row << " field " << field
                  << " block " << b << " cell " << cell << " bin " << bin;
            }
          }
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Velocities, FvmdConstantVelocityTest,
                         ::testing::Values(ConstantVelocityCase{2.0, 1.0, 5, 2},
                                           ConstantVelocityCase{-0.5, -0.25, 1, 1},
                                           ConstantVelocityCase{6.0, -3.0, 6, 3},
                                           ConstantVelocityCase{-20.0, 10.0, 2, 5},
                                           ConstantVelocityCase{0.0, 0.75, 4, 1}));

TEST(FvmdFeaturesTest, SecondDifferenceOfConstantAccelerationVotesItsDirection) {
  // x_t = x_0 + a t^2 / 2 (a = (3, 0)): v[t] = a (t - 1/2), second difference = a exactly
  testing::Tracks tracks(1, 16, 4, 4);
  for (int t = 0; t < 16; ++t) {
    for (int gy = 0; gy < 4; ++gy) {
      for (int gx = 0; gx < 4; ++gx) {
        tracks.At(0, t, gy, gx, 0) = static_cast<float>(10.0 * gx + 1.5 * t * t);
        tracks.At(0, t, gy, gx, 1) = static_cast<float>(10.0 * gy);
      }
    }
  }
  const FeatureMatrix f = FvmdFeatures(tracks.View(), FvmdAccel::kSecondDifference);
  const int bin = FvmdAngleBin(3.0, 0.0);
  const double w = FvmdVoteEighths(3.0, 0.0) / 8.0;  // 2 / 8
  for (int b = 0; b < kFvmdTimeBlocks; ++b) {
    const double frames = b == 0 ? 2.0 : 4.0;  // a[0] = a[1] = 0
    EXPECT_EQ(f(0, kFvmdFieldDim + b * 128 + 5 * 8 + bin), frames * w) << "block " << b;
    EXPECT_DOUBLE_EQ(f.row(0).segment(kFvmdFieldDim + b * 128, 128).sum(), 16.0 * frames * w);
  }
}

TEST(FvmdFeaturesTest, CropsTheGridRemainder) {
  // 10 x 9 grid: 2 x 2 points per cell; rows 8, 9 and column 8 are cropped
  auto tracks = testing::ConstantVelocityTracks(1, 16, 10, 9, 1.0, 1.0);
  const FeatureMatrix before = FvmdFeatures(tracks.View(), FvmdAccel::kReference);
  for (int t = 0; t < 16; ++t) {
    tracks.At(0, t, 9, 3, 0) += 50.0f * t;  // cropped row
    tracks.At(0, t, 2, 8, 1) -= 30.0f * t;  // cropped column
  }
  EXPECT_EQ(FvmdFeatures(tracks.View(), FvmdAccel::kReference), before);
  // each cell: 3 velocity frames x 4 points in block 0, weight ceil(log2(sqrt 2 + 1)) / 8
  EXPECT_EQ(before.row(0).head(128).sum(), 16 * 3 * 4 * (2.0 / 8.0));
  tracks.At(0, 5, 7, 7, 0) += 4.0f;  // a kept point
  EXPECT_NE(FvmdFeatures(tracks.View(), FvmdAccel::kReference), before);
}

TEST(FvmdFeaturesTest, ReferenceAccelerationRepeatsVelocityAfterFrameOne) {
  const auto tracks = testing::RandomWalkTracks(2, 20, 8, 8, 3);
  const FeatureMatrix f = FvmdFeatures(tracks.View(), FvmdAccel::kReference);
  // blocks 1..3 identical; block 0 differs by the frame-1 votes only (not in acceleration)
  EXPECT_EQ(f.middleCols(128, 384), f.middleCols(kFvmdFieldDim + 128, 384));
  EXPECT_TRUE(((f.leftCols(128) - f.middleCols(kFvmdFieldDim, 128)).array() >= 0.0).all());
  const FeatureMatrix g = FvmdFeatures(tracks.View(), FvmdAccel::kSecondDifference);
  EXPECT_EQ(g.leftCols(kFvmdFieldDim), f.leftCols(kFvmdFieldDim));
  EXPECT_NE(g.rightCols(kFvmdFieldDim), f.rightCols(kFvmdFieldDim));
}

TEST(FvmdFeaturesTest, CompactCoordinatesAreAnIsometry) {
  const auto tracks = testing::RandomWalkTracks(3, 18, 8, 8, 4);
  for (FvmdAccel accel : {FvmdAccel::kReference, FvmdAccel::kSecondDifference}) {
    const FeatureMatrix full = FvmdFeatures(tracks.View(), accel);
    const FeatureMatrix compact = FvmdCompactFeatures(tracks.View(), accel);
    EXPECT_EQ(compact.cols() + FvmdCompactNullDims(accel), kFvmdFeatureDim);
    // same inner products between all clips, hence same means' distances and covariances
    const Eigen::MatrixXd gram_full = full * full.transpose();
    const Eigen::MatrixXd gram_compact = compact * compact.transpose();
    EXPECT_TRUE(gram_compact.isApprox(gram_full, 1e-14)) << FvmdAccelName(accel);
  }
}

TEST(FvmdFeaturesTest, IndependentOfThreadCount) {
  const auto tracks = testing::RandomWalkTracks(7, 20, 8, 8, 5);
  const FeatureMatrix one = FvmdFeatures(tracks.View(), FvmdAccel::kSecondDifference, 1);
  EXPECT_EQ(FvmdFeatures(tracks.View(), FvmdAccel::kSecondDifference, 2), one);
  EXPECT_EQ(FvmdFeatures(tracks.View(), FvmdAccel::kSecondDifference, 5), one);
}

TEST(FvmdFeaturesTest, AccelNamesRoundTrip) {
  FvmdAccel accel = FvmdAccel::kReference;
  EXPECT_TRUE(ParseFvmdAccel("second-difference", &accel));
  EXPECT_EQ(accel, FvmdAccel::kSecondDifference);
  EXPECT_STREQ(FvmdAccelName(accel), "second-difference");
  EXPECT_TRUE(ParseFvmdAccel("reference", &accel));
  EXPECT_EQ(accel, FvmdAccel::kReference);
  EXPECT_FALSE(ParseFvmdAccel("paper", &accel));
  EXPECT_EQ(accel, FvmdAccel::kReference);
}

TEST(FvmdFeaturesTest, RejectsShortClipsAndTinyGrids) {
  const auto short_tracks = testing::RandomWalkTracks(2, 15, 8, 8, 6);
  EXPECT_THAT([&] { FvmdFeatures(short_tracks.View(), FvmdAccel::kReference); },
              ThrowsMessage<ft::InputError>(HasSubstr("needs at least 16")));
  const auto tiny = testing::RandomWalkTracks(2, 16, 3, 8, 7);
  EXPECT_THAT([&] { FvmdFeatures(tiny.View(), FvmdAccel::kReference); },
              ThrowsMessage<ft::InputError>(HasSubstr("at least 4 x 4")));
}

}  // namespace
}  // namespace ft::metrics
