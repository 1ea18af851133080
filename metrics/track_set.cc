#include "metrics/track_set.h"

#include <string>

#include "core/error.h"

namespace ft::metrics {

void CheckTrackSet(const TrackSetView& set, const char* what, std::int64_t min_samples,
                   std::int64_t min_frames) {
  const auto fail = [&](const std::string& why) {
    throw InputError(std::string(what) + ": " + why);
  };
  if (set.data == nullptr) fail("null track data");
  if (set.grid_h <= 0 || set.grid_w <= 0) fail("empty grid");
  if (set.num_samples < min_samples) {
    fail("has " + std::to_string(set.num_samples) + " samples, needs at least " +
         std::to_string(min_samples));
  }
  if (set.num_frames < min_frames) {
    fail("has " + std::to_string(set.num_frames) + " frames, needs at least " +
         std::to_string(min_frames));
  }
}

void CheckSameGrid(const TrackSetView& a, const TrackSetView& b, const char* what) {
  if (a.num_frames != b.num_frames || a.grid_h != b.grid_h || a.grid_w != b.grid_w) {
    throw InputError(std::string(what) + ": track sets differ in [T, Gy, Gx]: [" +
                     std::to_string(a.num_frames) + ", " + std::to_string(a.grid_h) + ", " +
                     std::to_string(a.grid_w) + "] vs [" + std::to_string(b.num_frames) + ", " +
                     std::to_string(b.grid_h) + ", " + std::to_string(b.grid_w) + "]");
  }
}

}  // namespace ft::metrics
