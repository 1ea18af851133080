#pragma once
// The point-tracking table of a split in the leaderboard files (docs/tapvid.md): per tracker
// the TAP-Vid headline metrics (occlusion accuracy, average Jaccard, average points within
// threshold) over all points and over the moving ones, and the trackers that could not run.
// Empty output for a split without trackers.
#include <string>

#include "benchmarks/runner/benchmark_result.h"
#include "core/json_io.h"

namespace ft::reports {

// "### <split>: point tracking" with its note and table (markdown); "" without trackers.
std::string PointTrackingMarkdown(const benchmarks::SplitScore& split);

// {"trackers": [...every key, all and moving...], "not_run": [...]}.
OrderedJson PointTrackingJson(const benchmarks::SplitScore& split);

// The same table as HTML; "" without trackers.
std::string PointTrackingHtml(const benchmarks::SplitScore& split);

}  // namespace ft::reports
