#pragma once
// One metric of a split as a horizontal bar chart (inline SVG) for leaderboard.html: a bar per
// method in the order given, its 95 % interval as a whisker, the reference's value as a dashed
// line for a column read against one (kappa against the truth's), and a logarithmic axis when
// the values span more than two decades (the chart says so in its title and in its
// data-scale attribute).
#include <string>
#include <vector>

#include "benchmarks/runner/benchmark_result.h"
#include "metrics/metric_columns.h"

namespace ft::reports {

// The <svg class="chart"> of `column` over the methods of `split` at the indices `order`.
std::string MetricChart(const benchmarks::SplitScore& split, const metrics::MetricColumn& column,
                        const std::vector<std::size_t>& order);

// Whether values (the finite, positive ones) that span [lo, hi] are drawn on a log axis: more
// than two decades between the smallest and the largest.
bool UseLogAxis(double lo, double hi);

}  // namespace ft::reports
