#pragma once
// What a benchmark run is asked to do (`run-benchmark --data DIR --methods a,b --samples K
// --splits s,... --out REPORT_DIR --threads N`, docs/benchmark.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/shard.h"

namespace ft::benchmarks {

struct RunConfig {
  std::filesystem::path data;        // dataset root (dataset.json)
  std::vector<std::string> methods;  // method specs (methods/method_registry.h)
  // built-in point trackers of the point-tracking table (tracker_registry.h); external
  // trackers come from `methods` (external-tracker:<name>=<dir>)
  std::vector<std::string> trackers = {"static", "dis-flow"};
  int samples = 64;                           // K, samples per scene
  std::vector<std::string> splits;            // empty: every split of the dataset but train_split
  std::filesystem::path out = "leaderboard";  // report folder (holds the prediction cache)
  int threads = 0;                            // worker threads, 0: all cores
  std::string train_split = "train";          // nearest-neighbour's retrieval set
  std::filesystem::path checkpoints;          // LibTorch methods' checkpoints (empty: shipped)
  std::string fvmd_accel = "reference";       // reference | second-difference
  // the out-of-frame convention (metrics/clip_window.h): before scoring, every coordinate is
  // clamped to the frame extended by this many frame sizes on every side; none: as given
  std::optional<double> clip_margin = 1.0;
  std::uint64_t seed = 0;  // benchmark seed (every method's sampling derives from it)
  // --shard i/N: make only this share of the (split, method, scene) predictions (the g-th in
  // split, method, scene order belongs to shard g % N) into the shared cache, and score
  // nothing; a later run without a shard finds them all cached and scores.
  Shard shard;
  // The embedded default: methods that cannot be resolved (e.g. no checkpoint) are skipped
  // with a note instead of failing the run.
  bool skip_unavailable = false;
};

// The run config as leaderboard.json records it ("config"), every field but `shard`: a
// leaderboard is written by an unsharded run only.
OrderedJson RunConfigJson(const RunConfig& config);

}  // namespace ft::benchmarks
