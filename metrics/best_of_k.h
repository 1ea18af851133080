#pragma once
// Best-of-K (the paper's metric): the smallest mse(P_i, G_j) over all pairs of a scene's
// predicted samples i and ground-truth futures j. Squared pixels, future frames only;
// 0 when some sample reproduces some true future exactly, smaller is better.
#include "metrics/pairwise_mse.h"

namespace ft::metrics {

// min over (i, j) of pairwise.At(i, j); throws ft::InputError if the matrix is empty.
double BestOfK(const PairwiseMse& pairwise);

// Convenience: BestOfK(ComputePairwiseMse(pred, gt, threads)).
double BestOfK(const TrackSetView& pred, const TrackSetView& gt, int threads = 1);

}  // namespace ft::metrics
