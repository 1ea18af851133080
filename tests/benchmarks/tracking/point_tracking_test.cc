// The point-tracking table of a split without rendering: the videos of a split, the input
// checks, and ScoreTrackers on a hand-written split (one scene, two true futures, its
// visibility in the one file the table reads): the rows over all and over the moving points,
// the trackers that cannot run for want of frames.
#include "benchmarks/tracking/point_tracking.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "benchmarks/tracking/static_tracker.h"
#include "core/error.h"
#include "core/npy.h"
#include "core/query_grid.h"
#include "dataset/layout.h"
#include "tests/support/temp_tree.h"

namespace ft::benchmarks {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kTolerance = 1e-12;
constexpr int kSize = 32, kGrid = 2, kFrames = 3, kFutures = 2;

NpyArray FloatArray(const std::vector<std::int64_t>& shape, const std::vector<float>& values) {
  NpyArray a;
  a.dtype = DType::kFloat32;
  a.shape = shape;
  a.bytes.resize(values.size() * sizeof(float));
  std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
  return a;
}

// The true tracks [F, T, Gy, Gx, 2] of the scene: future 0 holds still; in future 1 point 3
// moves 4 px right per frame (32 px of the 256 x 256 frame).
std::vector<float> TrueTracks() {
  const std::vector<float> query = QueryGrid{kSize, kSize, kGrid, kGrid}.Points();
  std::vector<float> xy;
  for (int f = 0; f < kFutures; ++f) {
    for (int t = 0; t < kFrames; ++t) {
      std::vector<float> frame = query;
      if (f == 1) frame[2 * 3] += 4.0f * t;
      xy.insert(xy.end(), frame.begin(), frame.end());
    }
  }
  return xy;
}

// The true visibility [F, T, Gy, Gx]: point 0 of future 1 occluded at frame 1.
std::vector<std::uint8_t> TrueVisible() {
  std::vector<std::uint8_t> v(kFutures * kFrames * kGrid * kGrid, 1);
  v[(1 * kFrames + 1) * kGrid * kGrid + 0] = 0;
  return v;
}

EvalScene Scene(int index, int futures, int frames, int grid) {
  EvalScene s;
  s.index = index;
  s.id = dataset::SceneId(index);
  s.spec.camera.width = s.spec.camera.height = kSize;
  s.tracks.shape = {futures, frames, grid, grid, 2};
  return s;
}

// Split eval-id as the benchmark holds it: one scene with the true tracks.
EvalSplit TrackedSplit() {
  EvalSplit split;
  split.name = "eval-id";
  split.frames_kept = "first";
  split.scenes.push_back(Scene(0, kFutures, kFrames, kGrid));
  split.scenes[0].tracks = FloatArray({kFutures, kFrames, kGrid, kGrid, 2}, TrueTracks());
  return split;
}

// ROOT/dataset.json listing eval-id's one scene, kept frames `frames`, and its visible.npy.
fs::path WriteDataset(const fs::path& root, const std::string& frames) {
  const OrderedJson scene = {{"index", 0},
                             {"id", dataset::SceneId(0)},
                             {"seed", 1u},
                             {"objects", 0},
                             {"files", OrderedJson::object()}};
  const OrderedJson split = {
      {"config",
       {{"preset", "movi-a"}, {"frames", frames}, {"futures", kFutures}, {"grid", kGrid}}},
      {"preset",
       {{"timing", {{"frames", kFrames}}}, {"camera", {{"width", kSize}, {"height", kSize}}}}},
      {"engine", {{"name", "bullet"}, {"version", "3"}}},
      {"scenes", OrderedJson::array({scene})}};
  const OrderedJson m = {
      {"format", "futuretracks-dataset"}, {"format_version", 1}, {"splits", {{"eval-id", split}}}};
  fs::create_directories(root);
  std::ofstream(dataset::ManifestPath(root)) << m.dump();
  const fs::path dir = dataset::SceneDir(root, "eval-id", dataset::SceneId(0));
  fs::create_directories(dir);
  WriteNpy(dir / dataset::kVisibleNpy, {kFutures, kFrames, kGrid, kGrid}, TrueVisible());
  return root;
}

// A tracker that returns the truth (the tracks of the split, the visibility of TrueVisible()).
class TruthTracker final : public PointTracker {
 private:
  TrackOutput DoTrack(const TrackInput& in) override {
    const std::size_t n = static_cast<std::size_t>(kFrames) * kGrid * kGrid;
    const std::vector<float> xy = TrueTracks();
    const std::vector<std::uint8_t> v = TrueVisible();
    TrackOutput out;
    out.tracks.assign(xy.begin() + in.future * n * 2, xy.begin() + (in.future + 1) * n * 2);
    out.visible.assign(v.begin() + in.future * n, v.begin() + (in.future + 1) * n);
    return out;
  }
  bool DoNeedsFrames() const override { return false; }
};

ResolvedTracker TruthEntry() {
  ResolvedTracker t;
  t.name = "external-tracker:truth";
  t.description = "the true tracks";
  t.external = true;
  t.make = [] { return std::make_unique<TruthTracker>(); };
  return t;
}

// A tracker that needs frames (never made on a split without them).
ResolvedTracker NeedsFramesEntry() {
  ResolvedTracker t;
  t.name = "reader";
  t.needs_frames = true;
  t.make = []() -> std::unique_ptr<PointTracker> {
    ADD_FAILURE() << "a tracker needing frames was made on a split without them";
    return std::make_unique<StaticTracker>();
  };
  return t;
}

void ExpectAll(const std::array<double, 5>& values, double want) {
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(values[i], want, kTolerance) << "threshold " << i;
}

TEST(SplitVideos, OneInputPerSceneAndFutureWithTheQueryGridAndNoFrames) {
  EvalSplit split;
  split.name = "eval-ood";
  split.scenes = {Scene(0, 2, 24, 4), Scene(3, 2, 24, 4)};
  split.scenes[1].spec.camera.width = 64;
  const std::vector<TrackInput> videos = SplitVideos(split);
  ASSERT_EQ(videos.size(), 4u);
  const std::vector<std::pair<std::string, int>> want = {
      {"00000", 0}, {"00000", 1}, {"00003", 0}, {"00003", 1}};
  for (std::size_t i = 0; i < videos.size(); ++i) {
    const TrackInput& v = videos[i];
    EXPECT_EQ(v.split, "eval-ood");
    EXPECT_EQ(std::make_pair(v.scene_id, v.future), want[i]) << i;
    EXPECT_EQ(v.video, nullptr);
    EXPECT_EQ(v.frames, 24);
    EXPECT_EQ(v.grid_y, 4);
    EXPECT_EQ(v.grid_x, 4);
    EXPECT_EQ(v.height, kSize);
    EXPECT_EQ(v.width, i < 2 ? kSize : 64);
    EXPECT_EQ(v.query, (QueryGrid{v.width, v.height, 4, 4}.Points()));
  }
  // the first point at the centre of its cell: 64 / 4 / 2 = 8 px in x, 32 / 4 / 2 = 4 px in y
  EXPECT_THAT(std::vector<float>(videos[2].query.begin(), videos[2].query.begin() + 4),
              ElementsAre(8, 4, 24, 4));
}

TEST(CheckTrackerInputs, ChecksEveryVideoForEveryTrackerAndPassesOnItsRefusal) {
  const EvalSplit split = TrackedSplit();
  std::vector<std::string> seen;
  ResolvedTracker a = StaticTrackerEntry(), b = TruthEntry();
  a.check_input = [&](const TrackInput& in) {
    seen.push_back("a " + in.scene_id + "/" + std::to_string(in.future));
  };
  b.check_input = [&](const TrackInput& in) {
    seen.push_back("b " + in.scene_id + "/" + std::to_string(in.future));
  };
  CheckTrackerInputs(split, {a, b});
  EXPECT_THAT(seen, ElementsAre("a 00000/0", "a 00000/1", "b 00000/0", "b 00000/1"));

  b.check_input = [](const TrackInput& in) {
    if (in.future == 1) throw InputError("'t/eval-id/00000/f001/tracks.npy': missing");
  };
  EXPECT_THAT(
      [&] {
        CheckTrackerInputs(split, {a, b});
      },
      ThrowsMessage<InputError>(HasSubstr("f001/tracks.npy': missing")));
}

class ScoreTrackersTest : public ::testing::Test {
 protected:
  fs::path root_ = test_support::FreshTempDir("ft_point_tracking");
};

TEST_F(ScoreTrackersTest, RowsOverAllAndMovingPointsWorkedOutByHand) {
  const dataset::Manifest manifest = dataset::Manifest::Read(WriteDataset(root_, "first"));
  SplitScore out;
  ScoreTrackers(manifest, TrackedSplit(), {StaticTrackerEntry(), TruthEntry()}, 2, &out);
  EXPECT_TRUE(out.trackers_not_run.empty());
  ASSERT_EQ(out.trackers.size(), 2u);

  // static: future 0 is perfect; in future 1 (8 evaluated entries, 7 visible) point 0 is
  // wrongly visible at frame 1 and point 3 is 32 and 64 px off at frames 1 and 2:
  // occlusion 7 / 8, within 5 / 7 at every d, jaccard 5 / (7 + 3)
  const TrackerScore& s = out.trackers[0];
  EXPECT_EQ(s.name, "static");
  EXPECT_EQ(s.description, StaticTrackerEntry().description);
  EXPECT_FALSE(s.external);
  EXPECT_EQ(s.videos, 2);
  EXPECT_NEAR(s.all.occlusion_accuracy, (1 + 7.0 / 8) / 2, kTolerance);
  ExpectAll(s.all.pts_within, (1 + 5.0 / 7) / 2);
  ExpectAll(s.all.jaccard, (1 + 0.5) / 2);
  EXPECT_NEAR(s.all.average_jaccard, 0.75, kTolerance);
  // moving: point 3 of future 1 only, visible, never within 16
  EXPECT_EQ(s.videos_moving, 1);
  EXPECT_NEAR(s.moving_share, 1.0 / (2 * 4), kTolerance);
  EXPECT_NEAR(s.moving.occlusion_accuracy, 1.0, kTolerance);
  ExpectAll(s.moving.pts_within, 0.0);
  ExpectAll(s.moving.jaccard, 0.0);
  EXPECT_GE(s.seconds, 0.0);

  // the truth scores 1 on both
  const TrackerScore& t = out.trackers[1];
  EXPECT_EQ(t.name, "external-tracker:truth");
  EXPECT_TRUE(t.external);
  EXPECT_NEAR(t.all.occlusion_accuracy, 1.0, kTolerance);
  ExpectAll(t.all.pts_within, 1.0);
  ExpectAll(t.all.jaccard, 1.0);
  ExpectAll(t.moving.jaccard, 1.0);
  EXPECT_EQ(t.videos_moving, 1);
}

TEST_F(ScoreTrackersTest, TheSameRowsOnOneThreadAsOnTwo) {
  const dataset::Manifest manifest = dataset::Manifest::Read(WriteDataset(root_, "first"));
  SplitScore one, two;
  ScoreTrackers(manifest, TrackedSplit(), {StaticTrackerEntry(), TruthEntry()}, 1, &one);
  ScoreTrackers(manifest, TrackedSplit(), {StaticTrackerEntry(), TruthEntry()}, 2, &two);
  ASSERT_EQ(one.trackers.size(), two.trackers.size());
  for (std::size_t i = 0; i < one.trackers.size(); ++i) {
    EXPECT_EQ(one.trackers[i].all.Named(), two.trackers[i].all.Named());
    EXPECT_EQ(one.trackers[i].moving.Named(), two.trackers[i].moving.Named());
  }
}

TEST_F(ScoreTrackersTest, WithoutMovingPointsTheMovingRowIsNotAvailable) {
  // future 1 made still like future 0: no point moves in the split
  const dataset::Manifest manifest = dataset::Manifest::Read(WriteDataset(root_, "first"));
  EvalSplit split = TrackedSplit();
  const std::vector<float> query = QueryGrid{kSize, kSize, kGrid, kGrid}.Points();
  std::vector<float> still;
  for (int i = 0; i < kFutures * kFrames; ++i)
    still.insert(still.end(), query.begin(), query.end());
  split.scenes[0].tracks = FloatArray({kFutures, kFrames, kGrid, kGrid, 2}, still);
  SplitScore out;
  ScoreTrackers(manifest, split, {StaticTrackerEntry()}, 1, &out);
  ASSERT_EQ(out.trackers.size(), 1u);
  const TrackerScore& s = out.trackers[0];
  EXPECT_EQ(s.videos, 2);
  EXPECT_EQ(s.videos_moving, 0);
  EXPECT_EQ(s.moving_share, 0.0);
  EXPECT_TRUE(std::isnan(s.moving.occlusion_accuracy));
  EXPECT_TRUE(std::isnan(s.moving.average_jaccard));
  EXPECT_TRUE(std::isnan(s.moving.pts_within[2]));
  EXPECT_TRUE(std::isnan(s.moving.jaccard[4]));
  // over all points only the occluded entry of future 1 is wrong (1 of 8)
  EXPECT_NEAR(s.all.occlusion_accuracy, (1 + 7.0 / 8) / 2, kTolerance);
  ExpectAll(s.all.pts_within, 1.0);
}

TEST_F(ScoreTrackersTest, ATrackerNeedingFramesIsNotRunOnASplitWithoutThem) {
  const dataset::Manifest manifest = dataset::Manifest::Read(WriteDataset(root_, "first"));
  SplitScore out;
  ScoreTrackers(manifest, TrackedSplit(), {NeedsFramesEntry(), StaticTrackerEntry()}, 1, &out);
  ASSERT_EQ(out.trackers_not_run.size(), 1u);
  EXPECT_EQ(out.trackers_not_run[0],
            "reader: needs every frame of the true videos; split 'eval-id' kept frames 'first' "
            "(generate it with --frames all)");
  ASSERT_EQ(out.trackers.size(), 1u);
  EXPECT_EQ(out.trackers[0].name, "static");

  // nothing to run: no file of the split is read (this one has no scene folder)
  fs::remove_all(dataset::SceneDir(root_, "eval-id", dataset::SceneId(0)));
  SplitScore none;
  ScoreTrackers(manifest, TrackedSplit(), {NeedsFramesEntry()}, 1, &none);
  EXPECT_TRUE(none.trackers.empty());
  EXPECT_EQ(none.trackers_not_run.size(), 1u);
}

}  // namespace
}  // namespace ft::benchmarks
