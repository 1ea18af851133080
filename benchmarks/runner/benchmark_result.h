#pragma once
// What a benchmark run returns (benchmark_runner.h): per split and method the metric suite
// (docs/metrics.md) over all scenes and per scene, with timings and provenance. The report
// writers (reports/) turn it into the leaderboard files.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "benchmarks/runner/run_config.h"
#include "benchmarks/scoring/split_statistics.h"
#include "core/json_io.h"
#include "dataset/data_identity.h"
#include "metrics/metric_suite.h"
#include "metrics/tapvid_metrics.h"

namespace ft::benchmarks {

// Scores of one method on one scene.
struct SceneScore {
  std::string id;
  metrics::MetricSuiteResult metrics;
  double predict_seconds = 0.0;   // when it was computed (also for cached results)
  bool cached = false;            // reused from an earlier run
  std::filesystem::path samples;  // the cache file holding its K samples (prediction_cache.h)
};

// One method on one split.
struct MethodScore {
  std::string name;
  std::string spec;
  std::string description;
  bool privileged = false;
  bool floor = false;  // oracle-resim on the data's own engine: the ground-truth floor
  metrics::MetricSuiteResult metrics;
  MethodStatistics statistics;  // intervals and comparisons (split_statistics.h)
  // a learned method: what it was trained on, and how that differs from this split
  // (dataset::TrainingDataDifferences; empty: the same data)
  std::optional<dataset::DataIdentity> trained_on;
  std::vector<std::string> data_differences;
  std::vector<SceneScore> scenes;
  double predict_seconds = 0.0;  // summed over scenes
  double score_seconds = 0.0;
  int cached_scenes = 0;
};

// One point tracker on the true videos of one split (docs/tapvid.md): the TAP-Vid metrics,
// each the mean over the videos (scene x true future), over all points and over the points
// that truly move.
struct TrackerScore {
  std::string name;
  std::string description;
  bool external = false;
  metrics::TapVidMetrics all;
  metrics::TapVidMetrics moving;
  int videos = 0;             // scored over all points
  int videos_moving = 0;      // with at least one moving point (scored over moving points)
  double moving_share = 0.0;  // moving points / all points, over the videos
  double seconds = 0.0;       // tracking and scoring, summed over videos
};

struct SplitScore {
  std::string name;
  std::string engine;  // the data's engine
  std::string preset;
  int scenes = 0;
  std::int64_t futures = 0;  // true futures per scene
  int frames = 0;
  int grid_y = 0;
  int grid_x = 0;
  std::vector<MethodScore> methods;
  // "name: reason" for the methods that cannot run on this split (a method that reads frame 1
  // on a split that did not keep it: method_availability.h); they have no row
  std::vector<std::string> methods_not_run;
  // the point-tracking table: the trackers run, and "name: reason" for those that could not
  // run on this split (a built-in tracker that needs frames the split did not keep)
  std::vector<TrackerScore> trackers;
  std::vector<std::string> trackers_not_run;
};

struct BenchmarkResult {
  RunConfig config;                  // as run: splits and methods resolved
  std::vector<SplitScore> splits;    // empty for a shard run (config.shard.count > 1)
  std::vector<std::string> skipped;  // "forecaster: <reason>" (skip_unavailable only)
  // for stderr: "forecaster on eval-id: trained on other data (generator 0.1.0, evaluated on
  // 0.3.0)", one per (split, method) whose rows are marked
  std::vector<std::string> warnings;
  OrderedJson versions;  // futuretracks, git commit, engines, Eigen, renderer
  double seconds = 0.0;  // wall time of the run
  int computed = 0;      // (method, scene) predictions computed
  int reused = 0;        // ... and reused from the cache
  int other_shards = 0;  // ... and left to the other shards (shard runs only)
};

}  // namespace ft::benchmarks
