#pragma once
// Point tracks of one video as the point-tracking metrics (TAP-Vid's; docs/tapvid.md) read
// them: P points over T frames, positions (x, y) in pixels and a visibility flag per frame.
// The queries are the frame-0 points ("first" query mode at frame 0): frames 1..T-1 are
// evaluated, frame 0 never is. Thresholds apply in pixels of a 256 x 256 frame: positions are
// multiplied by (scale_x, scale_y) = (256 / W, 256 / H) before any distance is taken.
#include <cstdint>
#include <utility>
#include <vector>

namespace ft::metrics {

// The side of the frame TAP-Vid's pixel thresholds refer to (256 x 256).
inline constexpr int kTapVidFrameSize = 256;

// (kTapVidFrameSize / width, kTapVidFrameSize / height): what positions in pixels of a
// width x height frame are multiplied by before the thresholds apply.
inline std::pair<double, double> TapVidScale(int width, int height) {
  return {static_cast<double>(kTapVidFrameSize) / width,
          static_cast<double>(kTapVidFrameSize) / height};
}

// Non-owning view of one video's tracks: xy float32 [T, P, 2] and visible uint8 [T, P]
// (1 visible, 0 occluded), C order. For a grid, P = Gy * Gx in [gy, gx] order.
struct PointTrackView {
  const float* xy = nullptr;
  const std::uint8_t* visible = nullptr;
  int frames = 0;  // T
  int points = 0;  // P

  float X(int t, int p) const { return xy[(static_cast<std::int64_t>(t) * points + p) * 2]; }
  float Y(int t, int p) const { return xy[(static_cast<std::int64_t>(t) * points + p) * 2 + 1]; }
  bool Visible(int t, int p) const {
    return visible[static_cast<std::int64_t>(t) * points + p] != 0;
  }
};

// A prediction of one video against its ground truth, on a subset of its points.
struct PointTrackPair {
  PointTrackView gt;
  PointTrackView pred;                   // same T and P as gt
  const std::uint8_t* subset = nullptr;  // [P], nonzero = evaluated; null = every point
  double scale_x = 1.0;                  // 256 / W
  double scale_y = 1.0;                  // 256 / H

  bool InSubset(int p) const { return subset == nullptr || subset[p] != 0; }

  // Whether the predicted position of point p at frame t lies strictly within `threshold`
  // pixels (256 x 256 frame) of the true one: dx^2 + dy^2 < threshold^2, in double.
  bool Within(int t, int p, double threshold) const {
    const double dx =
        static_cast<double>(pred.X(t, p)) * scale_x - static_cast<double>(gt.X(t, p)) * scale_x;
    const double dy =
        static_cast<double>(pred.Y(t, p)) * scale_y - static_cast<double>(gt.Y(t, p)) * scale_y;
    return dx * dx + dy * dy < threshold * threshold;
  }
};

// Throws ft::InputError unless both views are non-null with the same T >= 2 and P >= 1.
void CheckPointTrackPair(const PointTrackPair& pair);

// Number of evaluated (frame, point) entries: (T - 1) x the points in the subset.
std::int64_t EvaluatedEntries(const PointTrackPair& pair);

// The points that move: 1 where the true position, scaled to the 256 x 256 frame, is more
// than `min_displacement` pixels from its frame-0 position at some frame, else 0. [P].
std::vector<std::uint8_t> MovingPoints(const PointTrackView& gt, double scale_x, double scale_y,
                                       double min_displacement = 1.0);

}  // namespace ft::metrics
