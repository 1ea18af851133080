#pragma once
// Points within a threshold (TAP-Vid's pts_within_{d}): among the evaluated entries where the
// point is truly visible, the fraction whose predicted position lies strictly within d pixels
// of the true one (256 x 256 frame), whatever visibility was predicted. In [0, 1], larger is
// better (docs/tapvid.md).
#include "metrics/point_tracks.h"

namespace ft::metrics {

// NaN when no evaluated entry is truly visible. Throws ft::InputError for a malformed
// pair.
double PointsWithin(const PointTrackPair& pair, double threshold);

}  // namespace ft::metrics
