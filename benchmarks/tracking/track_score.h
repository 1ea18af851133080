#pragma once
// `run-benchmark track-score`: the TAP-Vid point-tracking metrics of arrays given as .npy
// files (docs/tapvid.md).
//   --gt-tracks G      float32 [V, T, Gy, Gx, 2]  true tracks, (x, y) pixels
//   --gt-visible GV    uint8   [V, T, Gy, Gx]     1 visible, 0 occluded
//   --pred-tracks P    float32 [V, T, Gy, Gx, 2]  the tracker's tracks
//   --pred-visible PV  uint8   [V, T, Gy, Gx]     the tracker's visibility
//   --size W,H         the frame size the pixels refer to (default 256,256): positions are
//                      scaled by 256 / W and 256 / H
//   --subset all|moving  every point, or the points that truly move (more than 1 px of the
//                      256 x 256 frame from their frame-0 position at some frame)
// Queries are the frame-0 points, frames 1..T-1 are evaluated. Every problem with the inputs
// is an ft::InputError naming the file and what was expected; the JSON report is written
// atomically.
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/npy.h"
#include "metrics/tapvid_metrics.h"

namespace ft::benchmarks {

// --subset
enum class PointSubset { kAll, kMoving };
// "all" / "moving"; ft::InputError naming `flag` for anything else.
PointSubset ParsePointSubset(const std::string& name, const char* flag);
const char* PointSubsetName(PointSubset subset);

struct TrackScoreConfig {
  std::filesystem::path gt_tracks, gt_visible, pred_tracks, pred_visible;
  std::filesystem::path json;  // --json, the report
  std::string size;            // --size "W,H"; empty: 256,256
  std::string subset = "all";  // --subset
};

// The TAP-Vid metrics of V videos given as [V, T, P, 2] tracks and [V, T, P] visibilities
// (views into the caller's arrays), on `subset`, with positions scaled by (scale_x, scale_y).
// Throws ft::InputError when no video has a point in the subset.
metrics::TapVidResult ScoreTracking(const float* gt_tracks, const std::uint8_t* gt_visible,
                                    const float* pred_tracks, const std::uint8_t* pred_visible,
                                    int videos, int frames, int points, PointSubset subset,
                                    double scale_x, double scale_y);

// The 13 TAP-Vid keys and values, in TAP-Vid's names (a NaN is written as null).
OrderedJson TapVidJson(const metrics::TapVidMetrics& m);

// The whole command: load and check the four arrays, score, write the report (the 13 keys,
// then "per_video" and "config") to config.json atomically. Returns the mean metrics.
metrics::TapVidMetrics RunTrackScore(const TrackScoreConfig& config);

}  // namespace ft::benchmarks
