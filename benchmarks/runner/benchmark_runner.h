#pragma once
// The benchmark runner (docs/benchmark.md): per split, every method on every scene, scored
// with the metrics library.
//
// Work is cached per (method, scene) in REPORT_DIR/cache (prediction_cache.h): a re-run with
// the same arguments reuses every finished result; an interrupted run loses at most the
// scenes in flight. The runner writes nothing but cache files: the leaderboard files are the
// caller's (run-benchmark writes them with ft::reports once the run succeeded).
#include "benchmarks/runner/benchmark_result.h"
#include "benchmarks/runner/run_config.h"

namespace ft::benchmarks {

// Runs the benchmark. Throws ft::InputError on bad arguments, data or predictions,
// ft::IoError on file-system failures.
BenchmarkResult RunBenchmark(const RunConfig& config);

}  // namespace ft::benchmarks
