#include "benchmarks/tracking/flow_tracker.h"

#include "core/shared_library.h"

namespace ft::benchmarks {

TrackOutput FlowTracker::DoTrack(const TrackInput& input) {
  // OpenCV is loaded here, once (a failed load throws, and the next call retries)
  static const FlowTrackerApi& api = LoadProgramLibraryApi<FlowTrackerApi>(
      "libft_flow_tracker.so", "ft_flow_tracker_api", "the dis-flow tracker");
  return api.track(input);
}

ResolvedTracker FlowTrackerEntry() {
  ResolvedTracker t;
  t.name = "dis-flow";
  t.description =
      "classical reference: OpenCV DIS optical flow chained frame to frame, forward-backward "
      "occlusion check";
  t.needs_frames = true;
  t.make = [] { return std::make_unique<FlowTracker>(); };
  return t;
}

}  // namespace ft::benchmarks
