#include "benchmarks/tracking/point_tracker.h"

#include <cmath>

#include "core/error.h"

namespace ft::benchmarks {

TrackOutput PointTracker::Track(const TrackInput& input) {
  // the input contract
  FT_CHECK(input.frames >= 2 && input.grid_x > 0 && input.grid_y > 0);
  FT_CHECK(input.query.size() == static_cast<std::size_t>(input.grid_y) * input.grid_x * 2);
  FT_CHECK_MSG(!needs_frames() || (input.video != nullptr &&
                                   input.video->size() == static_cast<std::size_t>(input.frames)),
               "benchmarks::PointTracker::Track(): the tracker needs the video's T frames");

  TrackOutput out = DoTrack(input);

  // the output contract
  const std::size_t entries = static_cast<std::size_t>(input.frames) * input.grid_y * input.grid_x;
  FT_CHECK_MSG(out.tracks.size() == entries * 2 && out.visible.size() == entries,
               "benchmarks::PointTracker::Track(): video " << input.split << "/" << input.scene_id
                                                           << " future " << input.future
                                                           << ": output of the wrong size");
  for (std::size_t i = 0; i < out.tracks.size(); ++i) {
    FT_CHECK_MSG(std::isfinite(out.tracks[i]),
                 "benchmarks::PointTracker::Track(): non-finite "
                 "position at flat index "
                     << i);
  }
  for (std::uint8_t v : out.visible) FT_CHECK(v <= 1);
  return out;
}

}  // namespace ft::benchmarks
