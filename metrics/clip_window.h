#pragma once
// The out-of-frame convention of the leaderboard (docs/metrics.md, "Points far outside the
// frame"): before any metric, every track coordinate of the predictions and of the truth is
// clamped to the frame extended by `margin` frame sizes on every side,
//   x in [-margin W, (1 + margin) W],  y in [-margin H, (1 + margin) H]   (pixels),
// so that a point passing close to the camera plane (projected to 10^5 px) counts as a point
// just beyond that window. The dataset's tracks stay exact; only the scoring clamps.
#include <vector>

#include "metrics/track_set.h"

namespace ft::metrics {

struct ClipWindow {
  float x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;  // pixels, inclusive

  // The frame of width x height pixels extended by `margin` frame sizes on every side
  // (margin 1: [-W, 2W] x [-H, 2H]). Throws ft::InputError for a non-positive size or
  // a negative or non-finite margin.
  static ClipWindow Frame(int width, int height, double margin = 1.0);
};

// The floats of `set` (K * T * Gy * Gx * 2, its layout) with every x and y clamped to `window`.
std::vector<float> ClampedCopy(const TrackSetView& set, const ClipWindow& window);

}  // namespace ft::metrics
