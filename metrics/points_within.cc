#include "metrics/points_within.h"

#include <limits>

namespace ft::metrics {

double PointsWithin(const PointTrackPair& pair, double threshold) {
  CheckPointTrackPair(pair);
  std::int64_t visible = 0, correct = 0;
  for (int t = 1; t < pair.gt.frames; ++t) {
    for (int p = 0; p < pair.gt.points; ++p) {
      if (!pair.InSubset(p) || !pair.gt.Visible(t, p)) continue;
      ++visible;
      if (pair.Within(t, p, threshold)) ++correct;
    }
  }
  if (visible == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(correct) / static_cast<double>(visible);
}

}  // namespace ft::metrics
