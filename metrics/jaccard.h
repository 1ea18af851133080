#pragma once
// Jaccard at a threshold (TAP-Vid's jaccard_{d}) over the evaluated entries:
//   true positives  = truly visible, predicted visible, and within d pixels (256 x 256 frame);
//   false positives = predicted visible and either truly occluded or not within d pixels;
//   jaccard_d       = TP / (truly visible + FP).
// In [0, 1], larger is better (docs/tapvid.md).
#include "metrics/point_tracks.h"

namespace ft::metrics {

// NaN when the denominator is 0 (nothing visible, nothing predicted visible). Throws
// ft::InputError for a malformed pair.
double Jaccard(const PointTrackPair& pair, double threshold);

}  // namespace ft::metrics
