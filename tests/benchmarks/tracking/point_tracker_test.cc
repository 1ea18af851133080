// PointTracker::Track, the public entry point, against the contract of point_tracker.h: a
// tracker that breaks it (output of the wrong size, a non-finite position, a visibility other
// than 0/1) or is called without the frames it needs trips an ft::InternalError naming the
// problem; a tracker that keeps it gets its output back unchanged.
#include "benchmarks/tracking/point_tracker.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"

namespace ft::benchmarks {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A tracker returning a fixed output, reading frames or not; counts its DoTrack calls.
class FixedTracker final : public PointTracker {
 public:
  FixedTracker(TrackOutput out, bool needs_frames)
      : out_(std::move(out)), needs_frames_(needs_frames) {}
  int calls = 0;

 private:
  TrackOutput DoTrack(const TrackInput&) override {
    ++calls;
    return out_;
  }
  bool DoNeedsFrames() const override { return needs_frames_; }

  TrackOutput out_;
  bool needs_frames_;
};

// Future 2 of eval-id/00007: T = 2 frames of a 1 x 2 grid, 16 x 8 px.
TrackInput TwoFrameVideo() {
  TrackInput in;
  in.split = "eval-id";
  in.scene_id = "00007";
  in.future = 2;
  in.width = 16;
  in.height = 8;
  in.frames = 2;
  in.grid_y = 1;
  in.grid_x = 2;
  in.query = {4, 4, 12, 4};
  return in;
}

// A valid output for TwoFrameVideo(): [2, 1, 2, 2] and [2, 1, 2].
TrackOutput Valid() { return {{4, 4, 12, 4, 4.5f, 4.25f, 15.75f, 0}, {1, 1, 0, 1}}; }

std::vector<Image8> Frames(int count) {
  Image8 black{16, 8, 3, std::vector<std::uint8_t>(16 * 8 * 3, 0)};
  return std::vector<Image8>(static_cast<std::size_t>(count), black);
}

TEST(PointTracker, PassesAValidOutputThroughUnchanged) {
  FixedTracker tracker(Valid(), false);
  const TrackOutput out = tracker.Track(TwoFrameVideo());
  EXPECT_EQ(out.tracks, Valid().tracks);
  EXPECT_EQ(out.visible, Valid().visible);
  EXPECT_EQ(tracker.calls, 1);

  // a tracker that reads frames, given the video's T frames
  FixedTracker reader(Valid(), true);
  EXPECT_TRUE(reader.needs_frames());
  const std::vector<Image8> frames = Frames(2);
  TrackInput in = TwoFrameVideo();
  in.video = &frames;
  EXPECT_EQ(reader.Track(in).tracks, Valid().tracks);
}

TEST(PointTracker, RefusesOutputsOfTheWrongSizeNamingTheVideo) {
  const auto refused = [](TrackOutput out) {
    FixedTracker tracker(std::move(out), false);
    EXPECT_THAT([&] { tracker.Track(TwoFrameVideo()); },
                ThrowsMessage<InternalError>(
                    AllOf(HasSubstr("benchmarks::PointTracker::Track()"),
                          HasSubstr("video eval-id/00007 future 2: output of the wrong size"))));
  };
  TrackOutput bad = Valid();
  bad.tracks.pop_back();  // one float short
  refused(bad);
  bad = Valid();
  bad.tracks.insert(bad.tracks.end(), {1, 1});  // one point too many
  refused(bad);
  bad = Valid();
  bad.visible.pop_back();
  refused(bad);
  refused(TrackOutput{});
  // [T, Gy, Gx] of frame 0 only
  refused(TrackOutput{{4, 4, 12, 4}, {1, 1}});
}

TEST(PointTracker, RefusesNonFinitePositionsNamingTheIndex) {
  for (const float v :
       {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
        -std::numeric_limits<float>::infinity()}) {
    TrackOutput bad = Valid();
    bad.tracks[5] = v;
    FixedTracker tracker(bad, false);
    EXPECT_THAT([&] { tracker.Track(TwoFrameVideo()); },
                ThrowsMessage<InternalError>(HasSubstr("non-finite position at flat index 5")))
        << v;
  }
}

TEST(PointTracker, RefusesVisibilitiesOtherThanZeroOrOne) {
  TrackOutput bad = Valid();
  bad.visible[3] = 2;
  FixedTracker tracker(bad, false);
  EXPECT_THROW(tracker.Track(TwoFrameVideo()), InternalError);
  bad.visible[3] = 255;
  FixedTracker other(bad, false);
  EXPECT_THROW(other.Track(TwoFrameVideo()), InternalError);
}

TEST(PointTracker, ATrackerThatNeedsFramesRefusesAVideoWithoutThemBeforeTracking) {
  FixedTracker tracker(Valid(), true);
  EXPECT_THAT([&] { tracker.Track(TwoFrameVideo()); },
              ThrowsMessage<InternalError>(HasSubstr("the tracker needs the video's T frames")));
  const std::vector<Image8> one = Frames(1);
  TrackInput in = TwoFrameVideo();
  in.video = &one;
  EXPECT_THAT([&] { tracker.Track(in); },
              ThrowsMessage<InternalError>(HasSubstr("the tracker needs the video's T frames")));
  EXPECT_EQ(tracker.calls, 0);

  // a tracker that reads no frame runs without them
  FixedTracker blind(Valid(), false);
  EXPECT_NO_THROW(blind.Track(TwoFrameVideo()));
}

TEST(PointTracker, RefusesInputsBreakingTheContractBeforeTracking) {
  FixedTracker tracker(Valid(), false);
  TrackInput in = TwoFrameVideo();
  in.frames = 1;  // T >= 2
  EXPECT_THROW(tracker.Track(in), InternalError);
  in = TwoFrameVideo();
  in.grid_x = 0;
  EXPECT_THROW(tracker.Track(in), InternalError);
  in = TwoFrameVideo();
  in.query.pop_back();  // [Gy, Gx, 2]
  EXPECT_THROW(tracker.Track(in), InternalError);
  EXPECT_EQ(tracker.calls, 0);
}

// An error of the tracker's own (an external file that does not fit) reaches the caller as is.
class RefusingTracker final : public PointTracker {
 private:
  TrackOutput DoTrack(const TrackInput&) override { throw InputError("'x/tracks.npy': missing"); }
  bool DoNeedsFrames() const override { return false; }
};

TEST(PointTracker, LetsTheTrackersInputErrorsThrough) {
  RefusingTracker tracker;
  EXPECT_THAT([&] { tracker.Track(TwoFrameVideo()); },
              ThrowsMessage<InputError>(HasSubstr("'x/tracks.npy': missing")));
}

}  // namespace
}  // namespace ft::benchmarks
