#include "metrics/energy_distance.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace ft::metrics {
namespace {

// Mean of sqrt(entry) over all entries, or over the off-diagonal ones.
double MeanDistance(const PairwiseMse& m, bool off_diagonal) {
  double sum = 0.0;
  for (std::int64_t i = 0; i < m.num_pred; ++i) {
    for (std::int64_t j = 0; j < m.num_gt; ++j) {
      if (!off_diagonal || i != j) sum += std::sqrt(m.At(i, j));
    }
  }
  const std::int64_t n = off_diagonal ? m.num_pred * (m.num_pred - 1) : m.num_pred * m.num_gt;
  return sum / static_cast<double>(n);
}

}  // namespace

double EnergyDistance(const PairwiseMse& cross, const PairwiseMse& pred_self,
                      const PairwiseMse& gt_self) {
  if (pred_self.num_pred != cross.num_pred || pred_self.num_gt != cross.num_pred ||
      gt_self.num_pred != cross.num_gt || gt_self.num_gt != cross.num_gt || cross.values.empty()) {
    throw InputError("metrics::EnergyDistance(): expected K x F, K x K and F x F matrices");
  }
  if (cross.num_pred < 2 || cross.num_gt < 2) return std::numeric_limits<double>::quiet_NaN();
  return 2.0 * MeanDistance(cross, false) - MeanDistance(pred_self, true) -
         MeanDistance(gt_self, true);
}

double EnergyDistance(const TrackSetView& pred, const TrackSetView& gt, int threads) {
  return EnergyDistance(ComputePairwiseMse(pred, gt, threads),
                        ComputeSelfPairwiseMse(pred, threads), ComputeSelfPairwiseMse(gt, threads));
}

}  // namespace ft::metrics
