#include "metrics/jaccard.h"

#include <limits>

namespace ft::metrics {

double Jaccard(const PointTrackPair& pair, double threshold) {
  CheckPointTrackPair(pair);
  std::int64_t true_positives = 0, visible = 0, false_positives = 0;
  for (int t = 1; t < pair.gt.frames; ++t) {
    for (int p = 0; p < pair.gt.points; ++p) {
      if (!pair.InSubset(p)) continue;
      const bool truly_visible = pair.gt.Visible(t, p);
      const bool predicted_visible = pair.pred.Visible(t, p);
      const bool within = pair.Within(t, p, threshold);
      visible += truly_visible ? 1 : 0;
      if (predicted_visible && truly_visible && within) ++true_positives;
      if (predicted_visible && (!truly_visible || !within)) ++false_positives;
    }
  }
  const std::int64_t denominator = visible + false_positives;
  if (denominator == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(true_positives) / static_cast<double>(denominator);
}

}  // namespace ft::metrics
