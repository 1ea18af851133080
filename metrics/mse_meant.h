#pragma once
// mse_meant: the error of the mean trajectory, mean_j mse(mean_i P_i, G_j). Squared pixels,
// future frames only; smaller is better. By Jensen's inequality mse_meant <= mse_mean; a
// forecaster that hedges (blurs its samples towards the mean) does well here and poorly on
// the FVMD and Best-of-K.
#include <vector>

#include "metrics/track_set.h"

namespace ft::metrics {

// The mean trajectory of `set` (mean over samples, in double, samples summed in order):
// T * Gy * Gx * 2 values, layout of one sample.
std::vector<double> MeanTrajectory(const TrackSetView& set);

// mse_meant of one scene (T >= 2, same grid); `threads` splits the ground-truth samples.
double MseMeanT(const TrackSetView& pred, const TrackSetView& gt, int threads = 1);

}  // namespace ft::metrics
