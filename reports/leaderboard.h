#pragma once
// The leaderboard files of a benchmark run (docs/benchmark.md):
//   leaderboard.md    a table per split like the paper's Table 3 (FVMD, FVMD(S), Best-of-K,
//                     LRTL), plus mse_min / mse_mean / mse_meant and kappa
//   leaderboard.csv   one row per (split, method): split, method, fvmd, fvmd_s, best_of_k,
//                     mse_min, mse_mean, mse_meant, lrtl, kappa, kappa_gt
//   leaderboard.json  everything, per split and per scene, with config, versions, timings
//   leaderboard.html  self-contained: the tables, metric charts (inline SVG) and sampled
//                     trajectories over frame 0 per method and scene (inline PNG + SVG,
//                     blue -> purple -> pink with time)
// Privileged rows (oracles) are marked; the oracle on the data's own engine is the floor.
//
// A leaderboard claims a successful run: RemoveLeaderboard clears the folder's files when a
// run starts, WriteLeaderboard writes all four (atomically) only once it succeeded.
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "metrics/metric_columns.h"
#include "reports/report.h"

namespace ft::reports {

// The four files' paths in `out`, in the order above.
std::vector<std::filesystem::path> LeaderboardFiles(const std::filesystem::path& out);

// The CSV header: split, method, then the metric columns (metrics/metric_columns.h).
std::string LeaderboardCsvHeader();

// A metric column's heading in a split's table: its title, and for a column read against a
// reference the reference's value ("kappa (GT 448.4)").
std::string ColumnHeading(const benchmarks::SplitScore& split, const metrics::MetricColumn& column);

std::string LeaderboardMarkdown(const Report& report);
std::string LeaderboardCsv(const Report& report);
OrderedJson LeaderboardJson(const Report& report);
std::string LeaderboardHtml(const Report& report);

// The sentence that states the run's out-of-frame convention (RunConfig::clip_margin).
std::string ClipNote(const benchmarks::RunConfig& config);

// The note of a row whose method was trained on other data than it is evaluated on
// ("trained on other data than it is evaluated on (generator 0.1.0, evaluated on 0.3.0)").
std::string DataNote(const benchmarks::MethodScore& m);

// A metric value as the tables print it: 3-4 significant digits, "n/a" for NaN.
std::string FormatMetric(double value);

// `s` with &, <, > and " escaped for HTML text and attributes.
std::string HtmlEscape(const std::string& s);

// Removes the four files from `out` if they are there (a stale leaderboard of an earlier run
// must not outlive a failing one). Throws ft::IoError.
void RemoveLeaderboard(const std::filesystem::path& out);

// Writes the four files into `out`: each is first written completely under a temporary
// name, then all are renamed into place, so no file is ever half-written and a failure
// before the renames leaves none. Throws ft::IoError.
void WriteLeaderboard(const Report& report, const std::filesystem::path& out);

}  // namespace ft::reports
