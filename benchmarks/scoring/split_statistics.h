#pragma once
// The uncertainty of a split's scores (docs/metrics.md, "Confidence intervals"): for every
// method and every per-scene metric column (metrics/metric_columns.h), the 95 % interval of the
// seeded bootstrap over the split's scenes (metrics/bootstrap.h); and per column, a paired
// comparison of every method against the best non-privileged one: the bootstrap interval of
// the difference of their figures on the same resampled scenes, resolved when it excludes 0.
#include <optional>
#include <string>
#include <vector>

#include "metrics/bootstrap.h"

namespace ft::benchmarks {

struct SplitScore;

// One method against the best non-privileged method of a column. The figure compared is the
// column's value for a lower-is-better column, and its distance from the reference's value for
// a column read against a reference (|kappa - kappa_gt|); difference = this method's figure -
// the best's, so it is >= 0 but for a privileged method.
struct MetricComparison {
  std::string against;         // the best non-privileged method
  double difference = 0.0;     // on all scenes
  metrics::Interval interval;  // of the difference, over the resamples
  bool resolved = false;       // the interval excludes 0
};

// What a method gets per metric column (indexed as metrics::MetricColumns()).
struct MethodStatistics {
  std::vector<std::optional<metrics::Interval>> intervals;   // per-scene columns only
  std::vector<std::optional<MetricComparison>> comparisons;  // not for the best itself
  std::vector<bool> best;  // the best non-privileged method of the column

  // Column c's interval; NaN bounds where it has none.
  metrics::Interval IntervalOf(std::size_t c) const;
  // Whether the method is column c's best non-privileged one.
  bool IsBest(std::size_t c) const { return c < best.size() && best[c]; }
};

struct MethodScore;

// Whether the tables mark `m` in column c: the column's best non-privileged method, or another
// non-privileged one whose difference from it is not resolved at 95 %.
bool MarkedAsBest(const MethodScore& m, std::size_t c);

// Fills every method's statistics of `split` (its methods' per-scene scores) from one
// bootstrap of the split's scenes.
void AddSplitStatistics(const metrics::SceneBootstrap& bootstrap, SplitScore* split);

}  // namespace ft::benchmarks
