#pragma once
// The `static` point tracker: every query point stays where it is and is always visible. It
// reads no frame, so it runs on every split; since most grid points of this data lie on the
// static floor it scores well over all points and poorly over the moving ones (docs/tapvid.md).
#include "benchmarks/tracking/point_tracker.h"

namespace ft::benchmarks {

class StaticTracker final : public PointTracker {
 private:
  TrackOutput DoTrack(const TrackInput& input) override;
  bool DoNeedsFrames() const override { return false; }
};

// The built-in tracker `static`.
ResolvedTracker StaticTrackerEntry();

}  // namespace ft::benchmarks
