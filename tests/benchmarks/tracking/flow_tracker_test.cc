// The `dis-flow` tracker on synthetic videos (no dataset): a smooth random texture translated
// by a whole number of pixels per frame, a point leaving the image, a square covering the
// background. Its OpenCV side (libft_flow_tracker.so) is loaded on
// the first Track.
#include "benchmarks/tracking/flow_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/query_grid.h"

namespace ft::benchmarks {
namespace {

constexpr int kFrameSize = 96;

// A grey value noise (lattice of 8 px, bilinear) plus a finer one of 3 px, defined on every
// integer pixel position (negative ones too), so that shifted frames hold the same content.
double Lattice(int i, int j, std::uint32_t salt) {
  std::uint32_t h = static_cast<std::uint32_t>(i) * 73856093u ^
                    static_cast<std::uint32_t>(j) * 19349663u ^ salt * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffff) / 65535.0;
}

double Noise(int x, int y, int cell, std::uint32_t salt) {
  const int i = static_cast<int>(std::floor(static_cast<double>(x) / cell));
  const int j = static_cast<int>(std::floor(static_cast<double>(y) / cell));
  const double a = static_cast<double>(x - i * cell) / cell;
  const double b = static_cast<double>(y - j * cell) / cell;
  return Lattice(i, j, salt) * (1 - a) * (1 - b) + Lattice(i + 1, j, salt) * a * (1 - b) +
         Lattice(i, j + 1, salt) * (1 - a) * b + Lattice(i + 1, j + 1, salt) * a * b;
}

// Frame t: the texture moved by t * (dx, dy) px.
Image8 Frame(int t, int dx, int dy) {
  Image8 im{kFrameSize, kFrameSize, 3, std::vector<std::uint8_t>(kFrameSize * kFrameSize * 3)};
  for (int y = 0; y < kFrameSize; ++y) {
    for (int x = 0; x < kFrameSize; ++x) {
      const int u = x - t * dx, v = y - t * dy;
      const double g = 170 * Noise(u, v, 8, 1) + 80 * Noise(u, v, 3, 2);
      const auto value = static_cast<std::uint8_t>(std::lround(std::min(255.0, g)));
      for (int c = 0; c < 3; ++c) im.pixels[(y * kFrameSize + x) * 3 + c] = value;
    }
  }
  return im;
}

TrackInput Video(const std::vector<Image8>& frames, int grid_x, int grid_y) {
  TrackInput in;
  in.split = "eval-id";
  in.scene_id = "00000";
  in.video = &frames;
  in.width = in.height = kFrameSize;
  in.frames = static_cast<int>(frames.size());
  in.grid_x = grid_x;
  in.grid_y = grid_y;
  in.query = QueryGrid{kFrameSize, kFrameSize, grid_x, grid_y}.Points();
  return in;
}

TEST(FlowTracker, ItsEntryNeedsFrames) {
  const ResolvedTracker entry = FlowTrackerEntry();
  EXPECT_EQ(entry.name, "dis-flow");
  EXPECT_TRUE(entry.needs_frames);
  EXPECT_FALSE(entry.external);
  EXPECT_TRUE(entry.make()->needs_frames());
}

TEST(FlowTracker, FollowsATranslatedTexture) {
  // 3 frames moving (2, 1) px per frame; a 4 x 4 grid, every point at least 12 px inside
  const int dx = 2, dy = 1;
  const std::vector<Image8> frames = {Frame(0, dx, dy), Frame(1, dx, dy), Frame(2, dx, dy)};
  const TrackInput in = Video(frames, 4, 4);
  FlowTracker tracker;
  const TrackOutput out = tracker.Track(in);
  const int points = 16;
  for (int t = 0; t < 3; ++t) {
    for (int p = 0; p < points; ++p) {
      const std::size_t k = static_cast<std::size_t>(t) * points + p;
      // chained flow: within 0.25 px of the true motion at every frame (about 0.05 px here)
      EXPECT_NEAR(out.tracks[2 * k], in.query[2 * p] + t * dx, 0.25) << "t " << t << " p " << p;
      EXPECT_NEAR(out.tracks[2 * k + 1], in.query[2 * p + 1] + t * dy, 0.25)
          << "t " << t << " p " << p;
      EXPECT_EQ(out.visible[k], 1) << "t " << t << " p " << p;
    }
  }
  // frame 0 is the query itself
  EXPECT_EQ(std::vector<float>(out.tracks.begin(), out.tracks.begin() + 2 * points), in.query);
  // the same input gives the same output
  EXPECT_EQ(FlowTracker().Track(in).tracks, out.tracks);
}

TEST(FlowTracker, APointLeavingTheImageIsOccludedAndStaysWhereItLeft) {
  // moving 4 px right per frame; point 1 starts 1.5 px from the right edge
  const std::vector<Image8> frames = {Frame(0, 4, 0), Frame(1, 4, 0)};
  TrackInput in = Video(frames, 2, 1);
  in.query = {40.0f, 48.0f, kFrameSize - 1.5f, 48.0f};
  const TrackOutput out = FlowTracker().Track(in);
  EXPECT_NEAR(out.tracks[4], 44.0f, 0.25);
  EXPECT_EQ(out.visible[2], 1);
  EXPECT_EQ(out.tracks[6], kFrameSize - 1.5f);
  EXPECT_EQ(out.tracks[7], 48.0f);
  EXPECT_EQ(out.visible[3], 0);
}

TEST(FlowTracker, ABackgroundPointCoveredByAMovingSquareIsOccluded) {
  // a still background; a 32 x 48 px square of another texture, at x in [24, 56) at frame 0,
  // moving 6 px right: at frame 1 it covers the background at x in [56, 62)
  const auto frame = [](int t) {
    Image8 im = Frame(0, 0, 0);
    for (int y = 24; y < 72; ++y) {
      for (int x = 24 + 6 * t; x < 56 + 6 * t; ++x) {
        const int u = x - 6 * t;
        const double g = 170 * Noise(u, y, 8, 7) + 80 * Noise(u, y, 3, 9);
        const auto value = static_cast<std::uint8_t>(std::lround(std::min(255.0, g)));
        for (int c = 0; c < 3; ++c) im.pixels[(y * kFrameSize + x) * 3 + c] = value;
      }
    }
    return im;
  };
  const std::vector<Image8> frames = {frame(0), frame(1)};
  TrackInput in = Video(frames, 5, 1);
  // background left, on the square, two covered background points, background right
  in.query = {12.5f, 48, 40.5f, 48, 57.5f, 48, 59.5f, 48, 84.5f, 48};
  const TrackOutput out = FlowTracker().Track(in);
  EXPECT_EQ(std::vector<std::uint8_t>(out.visible.begin() + 5, out.visible.end()),
            (std::vector<std::uint8_t>{1, 1, 0, 0, 1}));
  EXPECT_NEAR(out.tracks[10], 12.5f, 0.25);
  EXPECT_NEAR(out.tracks[12], 46.5f, 0.25);
  EXPECT_NEAR(out.tracks[18], 84.5f, 0.25);
}

}  // namespace
}  // namespace ft::benchmarks
