#pragma once
// The `dis-flow` point tracker, a classical reference (docs/tapvid.md): dense optical flow
// between consecutive frames (OpenCV's DIS flow, medium preset, on grey frames), chained: a
// point moves by the forward flow sampled (bilinearly) at its current position. A point is
// marked occluded at frame t + 1 when the forward flow there and the backward flow at its
// new position disagree (|f + b|^2 > 0.01 (|f|^2 + |b|^2) + 0.5 px^2, the usual
// forward-backward check) or when it has left the image; once outside it stays where it left.
// Classical flow is weak on this data (untextured objects, large motions, no re-detection):
// it is a floor for learned trackers, not a competitor.
// The OpenCV side lives in its own shared library, libft_flow_tracker.so
// (flow_tracker_library.cc), loaded on demand (core/shared_library.h) by the first DoTrack, so
// the programs linking ft::benchmarks start without loading OpenCV.
#include "benchmarks/tracking/point_tracker.h"

namespace ft::benchmarks {

class FlowTracker final : public PointTracker {
 private:
  TrackOutput DoTrack(const TrackInput& input) override;
};

// The built-in tracker `dis-flow`.
ResolvedTracker FlowTrackerEntry();

// What libft_flow_tracker.so exports (entry ft_flow_tracker_api: const FlowTrackerApi* (void)).
struct FlowTrackerApi {
  TrackOutput (*track)(const TrackInput& input);  // FlowTracker::DoTrack's work
};

}  // namespace ft::benchmarks
