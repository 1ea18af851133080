#pragma once
// The benchmark runner (`run-benchmark --data DIR --methods a,b --samples K --splits s,...
// --out REPORT_DIR --threads N`): per split, every method on every scene, scored with the
// metrics library; leaderboard files in REPORT_DIR.
//
// Work is cached per (method, scene): REPORT_DIR/cache/<split>/<scene>/<method slug>.npy holds
// the method's K samples and a .json beside it the key they were made under (method spec,
// K, seed, the scene's manifest checksums, and for external predictions the file's size and
// modification time). A re-run with the same arguments reuses every finished result; an
// interrupted run loses at most the scenes in flight. Leaderboard files are written only when
// everything succeeded (each atomically), and stale ones are removed when a run starts, so a
// failed run never leaves a leaderboard claiming success.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "benchmarks/forecaster_registry.h"
#include "core/json_io.h"
#include "metrics/metric_suite.h"

namespace ft::benchmarks {

struct RunConfig {
  std::filesystem::path data;                 // dataset root (dataset.json)
  std::vector<std::string> methods;           // method specs (forecaster_registry.h)
  int samples = 64;                           // K, samples per scene
  std::vector<std::string> splits;            // empty: every split of the dataset but train_split
  std::filesystem::path out = "leaderboard";  // report folder
  int threads = 0;                            // worker threads, 0: all cores
  std::string train_split = "train";          // nearest-neighbour's retrieval set
  std::filesystem::path checkpoints;          // LibTorch methods' checkpoints (empty: shipped)
  std::string fvmd_accel = "reference";       // reference | second-difference
  std::uint64_t seed = 0;  // benchmark seed (every method's sampling derives from it)
  int pictures = 6;        // scenes per split drawn in the HTML report
  // The embedded default: methods that cannot be resolved (e.g. no checkpoint) are skipped
  // with a note instead of failing the run.
  bool skip_unavailable = false;
  std::string title = "futuretracks leaderboard";
};

// The resolved config as JSON (recorded in leaderboard.json).
OrderedJson ToJson(const RunConfig& config);

// Scores of one method on one scene.
struct SceneScore {
  std::string id;
  metrics::MetricSuiteResult metrics;
  double predict_seconds = 0.0;  // when it was computed (also for cached results)
  bool cached = false;           // reused from an earlier run
};

// One method on one split.
struct MethodScore {
  std::string name;
  std::string spec;
  std::string description;
  bool privileged = false;
  bool floor = false;  // oracle-resim on the data's own engine: the ground-truth floor
  metrics::MetricSuiteResult metrics;
  std::vector<SceneScore> scenes;
  double predict_seconds = 0.0;  // summed over scenes
  double score_seconds = 0.0;
  int cached_scenes = 0;
};

// Sample 0 of a few tracks of one scene, for pictures: [T, points, 2] px.
struct TrackPicture {
  std::vector<float> xy;
};

// What the HTML report draws for one scene.
struct ScenePicture {
  std::string id;
  std::string image_png;  // frame 0, PNG bytes
  int width = 0;
  int height = 0;
  int frames = 0;
  int points = 0;                     // tracks drawn
  TrackPicture truth;                 // true future 0
  std::vector<TrackPicture> methods;  // per MethodScore, same order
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
  std::vector<ScenePicture> pictures;
};

struct BenchmarkResult {
  RunConfig config;
  std::vector<SplitScore> splits;
  std::vector<std::string> skipped;  // "forecaster: <reason>" (skip_unavailable only)
  OrderedJson versions;              // futuretracks, git commit, engines, Eigen, renderer
  double seconds = 0.0;              // wall time of the run
  int computed = 0;                  // (method, scene) predictions computed
  int reused = 0;                    // ... and reused from the cache
};

// Runs the benchmark and writes the leaderboard files into config.out. Throws ft::InputError
// on bad arguments, data or predictions (nothing written but cache files), ft::IoError on
// file-system failures.
BenchmarkResult RunBenchmark(const RunConfig& config);

}  // namespace ft::benchmarks
