#pragma once
// Scoring one method on one split: its cached samples of every scene against the true
// futures, with the metric suite (docs/metrics.md) over the split and per scene.
#include <vector>

#include "benchmarks/methods/method_registry.h"
#include "benchmarks/runner/benchmark_result.h"
#include "benchmarks/runner/eval_data.h"
#include "benchmarks/runner/prediction_cache.h"
#include "metrics/metric_suite.h"

namespace ft::benchmarks {

// One method's prediction for one scene: where its samples are and how they were made.
struct ScenePrediction {
  int scene = 0;  // index into EvalSplit::scenes
  CacheEntry cache;
  bool cached = false;   // reused from an earlier run
  double seconds = 0.0;  // prediction time
};

// The method's scores on `split`; `predictions` holds one entry per scene of the split, in
// scene order, every one on disk. Throws ft::InputError for a cache file of the wrong shape.
MethodScore ScoreMethod(const EvalSplit& split, const ResolvedMethod& method,
                        const std::vector<ScenePrediction>& predictions,
                        const metrics::MetricSuiteOptions& suite);

}  // namespace ft::benchmarks
