// The metric column table: unique keys, table positions 0..n-1, each getter reading its own
// field of the result, and the ranking figure of each kind of column.
#include "metrics/metric_columns.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace ft::metrics {
namespace {

MetricSuiteResult Distinct() {
  MetricSuiteResult r;
  r.fvmd = 1;
  r.fvmd_s = 2;
  r.best_of_k = 3;
  r.mse_min = 4;
  r.mse_mean = 5;
  r.mse_meant = 6;
  r.lrtl = 7;
  r.lrtl_count = 70;
  r.kappa = 8;
  r.kappa_gt = 9;
  r.energy_distance = 10;
  return r;
}

TEST(MetricColumns, KeysAreUniqueAndEachReadsItsOwnField) {
  const MetricSuiteResult r = Distinct();
  std::set<std::string> keys;
  std::set<double> values;
  for (const MetricColumn& c : MetricColumns()) {
    EXPECT_TRUE(keys.insert(c.key).second) << c.key;
    EXPECT_TRUE(values.insert(c.get(r)).second) << c.key;
    EXPECT_EQ(FindMetricColumn(c.key), &c);
  }
  EXPECT_EQ(values.size(), 10u);  // every value of the result (but the count) is a column
  EXPECT_EQ(FindMetricColumn("lrtl")->count(r), 70);
  EXPECT_EQ(FindMetricColumn("nope"), nullptr);
}

TEST(MetricColumns, TableColumnsAreInTheirPositions) {
  const std::vector<const MetricColumn*> t = TableColumns();
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i]->table_position, static_cast<int>(i));
  EXPECT_EQ(std::string(t.front()->key), "fvmd");
  EXPECT_EQ(HeadlineColumn().key, std::string("fvmd_s"));
}

TEST(MetricColumns, AnUncomputedLrtlIsNaNAndSaysSo) {
  MetricSuiteResult r = Distinct();
  r.lrtl.reset();
  const MetricColumn& c = *FindMetricColumn("lrtl");
  EXPECT_TRUE(std::isnan(c.get(r)));
  EXPECT_FALSE(c.computed(r));
}

TEST(MetricColumns, RankingFigures) {
  const MetricSuiteResult r = Distinct();
  EXPECT_EQ(RankingFigure(*FindMetricColumn("best_of_k"), r), 3.0);
  EXPECT_EQ(RankingFigure(*FindMetricColumn("kappa"), r), 1.0);  // |8 - 9|
  EXPECT_TRUE(std::isnan(RankingFigure(*FindMetricColumn("kappa_gt"), r)));
}

}  // namespace
}  // namespace ft::metrics
