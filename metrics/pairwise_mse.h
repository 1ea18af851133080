#pragma once
// Mean squared error between track grids, over the future frames t = 1..T-1 only (frame 0 is
// the conditioning frame, identical by construction):
//   mse(A, B) = 1 / ((T - 1) Gy Gx) * sum_{t >= 1, gy, gx} ||A[t, gy, gx] - B[t, gy, gx]||^2
// in squared pixels; 0 for identical grids, larger is worse. Differences are taken in double
// and accumulated in double.
#include <cstdint>
#include <vector>

#include "metrics/track_set.h"

namespace ft::metrics {

// mse(P_i, G_j) for every predicted sample i and ground-truth sample j of one scene.
struct PairwiseMse {
  std::int64_t num_pred = 0;   // rows, K_pred
  std::int64_t num_gt = 0;     // columns, K_gt
  std::vector<double> values;  // row-major [num_pred, num_gt], squared pixels

  double At(std::int64_t i, std::int64_t j) const {
    return values[static_cast<std::size_t>(i * num_gt + j)];
  }
};

// mse of two single track grids `a` and `b` of T frames and `num_points` points each
// (each T * num_points * 2 floats, layout as in TrackSetView). Needs T >= 2.
double Mse(const float* a, const float* b, std::int64_t num_frames, std::int64_t num_points);

// The K_pred x K_gt matrix of one scene (T >= 2, same grid). Rows are computed on up to
// `threads` threads (<= 0: all cores); every entry is bit-identical for any thread count.
PairwiseMse ComputePairwiseMse(const TrackSetView& pred, const TrackSetView& gt, int threads = 1);

// The K x K matrix of one set against itself: each pair i < j computed once and mirrored (the
// diagonal is 0), bit-identical to ComputePairwiseMse(set, set, threads) in half the work.
PairwiseMse ComputeSelfPairwiseMse(const TrackSetView& set, int threads = 1);

}  // namespace ft::metrics
