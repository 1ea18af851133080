#pragma once
// The runner's plan (runner/benchmark_runner.h): what a run will do, decided and checked
// before any prediction is made. The flags checked, the splits to score, every method
// resolved once, which method runs on which split, each scene's input, and every (split,
// method, scene) prediction with its cache slot, split into what is cached, what this shard
// makes and what other shards make.
#include <cstddef>
#include <string>
#include <vector>

#include "benchmarks/methods/forecast_method.h"
#include "benchmarks/methods/method_registry.h"
#include "benchmarks/runner/eval_data.h"
#include "benchmarks/runner/run_config.h"
#include "benchmarks/scoring/method_scoring.h"
#include "dataset/manifest.h"
#include "metrics/fvmd_features.h"

namespace ft::benchmarks {

// The run's predictions: [split][method][scene]; none for a method not run on the split.
using Plan = std::vector<std::vector<std::vector<ScenePrediction>>>;

// Per split and method, why the method cannot run there ("" when it can: NotRunReason).
using NotRun = std::vector<std::vector<std::string>>;

// One prediction still to make: indices into the splits, the methods and the split's scenes.
struct Todo {
  int split = 0;
  int method = 0;
  int scene = 0;
};

// Checks the run's flags that need no data (--data is a dataset, --shard, --methods,
// --samples, --fvmd-accel with --threads, --out); ft::InputError naming the flag. Returns the
// FVMD feature path the flags ask for.
metrics::FvmdAccel ValidateRunConfig(const RunConfig& config);

// The splits to score: as asked (--splits, each once), or every split of `manifest` but the
// training one; ft::InputError when a split is listed twice or there is none to score.
std::vector<std::string> EvalSplitNames(const RunConfig& config, const dataset::Manifest& manifest);

// Every method spec resolved once (each name once: a repeat is an ft::InputError); with
// config.skip_unavailable a spec that cannot be resolved is noted in *skipped ("<spec>:
// <why>") instead of failing the run. ft::InputError when none is left.
std::vector<ResolvedMethod> ResolveMethods(const RunConfig& config,
                                           std::vector<std::string>* skipped);

// The input of a method that reads `needs` for one scene: frame 0, the camera, the query grid
// (core/query_grid.h), T, K = config.samples, the scene's seed SceneSeed(config.seed, split,
// index); frame 1 and the true scene only where `needs` asks for them.
ForecastInput MakeInput(const EvalSplit& split, const EvalScene& scene, const RunConfig& config,
                        const MethodInputs& needs);

// Which method runs on which split, from what each reads and each split kept; an
// ft::InputError listing the reasons when no method can run on any split.
NotRun DecideNotRun(const std::vector<EvalSplit>& splits,
                    const std::vector<ResolvedMethod>& methods);

// Runs every method's check_input on every scene it will run on, before any work; returns
// the number of predictions of the run (every shard's).
std::size_t CheckMethodInputs(const RunConfig& config, const std::vector<EvalSplit>& splits,
                              const std::vector<ResolvedMethod>& methods, const NotRun& not_run);

// Every (split, method, scene) that runs, in that order, with its cache slot (under
// config.out) and whether it is cached. Each uncached one is this shard's (appended to *todo)
// when config.shard owns its place in that order, else counted in *other_shards.
Plan PlanPredictions(const RunConfig& config, const std::vector<EvalSplit>& splits,
                     const std::vector<ResolvedMethod>& methods, const NotRun& not_run,
                     std::vector<Todo>* todo, int* other_shards);

}  // namespace ft::benchmarks
