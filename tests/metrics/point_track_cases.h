#pragma once
// Small hand-made point-track videos for the point-tracking metric tests: T frames of P points,
// owned storage and the views into it.
#include <cstdint>
#include <vector>

#include "metrics/point_tracks.h"

namespace ft::metrics::testing {

struct PointVideo {
  int frames = 0, points = 0;
  std::vector<float> xy;              // [T, P, 2]
  std::vector<std::uint8_t> visible;  // [T, P]

  PointVideo(int t, int p, float x = 100.0f, float y = 50.0f)
      : frames(t),
        points(p),
        xy(static_cast<std::size_t>(t * p * 2)),
        visible(static_cast<std::size_t>(t * p), 1) {
    for (int i = 0; i < t * p; ++i) {
      xy[static_cast<std::size_t>(2 * i)] = x + static_cast<float>(i % p);
      xy[static_cast<std::size_t>(2 * i + 1)] = y;
    }
  }
  float& X(int t, int p) { return xy[static_cast<std::size_t>((t * points + p) * 2)]; }
  float& Y(int t, int p) { return xy[static_cast<std::size_t>((t * points + p) * 2 + 1)]; }
  std::uint8_t& Visible(int t, int p) { return visible[static_cast<std::size_t>(t * points + p)]; }
  PointTrackView View() const { return {xy.data(), visible.data(), frames, points}; }
};

inline PointTrackPair Pair(const PointVideo& gt, const PointVideo& pred) {
  PointTrackPair pair;
  pair.gt = gt.View();
  pair.pred = pred.View();
  return pair;
}

}  // namespace ft::metrics::testing
