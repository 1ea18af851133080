// The `static` tracker: the frame-0 query grid repeated at every frame, every point visible,
// without reading a frame; and its registry entry.
#include "benchmarks/tracking/static_tracker.h"

#include <gtest/gtest.h>

#include <memory>

namespace ft::benchmarks {
namespace {

// T = 3 frames of a 2 x 3 grid (Gy x Gx) on a 48 x 32 px frame, without its frames.
TrackInput Video() {
  TrackInput in;
  in.split = "eval-id";
  in.scene_id = "00002";
  in.future = 1;
  in.width = 48;
  in.height = 32;
  in.frames = 3;
  in.grid_y = 2;
  in.grid_x = 3;
  in.query = {8, 8, 24, 8, 40, 8, 8.5f, 24, 24, 24.25f, 40, 24};
  return in;
}

TEST(StaticTracker, RepeatsTheQueryGridAtEveryFrameAllVisible) {
  StaticTracker tracker;
  EXPECT_FALSE(tracker.needs_frames());
  const TrackInput in = Video();
  ASSERT_EQ(in.video, nullptr);
  const TrackOutput out = tracker.Track(in);

  // [T, Gy, Gx, 2]: frame t holds the query grid unchanged
  ASSERT_EQ(out.tracks.size(), 3u * 6 * 2);
  for (int t = 0; t < 3; ++t) {
    const std::vector<float> frame(out.tracks.begin() + t * 12, out.tracks.begin() + (t + 1) * 12);
    EXPECT_EQ(frame, in.query) << "frame " << t;
  }
  EXPECT_EQ(out.visible, std::vector<std::uint8_t>(3 * 6, 1));
}

TEST(StaticTracker, SizesFollowTheInputsFramesAndGrid) {
  TrackInput in = Video();
  in.frames = 5;
  in.grid_y = 1;
  in.grid_x = 1;
  in.query = {3.5f, 7.5f};
  const TrackOutput out = StaticTracker().Track(in);
  EXPECT_EQ(out.tracks,
            (std::vector<float>{3.5f, 7.5f, 3.5f, 7.5f, 3.5f, 7.5f, 3.5f, 7.5f, 3.5f, 7.5f}));
  EXPECT_EQ(out.visible, std::vector<std::uint8_t>(5, 1));
}

TEST(StaticTracker, ItsEntryNeedsNoFramesAndMakesTheTracker) {
  const ResolvedTracker entry = StaticTrackerEntry();
  EXPECT_EQ(entry.name, "static");
  EXPECT_FALSE(entry.description.empty());
  EXPECT_FALSE(entry.needs_frames);
  EXPECT_FALSE(entry.external);
  ASSERT_TRUE(entry.make);
  const std::unique_ptr<PointTracker> tracker = entry.make();
  ASSERT_NE(tracker, nullptr);
  EXPECT_FALSE(tracker->needs_frames());
  EXPECT_EQ(tracker->Track(Video()).tracks.size(), 3u * 6 * 2);
  // nothing to check before the run
  EXPECT_NO_THROW(entry.check_input(Video()));
}

}  // namespace
}  // namespace ft::benchmarks
