#pragma once
// The one table of the metric suite's values (docs/metrics.md): key, heading, unit, which way is
// better, and how to read each from a MetricSuiteResult. Every writer of scores takes its
// columns from here: `run-benchmark score` and the Python `score` (the report keys), and the
// leaderboard's markdown, CSV, JSON and HTML (columns, charts, intervals). Adding a metric
// means one row here (docs/architecture.md, "Adding a metric").
#include <cstdint>
#include <vector>

#include "metrics/metric_suite.h"

namespace ft::metrics {

// How a metric is read.
enum class Better {
  kLower,           // lower is better
  kMatchReference,  // closest to its reference column is better (kappa against kappa_gt)
  kNone,            // a reference value, not a score
};

struct MetricColumn {
  const char* key;    // JSON key and CSV column
  const char* title;  // table heading, with its direction arrow
  const char* unit;   // "px²", "px" or "" (dimensionless)
  Better better;
  double (*get)(const MetricSuiteResult&);  // NaN where the value does not exist
  // optional: the count the value averages over, written as "<key>_count" where a writer
  // records counts (nullptr: none)
  std::int64_t (*count)(const MetricSuiteResult&) = nullptr;
  // the position in the leaderboard's tables and charts (0 first); -1: not a table column
  int table_position = -1;
  // the value is a mean over scenes (per-scene values exist), so it has a bootstrap interval
  bool per_scene = true;
  // kMatchReference: the key of the column it is read against
  const char* reference = nullptr;
  // optional: whether the value was computed at all (lrtl needs object ids); a report
  // leaves an uncomputed value out where it can (nullptr: always computed)
  bool (*computed)(const MetricSuiteResult&) = nullptr;
};

// Every column, in the order of the report keys (the CSV's and JSON's order).
const std::vector<MetricColumn>& MetricColumns();

// The columns of the leaderboard's tables and charts, in table order.
std::vector<const MetricColumn*> TableColumns();

// The index of `column` in MetricColumns() (a reference into that table).
std::size_t ColumnIndex(const MetricColumn& column);

// The column with this key; nullptr if there is none.
const MetricColumn* FindMetricColumn(const char* key);

// The column a leaderboard ranks its rows by unless asked otherwise: fvmd_s.
const MetricColumn& HeadlineColumn();

// What ranks methods on `column`, lower first: the value of a lower-is-better column, the
// distance from the reference's value for a column read against a reference (|kappa -
// kappa_gt|); NaN for a reference column or a value that does not exist.
double RankingFigure(const MetricColumn& column, const MetricSuiteResult& m);

}  // namespace ft::metrics
