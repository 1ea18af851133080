#include "metrics/occlusion_accuracy.h"

#include <limits>

namespace ft::metrics {

double OcclusionAccuracy(const PointTrackPair& pair) {
  CheckPointTrackPair(pair);
  std::int64_t agree = 0;
  for (int t = 1; t < pair.gt.frames; ++t) {
    for (int p = 0; p < pair.gt.points; ++p) {
      if (pair.InSubset(p) && pair.gt.Visible(t, p) == pair.pred.Visible(t, p)) ++agree;
    }
  }
  const std::int64_t evaluated = EvaluatedEntries(pair);
  if (evaluated == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(agree) / static_cast<double>(evaluated);
}

}  // namespace ft::metrics
