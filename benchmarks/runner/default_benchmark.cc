#include "benchmarks/runner/default_benchmark.h"

#include <algorithm>

#include "benchmarks/methods/method_registry.h"
#include "benchmarks/runner/benchmark_runner.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parallel_for.h"
#include "core/version.h"
#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "generator/generate_config.h"
#include "generator/generator.h"
#include "sim/engine_registry.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

namespace {

std::string DefaultEngine(const DefaultBenchmarkConfig& config) {
  if (!config.engine.empty()) return config.engine;
  const auto& engines = sim::Engines();
  if (engines.Contains("bullet")) return "bullet";
  if (engines.entries().empty()) throw InputError("run-benchmark: no physics engine compiled in");
  return engines.entries().front().name;
}

std::vector<generator::GenerateConfig> SplitConfigs(const DefaultBenchmarkConfig& config,
                                                    const fs::path& out) {
  generator::GenerateConfig eval;
  eval.out = out;
  eval.split = "eval-id";
  eval.preset = "movi-a";
  eval.scenes = config.eval_scenes;
  eval.futures = config.futures;
  eval.engine = DefaultEngine(config);
  eval.seed = config.seed;
  eval.frames = dataset::FramesKept::kFirst;
  eval.threads = ResolveThreads(config.threads);
  // out-of-distribution shapes (the paper's second table), same rig and sizes
  generator::GenerateConfig ood = eval;
  ood.split = "eval-ood";
  ood.preset = "movi-a-ood";
  ood.scenes = config.ood_scenes;
  generator::GenerateConfig train = eval;
  train.split = "train";
  train.scenes = config.train_scenes;
  train.futures = 1;
  return {eval, ood, train};
}

// Whether `dir` holds every split, complete, made with exactly these settings by this
// generator version (a version is bumped whenever the outputs change).
bool Complete(const fs::path& dir, const std::vector<generator::GenerateConfig>& configs) {
  if (!fs::is_regular_file(dataset::ManifestPath(dir))) return false;
  try {
    const dataset::Manifest m = dataset::Manifest::Read(dir);
    if (m.generator_version() != kVersion) return false;
    for (const auto& c : configs) {
      if (!m.HasSplit(c.split)) return false;
      const dataset::SplitEntry& s = m.Split(c.split);
      if (s.config != generator::OutputDefiningJson(c)) return false;
      if (static_cast<int>(s.scenes.size()) != c.scenes) return false;
      for (const dataset::SceneEntry& scene : s.scenes) {
        if (!fs::is_directory(dataset::SceneDir(dir, c.split, scene.id))) return false;
      }
    }
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

}  // namespace

bool EnsureDefaultData(const DefaultBenchmarkConfig& config) {
  if (Complete(config.cache, SplitConfigs(config, config.cache))) return false;

  // generate into a staging folder beside the cache, then swap it in
  fs::path staging = config.cache;
  staging += ".staging";
  std::error_code ec;
  fs::remove_all(staging, ec);
  for (const auto& c : SplitConfigs(config, staging)) generator::GenerateDataset(c);
  fs::create_directories(
      config.cache.parent_path().empty() ? fs::path(".") : config.cache.parent_path(), ec);
  CommitDirectory(staging, config.cache);
  return true;
}

RunConfig DefaultRunConfig(const DefaultBenchmarkConfig& config) {
  RunConfig run;
  run.data = config.cache;
  // the baselines, the learned methods, then the privileged references
  run.methods = DefaultMethodNames();
  run.samples = config.futures;
  run.splits = {"eval-id", "eval-ood"};
  run.out = config.out;
  run.threads = config.threads;
  run.train_split = "train";
  run.skip_unavailable = true;
  return run;
}

BenchmarkResult RunDefaultBenchmark(const DefaultBenchmarkConfig& config) {
  EnsureDefaultData(config);
  return RunBenchmark(DefaultRunConfig(config));
}

}  // namespace ft::benchmarks
