#include "metrics/fvmd.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "metrics/frechet_distance.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

using ::testing::HasSubstr;
using testing::RandomWalkTracks;
using ::testing::ThrowsMessage;
using testing::Tracks;

std::vector<TrackSetView> Views(const std::vector<Tracks>& sets) {
  std::vector<TrackSetView> views;
  for (const Tracks& t : sets) views.push_back(t.View());
  return views;
}

// FD of a set with itself: 2 tr S - 2 tr (S + eps I) = -2 * 1024 * eps (the always-added eps).
constexpr double kSelfDistance = -2.0 * kFvmdFeatureDim * kFrechetEps;

TEST(FvmdTest, IdenticalSetsGiveTheSelfDistance) {
  const std::vector<Tracks> sets = {RandomWalkTracks(3, 18, 8, 8, 1),
                                    RandomWalkTracks(4, 18, 8, 8, 2)};
  for (FvmdAccel accel : {FvmdAccel::kReference, FvmdAccel::kSecondDifference}) {
    FvmdOptions options;
    options.accel = accel;
    const FvmdResult r = ComputeFvmd(Views(sets), Views(sets), options);
    EXPECT_NEAR(r.fvmd, kSelfDistance, 1e-8) << FvmdAccelName(accel);
    EXPECT_NEAR(r.fvmd_s, kSelfDistance, 1e-8) << FvmdAccelName(accel);
  }
}

TEST(FvmdTest, IdenticalLargeSetsGiveTheSelfDistance) {
  // 2 x 40 x 9 = 720 clips > 640 compact dimensions: the pooled-covariance route
  const std::vector<Tracks> sets = {RandomWalkTracks(40, 24, 8, 8, 3)};
  const FvmdResult r = ComputeFvmd(Views(sets), Views(sets));
  EXPECT_NEAR(r.fvmd, kSelfDistance, 1e-7);
  EXPECT_EQ(r.fvmd, r.fvmd_s);  // one scene: both are the same FD
}

TEST(FvmdTest, CompactRouteMatchesFullFeatures) {
  const std::vector<Tracks> gt = {RandomWalkTracks(40, 24, 8, 8, 4)};
  const std::vector<Tracks> pred = {RandomWalkTracks(36, 24, 8, 8, 5, 1.5)};
  const double full = FrechetDistance(FvmdFeatures(pred[0].View(), FvmdAccel::kReference),
                                      FvmdFeatures(gt[0].View(), FvmdAccel::kReference));
  const double fast = Fvmd(Views(pred), Views(gt), FvmdAccel::kReference);
  EXPECT_GT(full, 1.0);
  EXPECT_NEAR(fast, full, 1e-9 * full);
}

TEST(FvmdTest, GrowsWithMotionMismatch) {
  // a slightly jittered copy of the truth is far closer than independent futures
  const Tracks gt = RandomWalkTracks(12, 20, 8, 8, 6, 1.0);
  Tracks jittered = gt;
  testing::TestRng rng(7);
  for (float& v : jittered.Data()) v += static_cast<float>(0.01 * rng.Normal());
  const Tracks independent = RandomWalkTracks(12, 20, 8, 8, 8, 1.0);
  const double d_close = Fvmd({jittered.View()}, {gt.View()});
  const double d_far = Fvmd({independent.View()}, {gt.View()});
  EXPECT_GT(d_close, 0.0);
  EXPECT_LT(d_close, 0.2 * d_far);
}

TEST(FvmdTest, PerSceneMeanAndPooledDistance) {
  std::vector<Tracks> gt, pred;
  for (int s = 0; s < 3; ++s) {
    gt.push_back(RandomWalkTracks(4, 17, 8, 8, 10 + s, 1.0 + s));
    pred.push_back(RandomWalkTracks(5, 17, 8, 8, 20 + s, 1.5));
  }
  const FvmdResult r = ComputeFvmd(Views(pred), Views(gt));
  ASSERT_EQ(r.per_scene.size(), 3u);
  for (int s = 0; s < 3; ++s) {
    const double direct = FrechetDistance(FvmdFeatures(pred[s].View(), FvmdAccel::kReference),
                                          FvmdFeatures(gt[s].View(), FvmdAccel::kReference));
    EXPECT_NEAR(r.per_scene[s], direct, 1e-9 * std::abs(direct)) << "scene " << s;
  }
  EXPECT_DOUBLE_EQ(r.fvmd_s, (r.per_scene[0] + r.per_scene[1] + r.per_scene[2]) / 3.0);
  EXPECT_DOUBLE_EQ(FvmdS(Views(pred), Views(gt)), r.fvmd_s);
  EXPECT_DOUBLE_EQ(Fvmd(Views(pred), Views(gt)), r.fvmd);
}

TEST(FvmdTest, IndependentOfThreadCount) {
  std::vector<Tracks> gt, pred;
  for (int s = 0; s < 5; ++s) {
    gt.push_back(RandomWalkTracks(3, 18, 8, 8, 30 + s));
    pred.push_back(RandomWalkTracks(4, 18, 8, 8, 40 + s, 2.0));
  }
  for (FvmdAccel accel : {FvmdAccel::kReference, FvmdAccel::kSecondDifference}) {
    FvmdOptions options;
    options.accel = accel;
    options.threads = 1;
    const FvmdResult one = ComputeFvmd(Views(pred), Views(gt), options);
    for (int threads : {2, 3, 8}) {
      options.threads = threads;
      const FvmdResult many = ComputeFvmd(Views(pred), Views(gt), options);
      EXPECT_EQ(many.fvmd, one.fvmd) << threads << " threads";
      EXPECT_EQ(many.fvmd_s, one.fvmd_s) << threads << " threads";
      EXPECT_EQ(many.per_scene, one.per_scene) << threads << " threads";
    }
  }
}

TEST(FvmdTest, RejectsBadInputs) {
  const std::vector<Tracks> a = {RandomWalkTracks(2, 16, 8, 8, 50)};
  const std::vector<Tracks> one_clip = {RandomWalkTracks(1, 16, 8, 8, 51)};
  const std::vector<Tracks> other_grid = {RandomWalkTracks(2, 16, 8, 4, 52)};
  EXPECT_THAT([&] { ComputeFvmd(Views(a), {}); },
              ThrowsMessage<ft::InputError>(HasSubstr("ground-truth scenes")));
  EXPECT_THAT([&] { ComputeFvmd(Views(one_clip), Views(a)); },
              ThrowsMessage<ft::InputError>(HasSubstr("fewer than 2 clips")));
  EXPECT_THAT([&] { ComputeFvmd(Views(other_grid), Views(a)); },
              ThrowsMessage<ft::InputError>(HasSubstr("differ in [T, Gy, Gx]")));
}

}  // namespace
}  // namespace ft::metrics
