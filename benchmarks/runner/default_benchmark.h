#pragma once
// The embedded default: `run-benchmark` with no arguments. It generates (once) two small
// evaluation splits (eval-id on movi-a, eval-ood on movi-a-ood) and a small training split
// into a cache folder, then runs every built-in method that needs no argument (those that
// cannot be resolved, or read frames the data did not keep, are listed as not run). The result
// goes back to the caller (run-benchmark writes its leaderboard).
#include <filesystem>
#include <string>

#include "benchmarks/runner/benchmark_result.h"
#include "benchmarks/runner/run_config.h"

namespace ft::benchmarks {

struct DefaultBenchmarkConfig {
  std::filesystem::path cache = ".cache/futuretracks/default-eval";  // generated data
  std::filesystem::path out = "leaderboard";  // report folder (holds the prediction cache)
  int threads = 0;                            // 0: all cores
  // sizes: the whole default run stays around two minutes on 2 cores (docs/benchmark.md)
  int eval_scenes = 8;     // eval-id scenes
  int ood_scenes = 8;      // eval-ood scenes (movi-a-ood shapes)
  int futures = 32;        // true futures per eval scene = samples per method
  int train_scenes = 128;  // train split (nearest-neighbour's retrieval set), 1 future each
  std::uint64_t seed = 1;  // dataset seed
  std::string engine;      // empty: bullet when compiled in, else the first engine
};

// Generates the cached data unless a complete copy made with the same settings by this
// generator version is there (its dataset.json records both); returns true if it generated.
// Writes into a staging folder that replaces `config.cache` only when complete.
bool EnsureDefaultData(const DefaultBenchmarkConfig& config);

// The runner's config for the default data.
RunConfig DefaultRunConfig(const DefaultBenchmarkConfig& config);

// EnsureDefaultData() then RunBenchmark(DefaultRunConfig()).
BenchmarkResult RunDefaultBenchmark(const DefaultBenchmarkConfig& config);

}  // namespace ft::benchmarks
