#pragma once
// The full metric suite for one method on one evaluation split: every metric of docs/metrics.md
// from the same arrays, as `run-benchmark score` reports them.
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "metrics/clip_window.h"
#include "metrics/fvmd_features.h"
#include "metrics/track_set.h"

namespace ft::metrics {

// One scene: the method's samples, the true futures (same T, Gy, Gx; K may differ) and,
// optionally, the frame-0 object id of each grid point (Gy * Gx, row-major, 0 = floor).
struct SceneTracks {
  TrackSetView pred;
  TrackSetView gt;
  const std::int32_t* objects = nullptr;  // either set for every scene or for none
};

struct MetricSuiteOptions {
  FvmdAccel accel = FvmdAccel::kReference;  // FVMD acceleration variant
  int threads = 0;                          // worker threads, <= 0: all cores
  // the out-of-frame convention: clamp every coordinate of both sides to this window before
  // any metric (metrics/clip_window.h); none: the arrays as given
  std::optional<ClipWindow> clip;
};

// Averages over scenes (LRTL: over all scored (scene, sample, object) triples).
// Units and directions: see each metric's header.
struct MetricSuiteResult {
  double fvmd = std::numeric_limits<double>::quiet_NaN();       // lower is better
  double fvmd_s = std::numeric_limits<double>::quiet_NaN();     // lower is better
  double best_of_k = std::numeric_limits<double>::quiet_NaN();  // px^2, lower is better
  double mse_min = std::numeric_limits<double>::quiet_NaN();    // px^2, lower is better
  double mse_mean = std::numeric_limits<double>::quiet_NaN();   // px^2, lower is better
  double mse_meant = std::numeric_limits<double>::quiet_NaN();  // px^2, lower is better
  // px, lower is better; set only when objects were given (NaN if no object of any scene
  // has 8 or more grid points)
  std::optional<double> lrtl;
  std::int64_t lrtl_count = 0;  // (scene, sample, object) triples scored
  double kappa = std::numeric_limits<double>::quiet_NaN();            // px^2, compare with kappa_gt
  double kappa_gt = std::numeric_limits<double>::quiet_NaN();         // px^2
  double energy_distance = std::numeric_limits<double>::quiet_NaN();  // px, lower is better
};

// Computes the suite (T >= 16, Gy, Gx >= 4, at least 2 clips per set). Results are
// bit-identical for any thread count. Throws ft::InputError on a contract violation.
// With `per_scene`, also each scene's own suite, from the same pass: what the suite of that
// scene alone would give (its fvmd and fvmd_s are both the scene's Frechet distance, the one
// averaged into fvmd_s).
MetricSuiteResult ComputeMetricSuite(const std::vector<SceneTracks>& scenes,
                                     const MetricSuiteOptions& options = {},
                                     std::vector<MetricSuiteResult>* per_scene = nullptr);

}  // namespace ft::metrics
