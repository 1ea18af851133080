#pragma once
// Occlusion accuracy (TAP-Vid): the fraction of evaluated (frame, point) entries whose
// predicted visibility equals the true one. Frames 1..T-1 of the points in the subset; in
// [0, 1], larger is better (docs/tapvid.md).
#include "metrics/point_tracks.h"

namespace ft::metrics {

// NaN when nothing is evaluated (an empty subset). Throws ft::InputError for a
// malformed pair (CheckPointTrackPair).
double OcclusionAccuracy(const PointTrackPair& pair);

}  // namespace ft::metrics
