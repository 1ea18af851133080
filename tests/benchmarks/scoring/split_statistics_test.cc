// A split's intervals and paired comparisons: the best non-privileged method is the reference,
// a method identical to it is not resolved (difference exactly 0), one worse on every scene is,
// a privileged method is compared but never the best, kappa ranks by its distance from the
// truth's, and the same result gives the same statistics.
#include "benchmarks/scoring/split_statistics.h"

#include <gtest/gtest.h>

#include "benchmarks/runner/benchmark_result.h"
#include "metrics/metric_columns.h"

namespace ft::benchmarks {
namespace {

constexpr int kScenes = 12;

std::size_t Index(const char* key) {
  return static_cast<std::size_t>(metrics::FindMetricColumn(key) - metrics::MetricColumns().data());
}

// A method whose scene s has best_of_k = offset + s % 5 and kappa = kappa_offset + s % 3; the
// truth's kappa is 10 + s % 3.
MethodScore Method(const std::string& name, double offset, double kappa_offset,
                   bool privileged = false) {
  MethodScore m;
  m.name = name;
  m.privileged = privileged;
  double best = 0.0, kappa = 0.0, kappa_gt = 0.0;
  for (int s = 0; s < kScenes; ++s) {
    SceneScore sc;
    sc.metrics.best_of_k = offset + s % 5;
    sc.metrics.kappa = kappa_offset + s % 3;
    sc.metrics.kappa_gt = 10 + s % 3;
    best += sc.metrics.best_of_k / kScenes;
    kappa += sc.metrics.kappa / kScenes;
    kappa_gt += sc.metrics.kappa_gt / kScenes;
    m.scenes.push_back(sc);
  }
  m.metrics.best_of_k = best;
  m.metrics.kappa = kappa;
  m.metrics.kappa_gt = kappa_gt;
  return m;
}

SplitScore Split() {
  SplitScore s;
  s.scenes = kScenes;
  s.methods = {Method("worse", 20, 0), Method("good", 10, 9), Method("same", 10, 9),
               Method("oracle", 1, 10, true)};
  AddSplitStatistics(metrics::SceneBootstrap(kScenes), &s);
  return s;
}

TEST(SplitStatistics, ComparesEveryMethodWithTheBestNonPrivilegedOne) {
  const SplitScore s = Split();
  const std::size_t b = Index("best_of_k");
  EXPECT_TRUE(s.methods[1].statistics.best[b]);
  EXPECT_FALSE(s.methods[3].statistics.best[b]);  // the oracle is better, but privileged
  EXPECT_FALSE(s.methods[1].statistics.comparisons[b].has_value());

  const MetricComparison& worse = *s.methods[0].statistics.comparisons[b];
  EXPECT_EQ(worse.against, "good");
  EXPECT_DOUBLE_EQ(worse.difference, 10.0);
  EXPECT_TRUE(worse.resolved);
  EXPECT_DOUBLE_EQ(worse.interval.lo, 10.0);  // worse by exactly 10 on every scene
  EXPECT_DOUBLE_EQ(worse.interval.hi, 10.0);

  const MetricComparison& same = *s.methods[2].statistics.comparisons[b];
  EXPECT_EQ(same.difference, 0.0);
  EXPECT_EQ(same.interval.lo, 0.0);
  EXPECT_EQ(same.interval.hi, 0.0);
  EXPECT_FALSE(same.resolved);

  EXPECT_TRUE(s.methods[3].statistics.comparisons[b]->resolved);
  EXPECT_LT(s.methods[3].statistics.comparisons[b]->difference, 0.0);
}

TEST(SplitStatistics, IntervalsSurroundTheMeanAndRepeatExactly) {
  const SplitScore a = Split(), b = Split();
  const std::size_t i = Index("best_of_k");
  const metrics::Interval ci = *a.methods[1].statistics.intervals[i];
  EXPECT_LT(ci.lo, a.methods[1].metrics.best_of_k);
  EXPECT_GT(ci.hi, a.methods[1].metrics.best_of_k);
  EXPECT_EQ(ci.lo, b.methods[1].statistics.intervals[i]->lo);
  EXPECT_EQ(ci.hi, b.methods[1].statistics.intervals[i]->hi);
  EXPECT_FALSE(a.methods[1].statistics.intervals[Index("fvmd")].has_value());
  EXPECT_TRUE(a.methods[1].statistics.intervals[Index("kappa_gt")].has_value());
}

TEST(SplitStatistics, KappaRanksByItsDistanceFromTheTruths) {
  const SplitScore s = Split();
  const std::size_t k = Index("kappa");
  // "worse" has kappa 10 below the truth's, "good" 1 below: good is the best
  EXPECT_TRUE(s.methods[1].statistics.best[k]);
  EXPECT_DOUBLE_EQ(s.methods[0].statistics.comparisons[k]->difference, 9.0);
  EXPECT_TRUE(s.methods[0].statistics.comparisons[k]->resolved);
  EXPECT_FALSE(s.methods[0].statistics.comparisons[Index("kappa_gt")].has_value());
}

}  // namespace
}  // namespace ft::benchmarks
