#pragma once
// `run-benchmark score`: scores arrays of track forecasts given as .npy files, without the
// rest of the suite (docs/metrics.md, "Scoring your own arrays").
//   --gt GT.npy       float32 [S, K_gt, T, Gy, Gx, 2]   true futures, pixels
//   --pred PRED.npy   float32 [S, K_pred, T, Gy, Gx, 2] the method's samples (K may differ)
//   --objects OBJ.npy integer [S, Gy, Gx] (uint8, int32 or int64) frame-0 object ids, optional
// Every problem with the inputs is an ft::InputError naming the file and what was expected;
// the JSON report is written atomically, so a failed run leaves no partial file behind.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/npy.h"
#include "metrics/metric_suite.h"

namespace ft::benchmarks {

// The resolved flags of `run-benchmark score`.
struct ScoreConfig {
  std::filesystem::path gt;              // --gt
  std::filesystem::path pred;            // --pred
  std::filesystem::path objects;         // --objects (empty: none, and no lrtl)
  std::filesystem::path json;            // --json, the report
  std::string fvmd_accel = "reference";  // --fvmd-accel: reference | second-difference
  int threads = 0;                       // --threads, 0: all cores
};

// Loaded, validated arrays. The track views in Scenes() point into `gt` and `pred`.
struct ScoreInputs {
  NpyArray gt;
  NpyArray pred;
  std::vector<std::int32_t> objects;  // S * Gy * Gx ids, empty without --objects
  metrics::FvmdAccel accel = metrics::FvmdAccel::kReference;

  std::int64_t NumScenes() const { return gt.shape[0]; }
  // One SceneTracks per scene, views into this object (keep it alive and unmoved).
  std::vector<metrics::SceneTracks> Scenes() const;
};

// Checks that `array`, read from `path` for flag `flag` ("--gt"), is float32
// [S, K, T, Gy, Gx, 2] with S, K >= 1, T >= 16, Gy, Gx >= 4, K * (T - 15) >= 2 clips per
// scene, and only finite values. Throws ft::InputError otherwise.
void ValidateTrackArray(const NpyArray& array, const std::filesystem::path& path, const char* flag);

// Reads and validates every input of `config` (shapes against each other too); throws
// ft::InputError / ft::IoError naming the offending file.
ScoreInputs LoadScoreInputs(const ScoreConfig& config);

// Computes the metric suite of loaded inputs on `threads` threads (0: all cores).
metrics::MetricSuiteResult Score(const ScoreInputs& inputs, int threads);

// LoadScoreInputs() then Score().
metrics::MetricSuiteResult ScoreArrays(const ScoreConfig& config);

// The report: the metric keys of docs/metrics.md in its order (fvmd, fvmd_s, best_of_k, mse_min,
// mse_mean, mse_meant, lrtl only with objects, kappa, kappa_gt; a NaN lrtl is null), then
// "config": the resolved inputs and flags, array shapes, version and git commit.
OrderedJson ScoreReport(const metrics::MetricSuiteResult& result, const ScoreInputs& inputs,
                        const ScoreConfig& config);

// The whole command: load, score, write the report to config.json atomically.
metrics::MetricSuiteResult RunScore(const ScoreConfig& config);

}  // namespace ft::benchmarks
