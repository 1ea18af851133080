#pragma once
// LRTL, the low-rank trajectory loss: how far each object's tracks are from a rigid
// (low-rank) motion. For a predicted sample and an object o >= 1 covering at least 8 grid
// points at frame 0, M is the n x 2T matrix whose row is one point's
// [x_0 .. x_{T-1}, y_0 .. y_{T-1}] (pixels, all frames, no centring), and
//   LRTL = ||M - M_5||_F = sqrt(sum of squared singular values beyond the fifth),
// M_5 being the rank-5 truncated SVD. Pixels; ~0 for rigid (even affine) motion, larger means
// objects deform or tear; smaller is better. Object 0 is the floor and is never scored.
#include <cstdint>
#include <vector>

#include "metrics/track_set.h"

namespace ft::metrics {

inline constexpr int kLrtlRank = 5;       // singular values kept
inline constexpr int kLrtlMinPoints = 8;  // smallest object scored, in grid points

// One LRTL value of a scene.
struct LrtlValue {
  std::int64_t sample = 0;  // predicted sample index i
  std::int32_t object = 0;  // object id o >= 1
  std::int64_t points = 0;  // n, grid points of the object
  double value = 0.0;       // ||M - M_5||_F, pixels
};

// ||M - M_5||_F of the n x 2T matrix built from `set` sample k and the grid points `points`
// (flat gy * Gx + gx indices). M_5 = M V5 V5^T with V5 the top-5 eigenvectors of M^T M (the
// top right singular vectors); the difference is formed from M's entries, so an exactly
// rigid motion gives ~1e-12 rather than the square root of rounding errors.
double LowRankResidual(const TrackSetView& set, std::int64_t k,
                       const std::vector<std::int64_t>& points);

// All LRTL values of one scene, ordered by sample then ascending object id. `objects` holds
// Gy * Gx non-negative object ids (row-major, frame 0). Samples run on up to `threads`
// threads; the values do not depend on the thread count. Empty if no object qualifies.
std::vector<LrtlValue> LrtlValues(const TrackSetView& pred, const std::int32_t* objects,
                                  int threads = 1);

// Mean of LrtlValues() (NaN if no object of the scene has 8 or more points).
double Lrtl(const TrackSetView& pred, const std::int32_t* objects, int threads = 1);

}  // namespace ft::metrics
