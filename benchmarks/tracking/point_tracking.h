#pragma once
// The point-tracking table of a split (docs/tapvid.md): every tracker on every true video of
// the split (scene x future), scored against the exact tracks and visibility with the TAP-Vid
// metrics, over all points and over the moving ones.
#include <vector>

#include "benchmarks/runner/benchmark_result.h"
#include "benchmarks/runner/eval_data.h"
#include "benchmarks/tracking/point_tracker.h"
#include "dataset/manifest.h"

namespace ft::benchmarks {

// The input of every video of `split` (without frames), in (scene, future) order.
std::vector<TrackInput> SplitVideos(const EvalSplit& split);

// Checks what every tracker reads of every video of `split` (external files in full) before
// any work starts; throws ft::InputError.
void CheckTrackerInputs(const EvalSplit& split, const std::vector<ResolvedTracker>& trackers);

// Runs and scores `trackers` on `split` of the dataset `manifest` describes, on `threads`
// worker threads, into out->trackers; a tracker that needs frames on a split that did not keep
// them goes to out->trackers_not_run. Throws ft::InputError / ft::IoError for unreadable data.
void ScoreTrackers(const dataset::Manifest& manifest, const EvalSplit& split,
                   const std::vector<ResolvedTracker>& trackers, int threads, SplitScore* out);

}  // namespace ft::benchmarks
