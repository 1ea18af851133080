#pragma once
// mse_mean: the mean error of a random predicted sample against a random true future,
// mean_j mean_i mse(P_i, G_j). Squared pixels, future frames only; smaller is better.
#include "metrics/pairwise_mse.h"

namespace ft::metrics {

// mean of all entries (summed column by column, rows in order); throws
// ft::InputError if empty.
double MseMean(const PairwiseMse& pairwise);

// Convenience: MseMean(ComputePairwiseMse(pred, gt, threads)).
double MseMean(const TrackSetView& pred, const TrackSetView& gt, int threads = 1);

}  // namespace ft::metrics
