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
#include <optional>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/npy.h"
#include "metrics/metric_suite.h"

namespace ft::benchmarks {

// The out-of-frame convention asked of `run-benchmark score` (metrics/clip_window.h): the frame
// size of the arrays' pixels and the margin in frame sizes.
struct ClipSpec {
  int width = 0;        // px
  int height = 0;       // px
  double margin = 1.0;  // frame sizes on every side
};

// "W,H" (or "WxH") of --clip-frame, "M" or "none" of --clip-margin; throw ft::InputError
// naming the flag. ParseClipMargin gives nullopt for "none".
ClipSpec ParseClipFrame(const std::string& text);
std::optional<double> ParseClipMargin(const std::string& text);
// The clip of `run-benchmark score` from its two flags (empty: not given): none without
// --clip-frame; --clip-margin alone, or "none" with --clip-frame, is an ft::InputError.
std::optional<ClipSpec> ClipFromFlags(const std::string& clip_frame,
                                      const std::string& clip_margin);

// The resolved flags of `run-benchmark score`.
struct ScoreConfig {
  std::filesystem::path gt;              // --gt
  std::filesystem::path pred;            // --pred
  std::filesystem::path objects;         // --objects (empty: none, and no lrtl)
  std::filesystem::path json;            // --json, the report
  std::string fvmd_accel = "reference";  // --fvmd-accel: reference | second-difference
  int threads = 0;                       // --threads, 0: all cores
  std::optional<ClipSpec> clip;          // --clip-frame, --clip-margin (none: as given)
};

// A non-owning view of one input array: the bytes of a loaded .npy file, or a caller's buffer
// (C order, native little-endian).
struct ArrayView {
  DType dtype = DType::kFloat32;
  std::vector<std::int64_t> shape;
  const void* data = nullptr;

  std::int64_t NumElements() const;
};
ArrayView ViewOf(const NpyArray& array);

// Validated arrays. The track views in Scenes() point into `gt_view` and `pred_view`: the
// arrays read from files (`gt`, `pred`), or a caller's buffers (then `gt`, `pred` are empty).
struct ScoreInputs {
  NpyArray gt;
  NpyArray pred;
  ArrayView gt_view;
  ArrayView pred_view;
  std::vector<std::int32_t> objects;  // S * Gy * Gx ids, empty without --objects
  metrics::FvmdAccel accel = metrics::FvmdAccel::kReference;
  std::optional<metrics::ClipWindow> clip;  // the out-of-frame clamp, if asked for

  std::int64_t NumScenes() const { return gt_view.shape[0]; }
  // One SceneTracks per scene, views into this object's arrays (keep them alive).
  std::vector<metrics::SceneTracks> Scenes() const;
};

// "'path' (--flag)": how the messages of `run-benchmark score` name an input file.
std::string ScoreInputName(const std::filesystem::path& path, const char* flag);

// The --fvmd-accel and --threads checks; returns the parsed variant. Throws ft::InputError.
metrics::FvmdAccel CheckScoreOptions(const std::string& fvmd_accel, int threads);

// The clamp window of --clip-frame and --clip-margin (nullopt without them). Throws
// ft::InputError for a non-positive size or a negative margin.
std::optional<metrics::ClipWindow> ScoreClipWindow(const std::optional<ClipSpec>& clip);

// Checks that `array`, read from `path` for flag `flag` ("--gt"), is float32
// [S, K, T, Gy, Gx, 2] with S, K >= 1, T >= 16, Gy, Gx >= 4, K * (T - 15) >= 2 clips per
// scene, and only finite values. Throws ft::InputError otherwise.
void ValidateTrackArray(const NpyArray& array, const std::filesystem::path& path, const char* flag);
// The same checks of a view; messages start with `name` (ScoreInputName(), or a caller's).
void ValidateTrackArray(const ArrayView& array, const std::string& name);

// Throws ft::InputError unless `pred` has the S, T, Gy, Gx of `gt` (K may differ).
void CheckSameTrackGrid(const ArrayView& pred, const std::string& pred_name, const ArrayView& gt,
                        const std::string& gt_name);

// Object ids as int32 from an integer array (uint8, int32 or int64) of shape [S, Gy, Gx] of
// `gt`; throws ft::InputError naming `name` for another dtype or shape or an id out of range.
std::vector<std::int32_t> CheckedObjectIds(const ArrayView& objects, const std::string& name,
                                           const ArrayView& gt);

// Reads and validates every input of `config` (shapes against each other too); throws
// ft::InputError / ft::IoError naming the offending file.
ScoreInputs LoadScoreInputs(const ScoreConfig& config);

// Computes the metric suite of loaded inputs on `threads` threads (0: all cores).
metrics::MetricSuiteResult Score(const ScoreInputs& inputs, int threads);

// LoadScoreInputs() then Score().
metrics::MetricSuiteResult ScoreArrays(const ScoreConfig& config);

// The report: the metric columns in their order (metrics/metric_columns.h: fvmd, fvmd_s,
// best_of_k, mse_min, mse_mean, mse_meant, lrtl only with objects, kappa, kappa_gt,
// energy_distance; NaN is null), then "config": the resolved inputs and flags, array shapes,
// version and git commit.
OrderedJson ScoreReport(const metrics::MetricSuiteResult& result, const ScoreInputs& inputs,
                        const ScoreConfig& config);

// The whole command: load, score, write the report to config.json atomically.
metrics::MetricSuiteResult RunScore(const ScoreConfig& config);

}  // namespace ft::benchmarks
