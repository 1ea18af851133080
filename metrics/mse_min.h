#pragma once
// mse_min (coverage): every true future's closest predicted sample, averaged over the true
// futures: mean_j min_i mse(P_i, G_j). Squared pixels, future frames only; smaller is better.
// A forecaster scores well only if its samples cover all the modes of the future.
#include "metrics/pairwise_mse.h"

namespace ft::metrics {

// mean over columns j of the column minimum; throws ft::InputError if empty.
double MseMin(const PairwiseMse& pairwise);

// Convenience: MseMin(ComputePairwiseMse(pred, gt, threads)).
double MseMin(const TrackSetView& pred, const TrackSetView& gt, int threads = 1);

}  // namespace ft::metrics
