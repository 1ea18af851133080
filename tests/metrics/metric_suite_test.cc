#include "metrics/metric_suite.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "metrics/best_of_k.h"
#include "metrics/fvmd.h"
#include "metrics/kappa.h"
#include "metrics/lrtl.h"
#include "metrics/mse_mean.h"
#include "metrics/mse_meant.h"
#include "metrics/mse_min.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

using ::testing::HasSubstr;
using testing::RandomWalkTracks;
using ::testing::ThrowsMessage;
using testing::Tracks;

// Three scenes, K_gt = 3 and K_pred = 4, T = 17, 8 x 8 grid, objects: left half id 1.
struct Split {
  std::vector<Tracks> gt, pred;
  std::vector<std::int32_t> objects = std::vector<std::int32_t>(64, 0);

  Split() {
    for (int s = 0; s < 3; ++s) {
      gt.push_back(RandomWalkTracks(3, 17, 8, 8, 10 + s));
      pred.push_back(RandomWalkTracks(4, 17, 8, 8, 20 + s, 1.5));
    }
    for (int p = 0; p < 64; ++p) objects[p] = p % 8 < 4 ? 1 : 0;
  }
  std::vector<SceneTracks> Scenes(bool with_objects) const {
    std::vector<SceneTracks> scenes;
    for (int s = 0; s < 3; ++s) {
      scenes.push_back({pred[s].View(), gt[s].View(), with_objects ? objects.data() : nullptr});
    }
    return scenes;
  }
};

// Every score but the two FVMDs bit-identical.
void ExpectSameExceptFvmd(const MetricSuiteResult& a, const MetricSuiteResult& b) {
  EXPECT_EQ(a.best_of_k, b.best_of_k);
  EXPECT_EQ(a.mse_min, b.mse_min);
  EXPECT_EQ(a.mse_mean, b.mse_mean);
  EXPECT_EQ(a.mse_meant, b.mse_meant);
  EXPECT_EQ(a.lrtl, b.lrtl);
  EXPECT_EQ(a.lrtl_count, b.lrtl_count);
  EXPECT_EQ(a.kappa, b.kappa);
  EXPECT_EQ(a.kappa_gt, b.kappa_gt);
}

TEST(MetricSuiteTest, MatchesTheIndividualMetrics) {
  const Split split;
  const MetricSuiteResult r = ComputeMetricSuite(split.Scenes(true));
  std::vector<TrackSetView> pred, gt;
  double best = 0, cover = 0, mean = 0, meant = 0, kappa = 0, kappa_gt = 0, lrtl = 0;
  for (int s = 0; s < 3; ++s) {
    pred.push_back(split.pred[s].View());
    gt.push_back(split.gt[s].View());
    best += BestOfK(pred[s], gt[s]) / 3;
    cover += MseMin(pred[s], gt[s]) / 3;
    mean += MseMean(pred[s], gt[s]) / 3;
    meant += MseMeanT(pred[s], gt[s]) / 3;
    kappa += Kappa(pred[s]) / 3;
    kappa_gt += Kappa(gt[s]) / 3;
    lrtl += Lrtl(pred[s], split.objects.data()) / 3;  // same count of values per scene
  }
  const FvmdResult fvmd = ComputeFvmd(pred, gt);
  EXPECT_DOUBLE_EQ(r.fvmd, fvmd.fvmd);
  EXPECT_DOUBLE_EQ(r.fvmd_s, fvmd.fvmd_s);
  EXPECT_DOUBLE_EQ(r.best_of_k, best);
  EXPECT_DOUBLE_EQ(r.mse_min, cover);
  EXPECT_DOUBLE_EQ(r.mse_mean, mean);
  EXPECT_DOUBLE_EQ(r.mse_meant, meant);
  EXPECT_DOUBLE_EQ(r.kappa, kappa);
  EXPECT_DOUBLE_EQ(r.kappa_gt, kappa_gt);
  ASSERT_TRUE(r.lrtl.has_value());
  EXPECT_DOUBLE_EQ(*r.lrtl, lrtl);
  EXPECT_EQ(r.lrtl_count, 3 * 4);
  EXPECT_LE(r.best_of_k, r.mse_min);
  EXPECT_LE(r.mse_meant, r.mse_mean);
}

TEST(MetricSuiteTest, PerSceneResultsAreEachScenesOwnSuite) {
  const Split split;
  std::vector<MetricSuiteResult> per_scene;
  const MetricSuiteResult all = ComputeMetricSuite(split.Scenes(true), {}, &per_scene);
  ASSERT_EQ(per_scene.size(), 3u);
  double fvmd_s = 0;
  for (int s = 0; s < 3; ++s) {
    const MetricSuiteResult alone = ComputeMetricSuite({split.Scenes(true)[s]});
    const MetricSuiteResult& r = per_scene[s];
    // one scene's FVMD is its Frechet distance; the pooled and per-scene routes may differ
    // in the last bits
    EXPECT_NEAR(r.fvmd, alone.fvmd, 1e-9 * std::abs(alone.fvmd));
    EXPECT_EQ(r.fvmd_s, r.fvmd);
    fvmd_s += r.fvmd_s / 3;
    ExpectSameExceptFvmd(r, alone);
  }
  EXPECT_DOUBLE_EQ(all.fvmd_s, fvmd_s);
}

TEST(MetricSuiteTest, BitIdenticalForAnyThreadCount) {
  const Split split;
  MetricSuiteOptions options;
  options.threads = 1;
  const MetricSuiteResult one = ComputeMetricSuite(split.Scenes(true), options);
  for (int threads : {2, 3, 6}) {
    options.threads = threads;
    const MetricSuiteResult many = ComputeMetricSuite(split.Scenes(true), options);
    EXPECT_EQ(many.fvmd, one.fvmd);
    EXPECT_EQ(many.fvmd_s, one.fvmd_s);
    ExpectSameExceptFvmd(many, one);
  }
}

TEST(MetricSuiteTest, LrtlOnlyWithObjects) {
  const Split split;
  EXPECT_FALSE(ComputeMetricSuite(split.Scenes(false)).lrtl.has_value());
  std::vector<SceneTracks> mixed = split.Scenes(true);
  mixed[1].objects = nullptr;
  EXPECT_THAT([&] { ComputeMetricSuite(mixed); },
              ThrowsMessage<ft::InputError>(HasSubstr("not for scene 1")));
}

}  // namespace
}  // namespace ft::metrics
