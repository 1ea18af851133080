#include "metrics/mse_min.h"

#include <algorithm>

#include "core/error.h"

namespace ft::metrics {

double MseMin(const PairwiseMse& pairwise) {
  if (pairwise.values.empty()) throw InputError("metrics::MseMin(): empty matrix");
  double sum = 0.0;
  for (std::int64_t j = 0; j < pairwise.num_gt; ++j) {
    double best = pairwise.At(0, j);
    for (std::int64_t i = 1; i < pairwise.num_pred; ++i) best = std::min(best, pairwise.At(i, j));
    sum += best;
  }
  return sum / static_cast<double>(pairwise.num_gt);
}

double MseMin(const TrackSetView& pred, const TrackSetView& gt, int threads) {
  return MseMin(ComputePairwiseMse(pred, gt, threads));
}

}  // namespace ft::metrics
