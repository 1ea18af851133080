#pragma once
// kappa: scene sample variance, a mode-collapse detector.
//   kappa(scene) = mean over samples k, frames t = 0..T-1 and grid points of
//                  ||X_k[t, gy, gx] - mean_k X_k[t, gy, gx]||^2
// in squared pixels. 0 when all samples are identical (collapse). Neither direction is
// "better" on its own: compare the predictions' kappa with the ground truth's kappa_gt
// (the same function applied to the true futures); a forecaster should match it.
#include "metrics/track_set.h"

namespace ft::metrics {

// kappa of one scene's samples (any K >= 1; a single sample gives 0). Double accumulation.
double Kappa(const TrackSetView& set);

}  // namespace ft::metrics
