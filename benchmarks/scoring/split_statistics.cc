#include "benchmarks/scoring/split_statistics.h"

#include <cmath>
#include <limits>
#include <utility>

#include "benchmarks/runner/benchmark_result.h"
#include "metrics/metric_columns.h"

namespace ft::benchmarks {
namespace {

using metrics::Better;
using metrics::MetricColumn;
using metrics::SceneBootstrap;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per resample, the mean of a column's per-scene values for one method (weighted by the count
// of a column that averages over one, such as lrtl's scored triples).
std::vector<double> ResampledMeans(const SceneBootstrap& bootstrap, const MethodScore& m,
                                   const MetricColumn& c) {
  std::vector<double> values, weights;
  for (const SceneScore& s : m.scenes) {
    values.push_back(c.get(s.metrics));
    if (c.count) weights.push_back(static_cast<double>(c.count(s.metrics)));
  }
  return bootstrap.Means(values, c.count ? &weights : nullptr);
}

// The figure a comparison ranks by, on all scenes and on every resample.
struct Figure {
  double all = kNaN;
  std::vector<double> resampled;
};

// From the column's resampled `means`: the distance from the reference's mean on the same
// resample for a column read against one, the means themselves otherwise.
Figure MakeFigure(const SceneBootstrap& bootstrap, const MethodScore& m, const MetricColumn& c,
                  const MetricColumn* reference, std::vector<double> means) {
  Figure f;
  f.all = metrics::RankingFigure(c, m.metrics);
  f.resampled = std::move(means);
  if (reference != nullptr) {
    const std::vector<double> ref = ResampledMeans(bootstrap, m, *reference);
    for (std::size_t b = 0; b < ref.size(); ++b)
      f.resampled[b] = std::fabs(f.resampled[b] - ref[b]);
  }
  return f;
}

}  // namespace

metrics::Interval MethodStatistics::IntervalOf(std::size_t c) const {
  return c < intervals.size() && intervals[c] ? *intervals[c] : metrics::Interval{};
}

bool MarkedAsBest(const MethodScore& m, std::size_t c) {
  const MethodStatistics& st = m.statistics;
  if (st.IsBest(c)) return true;
  return !m.privileged && c < st.comparisons.size() && st.comparisons[c] &&
         !st.comparisons[c]->resolved;
}

void AddSplitStatistics(const SceneBootstrap& bootstrap, SplitScore* split) {
  const std::vector<MetricColumn>& columns = metrics::MetricColumns();
  for (MethodScore& m : split->methods) {
    m.statistics.intervals.assign(columns.size(), std::nullopt);
    m.statistics.comparisons.assign(columns.size(), std::nullopt);
    m.statistics.best.assign(columns.size(), false);
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const MetricColumn& column = columns[c];
    if (!column.per_scene) continue;
    const MetricColumn* reference =
        column.reference ? metrics::FindMetricColumn(column.reference) : nullptr;

    // each method's interval, and the figure its comparison ranks by
    std::vector<Figure> figures;
    for (MethodScore& m : split->methods) {
      std::vector<double> means = ResampledMeans(bootstrap, m, column);
      m.statistics.intervals[c] = metrics::PercentileInterval(means);
      figures.push_back(MakeFigure(bootstrap, m, column, reference, std::move(means)));
    }
    if (column.better == Better::kNone) continue;

    // the best non-privileged method (the first of equals), then everyone against it
    int best = -1;
    for (std::size_t i = 0; i < split->methods.size(); ++i) {
      if (split->methods[i].privileged || !std::isfinite(figures[i].all)) continue;
      if (best < 0 || figures[i].all < figures[static_cast<std::size_t>(best)].all) {
        best = static_cast<int>(i);
      }
    }
    if (best < 0) continue;
    const Figure& b = figures[static_cast<std::size_t>(best)];
    split->methods[static_cast<std::size_t>(best)].statistics.best[c] = true;
    for (std::size_t i = 0; i < split->methods.size(); ++i) {
      if (static_cast<int>(i) == best || !std::isfinite(figures[i].all)) continue;
      MetricComparison cmp;
      cmp.against = split->methods[static_cast<std::size_t>(best)].name;
      cmp.difference = figures[i].all - b.all;
      std::vector<double> differences(b.resampled.size());
      for (std::size_t r = 0; r < differences.size(); ++r) {
        differences[r] = figures[i].resampled[r] - b.resampled[r];
      }
      cmp.interval = metrics::PercentileInterval(differences);
      cmp.resolved = cmp.interval.lo > 0.0 || cmp.interval.hi < 0.0;
      split->methods[i].statistics.comparisons[c] = cmp;
    }
  }
}

}  // namespace ft::benchmarks
