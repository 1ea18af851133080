#include "benchmarks/tracking/static_tracker.h"

namespace ft::benchmarks {

TrackOutput StaticTracker::DoTrack(const TrackInput& input) {
  // T copies of the query grid, all visible
  TrackOutput out;
  for (int t = 0; t < input.frames; ++t) {
    out.tracks.insert(out.tracks.end(), input.query.begin(), input.query.end());
  }
  out.visible.assign(static_cast<std::size_t>(input.frames) * input.grid_y * input.grid_x, 1);
  return out;
}

ResolvedTracker StaticTrackerEntry() {
  ResolvedTracker t;
  t.name = "static";
  t.description = "every point stays at its query position, always visible";
  t.needs_frames = false;
  t.make = [] { return std::make_unique<StaticTracker>(); };
  return t;
}

}  // namespace ft::benchmarks
