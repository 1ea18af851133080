#pragma once
// The energy distance between a scene's predicted futures x_1..x_K and its true futures
// y_1..y_F (docs/metrics.md), a proper score of the whole predicted distribution:
//   ED = 2/(K F) sum_{i,j} d(x_i, y_j) - 1/(K (K-1)) sum_{i != i'} d(x_i, x_i')
//                                      - 1/(F (F-1)) sum_{j != j'} d(y_j, y_j')
// with d(a, b) = sqrt(mse(a, b)), the RMS point distance in pixels over the future frames
// t = 1..T-1 and all grid points (metrics/pairwise_mse.h). The unbiased form: its expectation
// is 0 when the predictions are drawn from the true distribution, so a value may be slightly
// negative. Pixels, lower is better; NaN when K < 2 or F < 2 (a within-set term needs pairs).
#include "metrics/pairwise_mse.h"
#include "metrics/track_set.h"

namespace ft::metrics {

// From the three matrices of pairwise mse: predictions against truth (K x F), predictions
// against themselves (K x K) and truth against itself (F x F). Sums run in index order.
double EnergyDistance(const PairwiseMse& cross, const PairwiseMse& pred_self,
                      const PairwiseMse& gt_self);

// The same from the track sets (T >= 2, same grid), the matrices on up to `threads` threads
// (<= 0: all cores); bit-identical for any thread count.
double EnergyDistance(const TrackSetView& pred, const TrackSetView& gt, int threads = 1);

}  // namespace ft::metrics
