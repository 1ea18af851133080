#include "metrics/mse_mean.h"

#include "core/error.h"

namespace ft::metrics {

double MseMean(const PairwiseMse& pairwise) {
  if (pairwise.values.empty()) throw InputError("metrics::MseMean(): empty matrix");
  double sum = 0.0;
  for (std::int64_t j = 0; j < pairwise.num_gt; ++j) {
    double column = 0.0;
    for (std::int64_t i = 0; i < pairwise.num_pred; ++i) column += pairwise.At(i, j);
    sum += column / static_cast<double>(pairwise.num_pred);
  }
  return sum / static_cast<double>(pairwise.num_gt);
}

double MseMean(const TrackSetView& pred, const TrackSetView& gt, int threads) {
  return MseMean(ComputePairwiseMse(pred, gt, threads));
}

}  // namespace ft::metrics
