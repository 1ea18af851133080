#include "metrics/best_of_k.h"

#include <algorithm>

#include "core/error.h"

namespace ft::metrics {

double BestOfK(const PairwiseMse& pairwise) {
  if (pairwise.values.empty()) throw InputError("metrics::BestOfK(): empty matrix");
  return *std::min_element(pairwise.values.begin(), pairwise.values.end());
}

double BestOfK(const TrackSetView& pred, const TrackSetView& gt, int threads) {
  return BestOfK(ComputePairwiseMse(pred, gt, threads));
}

}  // namespace ft::metrics
