#include "metrics/point_tracks.h"

#include "core/error.h"

namespace ft::metrics {

void CheckPointTrackPair(const PointTrackPair& pair) {
  const PointTrackView& g = pair.gt;
  const PointTrackView& p = pair.pred;
  if (g.xy == nullptr || g.visible == nullptr || p.xy == nullptr || p.visible == nullptr) {
    throw InputError("point tracks: null tracks or visibility");
  }
  if (g.frames != p.frames || g.points != p.points) {
    throw InputError("point tracks: prediction and ground truth differ in T or P");
  }
  if (g.frames < 2 || g.points < 1) {
    throw InputError("point tracks: expected T >= 2 frames and P >= 1 points");
  }
}

std::int64_t EvaluatedEntries(const PointTrackPair& pair) {
  std::int64_t points = 0;
  for (int p = 0; p < pair.gt.points; ++p) points += pair.InSubset(p) ? 1 : 0;
  return points * (pair.gt.frames - 1);
}

std::vector<std::uint8_t> MovingPoints(const PointTrackView& gt, double scale_x, double scale_y,
                                       double min_displacement) {
  std::vector<std::uint8_t> moving(static_cast<std::size_t>(gt.points), 0);
  const double limit = min_displacement * min_displacement;
  for (int t = 1; t < gt.frames; ++t) {
    for (int p = 0; p < gt.points; ++p) {
      const double dx =
          static_cast<double>(gt.X(t, p)) * scale_x - static_cast<double>(gt.X(0, p)) * scale_x;
      const double dy =
          static_cast<double>(gt.Y(t, p)) * scale_y - static_cast<double>(gt.Y(0, p)) * scale_y;
      if (dx * dx + dy * dy > limit) moving[static_cast<std::size_t>(p)] = 1;
    }
  }
  return moving;
}

}  // namespace ft::metrics
