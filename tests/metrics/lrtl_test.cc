#include "metrics/lrtl.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr int kT = 16, kG = 12;

// Object map: 1 = a 6 x 6 block (36 points), 2 = a 4 x 2 block (8 points, the smallest
// scored), 3 = 7 points in a row (too small), the rest floor (0).
std::vector<std::int32_t> ObjectMap() {
  std::vector<std::int32_t> ids(kG * kG, 0);
  for (int gy = 0; gy < 6; ++gy)
    for (int gx = 0; gx < 6; ++gx) ids[gy * kG + gx] = 1;
  for (int gy = 7; gy < 11; ++gy)
    for (int gx = 8; gx < 10; ++gx) ids[gy * kG + gx] = 2;
  for (int gx = 0; gx < 7; ++gx) ids[11 * kG + gx] = 3;
  return ids;
}

// Every point moves by its own frame-dependent affine map x_t = A_t p + b_t, with values on a
// 1/64 lattice so that float32 stores them exactly (an exactly rank-3 matrix M); then
// optional per-point noise of `sigma` pixels.
testing::Tracks AffineTracks(int samples, double sigma, std::uint64_t seed) {
  testing::Tracks tracks(samples, kT, kG, kG);
  testing::TestRng rng(seed);
  testing::TestRng noise(seed + 1000);
  for (int k = 0; k < samples; ++k) {
    for (int t = 0; t < kT; ++t) {
      const double a = 1.0 + std::round(8.0 * rng.Normal()) / 64.0;
      const double b = std::round(8.0 * rng.Normal()) / 64.0;
      const double c = std::round(8.0 * rng.Normal()) / 64.0;
      const double d = 1.0 + std::round(8.0 * rng.Normal()) / 64.0;
      const double tx = std::round(16.0 * rng.Normal()) / 4.0;
      const double ty = std::round(16.0 * rng.Normal()) / 4.0;
      for (int gy = 0; gy < kG; ++gy) {
        for (int gx = 0; gx < kG; ++gx) {
          const double px = 16.0 * gx + 8.0, py = 16.0 * gy + 8.0;
          tracks.At(k, t, gy, gx, 0) =
              static_cast<float>(a * px + b * py + tx + sigma * noise.Normal());
          tracks.At(k, t, gy, gx, 1) =
              static_cast<float>(c * px + d * py + ty + sigma * noise.Normal());
        }
      }
    }
  }
  return tracks;
}

TEST(LrtlTest, RigidAffineMotionIsZero) {
  const auto tracks = AffineTracks(3, 0.0, 1);
  const std::vector<std::int32_t> ids = ObjectMap();
  for (const LrtlValue& v : LrtlValues(tracks.View(), ids.data())) {
    EXPECT_LT(v.value, 1e-9) << "sample " << v.sample << " object " << v.object;
  }
  // also with the whole grid as one object (144 points): still affine, still rank 3
  const std::vector<std::int32_t> one(kG * kG, 1);
  EXPECT_LT(Lrtl(tracks.View(), one.data()), 1e-9);
}

TEST(LrtlTest, GrowsWithNonRigidNoise) {
  const std::vector<std::int32_t> ids = ObjectMap();
  double previous = Lrtl(AffineTracks(2, 0.0, 2).View(), ids.data());
  for (double sigma : {0.01, 0.1, 1.0, 4.0}) {
    const double lrtl = Lrtl(AffineTracks(2, sigma, 2).View(), ids.data());
    EXPECT_GT(lrtl, 3.0 * previous) << "sigma " << sigma;
    previous = lrtl;
  }
  // the residual scales linearly with the noise (the rank-5 space follows the rigid part)
  const double small = Lrtl(AffineTracks(2, 0.1, 3).View(), ids.data());
  const double large = Lrtl(AffineTracks(2, 1.0, 3).View(), ids.data());
  EXPECT_NEAR(large / small, 10.0, 0.5);
}

TEST(LrtlTest, ScoresObjectsOfAtLeastEightPointsBySampleThenId) {
  const auto tracks = AffineTracks(2, 0.5, 4);
  const std::vector<std::int32_t> ids = ObjectMap();
  const std::vector<LrtlValue> values = LrtlValues(tracks.View(), ids.data());
  ASSERT_EQ(values.size(), 4u);  // 2 samples x objects {1, 2}; floor and object 3 skipped
  const std::int64_t samples[] = {0, 0, 1, 1};
  const std::int32_t objects[] = {1, 2, 1, 2};
  const std::int64_t points[] = {36, 8, 36, 8};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(values[i].sample, samples[i]);
    EXPECT_EQ(values[i].object, objects[i]);
    EXPECT_EQ(values[i].points, points[i]);
    EXPECT_GT(values[i].value, 0.0);
  }
  EXPECT_DOUBLE_EQ(Lrtl(tracks.View(), ids.data()),
                   (values[0].value + values[1].value + values[2].value + values[3].value) / 4);
}

TEST(LrtlTest, ResidualIsTheTailOfTheSingularValues) {
  // two points per singular direction: M = diag-like with singular values 1..8 known exactly
  testing::Tracks tracks(1, kT, 1, 8);
  for (int p = 0; p < 8; ++p) {
    for (int t = 0; t < kT; ++t) {
      tracks.At(0, t, 0, p, 0) = t == p ? static_cast<float>(p + 1) : 0.0f;
      tracks.At(0, t, 0, p, 1) = 0.0f;
    }
  }
  const std::vector<std::int32_t> ids(8, 5);
  // singular values 8, 7, ..., 1: beyond the fifth are 3, 2, 1
  EXPECT_NEAR(Lrtl(tracks.View(), ids.data()), std::sqrt(9.0 + 4.0 + 1.0), 1e-12);
}

TEST(LrtlTest, IndependentOfThreadCount) {
  const auto tracks = AffineTracks(6, 0.7, 5);
  const std::vector<std::int32_t> ids = ObjectMap();
  const std::vector<LrtlValue> one = LrtlValues(tracks.View(), ids.data(), 1);
  const std::vector<LrtlValue> many = LrtlValues(tracks.View(), ids.data(), 4);
  ASSERT_EQ(one.size(), many.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i].value, many[i].value);
}

TEST(LrtlTest, NoScoredObjectGivesNaNAndBadIdsThrow) {
  const auto tracks = AffineTracks(1, 0.5, 6);
  std::vector<std::int32_t> ids(kG * kG, 0);
  ids[3] = 2;
  EXPECT_TRUE(LrtlValues(tracks.View(), ids.data()).empty());
  EXPECT_TRUE(std::isnan(Lrtl(tracks.View(), ids.data())));
  ids[5] = -1;
  EXPECT_THAT([&] { LrtlValues(tracks.View(), ids.data()); },
              ThrowsMessage<ft::InputError>(HasSubstr("negative object id -1")));
}

}  // namespace
}  // namespace ft::metrics
