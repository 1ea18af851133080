#pragma once
// The TAP-Vid point-tracking metrics of a set of videos (docs/tapvid.md): per video the
// occlusion accuracy, pts_within_{1,2,4,8,16}, jaccard_{1,2,4,8,16} and their averages,
// then each key's mean over the videos, as the public TAP-Vid evaluation reports them
// ("first" query mode, queries at frame 0, frame 0 not evaluated, thresholds in pixels of a
// 256 x 256 frame).
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "metrics/point_tracks.h"

namespace ft::metrics {

// The thresholds d of pts_within_d and jaccard_d, pixels of a 256 x 256 frame.
inline constexpr std::array<double, 5> kTapVidThresholds = {1, 2, 4, 8, 16};

struct TapVidMetrics {
  double occlusion_accuracy = 0.0;
  std::array<double, 5> pts_within{};  // per threshold of kTapVidThresholds
  std::array<double, 5> jaccard{};
  double average_jaccard = 0.0;            // mean of jaccard
  double average_pts_within_thresh = 0.0;  // mean of pts_within

  // (key, value) in TAP-Vid's key names: occlusion_accuracy, pts_within_1 .. pts_within_16,
  // jaccard_1 .. jaccard_16, average_jaccard, average_pts_within_thresh.
  std::vector<std::pair<std::string, double>> Named() const;
};

// One video's metrics (NaN where a ratio has a zero denominator). Throws
// ft::InputError for a malformed pair.
TapVidMetrics ComputeTapVidVideo(const PointTrackPair& pair);

// Each key's mean over `per_video` (not empty).
TapVidMetrics MeanTapVid(const std::vector<TapVidMetrics>& per_video);

// The metrics of a set of videos.
struct TapVidResult {
  TapVidMetrics mean;                    // per key, the mean over the scored videos
  std::vector<TapVidMetrics> per_video;  // the scored videos, in input order
  std::vector<int> scored;               // their indices in the input
};

// Every video with at least one point in its subset is scored; a video whose subset is empty
// (e.g. no moving point) is left out of the mean. Throws ft::InputError when no video
// is left or a pair is malformed.
TapVidResult ComputeTapVid(const std::vector<PointTrackPair>& videos);

}  // namespace ft::metrics
