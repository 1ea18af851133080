#pragma once
// A benchmark result as the leaderboard presents it: the result, the report's own options
// (title, how many scenes per split are drawn) and the pictures drawn.
#include <string>
#include <vector>

#include "benchmarks/runner/benchmark_result.h"
#include "reports/pictures.h"

namespace ft::reports {

struct ReportOptions {
  std::string title = "futuretracks leaderboard";
  int pictures = 6;  // scenes per split drawn in the HTML report
};

// ft::InputError for options no report can be made with (a negative picture count).
void CheckReportOptions(const ReportOptions& options);

struct Report {
  benchmarks::BenchmarkResult result;
  ReportOptions options;
  std::vector<std::vector<ScenePicture>> pictures;  // per split of the result
};

// The report of `result`: its pictures read from the result's dataset and prediction cache.
Report MakeReport(benchmarks::BenchmarkResult result, const ReportOptions& options);

// The run's config with the report's options, as leaderboard.json records it.
OrderedJson ConfigJson(const Report& report);

}  // namespace ft::reports
