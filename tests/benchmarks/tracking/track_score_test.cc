// The scoring of tracks behind `run-benchmark track-score` (docs/tapvid.md): true tracks
// against themselves, cases worked out by hand (a known offset at several frame sizes, a mixed
// case of misses and visibility errors, the moving subset, the mean over videos), the JSON of
// the keys, and RunTrackScore's report and refusals naming the flag.
#include "benchmarks/tracking/track_score.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "metrics/point_tracks.h"
#include "tests/support/temp_tree.h"

namespace ft::benchmarks {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::DoubleNear;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kEps = 1e-12;

// V videos of T frames and P points: tracks [V, T, P, 2], visibility [V, T, P].
struct Tracks {
  int videos = 0, frames = 0, points = 0;
  std::vector<float> xy;
  std::vector<std::uint8_t> visible;

  Tracks(int v, int t, int p)
      : videos(v),
        frames(t),
        points(p),
        xy(static_cast<std::size_t>(v) * t * p * 2, 0.0f),
        visible(static_cast<std::size_t>(v) * t * p, 1) {}
  std::size_t At(int v, int t, int p) const {
    return (static_cast<std::size_t>(v) * frames + t) * points + p;
  }
  void Set(int v, int t, int p, float x, float y) {
    xy[2 * At(v, t, p)] = x;
    xy[2 * At(v, t, p) + 1] = y;
  }
  // every position moved by (dx, dy) at frames 1..T-1 (frame 0, the query, is not evaluated)
  Tracks Shifted(float dx, float dy) const {
    Tracks s = *this;
    for (int v = 0; v < videos; ++v) {
      for (int t = 1; t < frames; ++t) {
        for (int p = 0; p < points; ++p) {
          s.xy[2 * At(v, t, p)] += dx;
          s.xy[2 * At(v, t, p) + 1] += dy;
        }
      }
    }
    return s;
  }
};

metrics::TapVidResult Score(const Tracks& gt, const Tracks& pred, PointSubset subset,
                            int width = metrics::kTapVidFrameSize,
                            int height = metrics::kTapVidFrameSize) {
  const auto [sx, sy] = metrics::TapVidScale(width, height);
  return ScoreTracking(gt.xy.data(), gt.visible.data(), pred.xy.data(), pred.visible.data(),
                       gt.videos, gt.frames, gt.points, subset, sx, sy);
}

// 1 video, T = 4, 3 static points spread over a 256 x 256 frame, point 2 occluded at frame 2.
Tracks StaticGrid() {
  Tracks g(1, 4, 3);
  for (int t = 0; t < 4; ++t) {
    g.Set(0, t, 0, 40, 40);
    g.Set(0, t, 1, 128, 60);
    g.Set(0, t, 2, 200, 220);
  }
  g.visible[g.At(0, 2, 2)] = 0;
  return g;
}

void ExpectAll(const std::array<double, 5>& values, const std::array<double, 5>& want) {
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_THAT(values[i], DoubleNear(want[i], kEps)) << "threshold " << i;
  }
}

TEST(TrackScore, TrueTracksAgainstThemselvesArePerfect) {
  Tracks gt = StaticGrid();
  gt.Set(0, 3, 1, 150, 90);  // a moving point too
  for (PointSubset subset : {PointSubset::kAll, PointSubset::kMoving}) {
    const metrics::TapVidResult r = Score(gt, gt, subset);
    EXPECT_DOUBLE_EQ(r.mean.occlusion_accuracy, 1.0);
    ExpectAll(r.mean.pts_within, {1, 1, 1, 1, 1});
    ExpectAll(r.mean.jaccard, {1, 1, 1, 1, 1});
    EXPECT_DOUBLE_EQ(r.mean.average_jaccard, 1.0);
    EXPECT_DOUBLE_EQ(r.mean.average_pts_within_thresh, 1.0);
    EXPECT_EQ(r.scored, std::vector<int>{0});
  }
}

TEST(TrackScore, AnOffsetOfThreePixelsIsWithinFourButNotTwo) {
  // every visible point 3 px off in x at frames 1..3, the visibility right: |d|^2 = 9
  const Tracks gt = StaticGrid();
  const metrics::TapVidResult r = Score(gt, gt.Shifted(3, 0), PointSubset::kAll);
  EXPECT_DOUBLE_EQ(r.mean.occlusion_accuracy, 1.0);
  ExpectAll(r.mean.pts_within, {0, 0, 1, 1, 1});
  // TP = the visible entries within d, FP = those not within: TP / (visible + FP)
  ExpectAll(r.mean.jaccard, {0, 0, 1, 1, 1});
  EXPECT_NEAR(r.mean.average_pts_within_thresh, 0.6, kEps);
  EXPECT_NEAR(r.mean.average_jaccard, 0.6, kEps);
  // (3, 4): 5 px, within 8 only from 8 on; a diagonal (2.9, 2.9): 4.1 px, not within 4
  ExpectAll(Score(gt, gt.Shifted(3, 4), PointSubset::kAll).mean.pts_within, {0, 0, 0, 1, 1});
  ExpectAll(Score(gt, gt.Shifted(2.9f, 2.9f), PointSubset::kAll).mean.pts_within, {0, 0, 0, 1, 1});
  // exactly 4 px is not strictly within 4
  ExpectAll(Score(gt, gt.Shifted(0, 4), PointSubset::kAll).mean.pts_within, {0, 0, 0, 1, 1});
}

TEST(TrackScore, OffsetsAreMeasuredInThePixelsOfA256By256Frame) {
  // the same 3 px offset on a 512 x 128 frame: x is scaled by 1/2, y by 2
  const Tracks gt = StaticGrid();
  ExpectAll(Score(gt, gt.Shifted(3, 0), PointSubset::kAll, 512, 128).mean.pts_within,
            {0, 1, 1, 1, 1});  // 1.5 px
  ExpectAll(Score(gt, gt.Shifted(0, 3), PointSubset::kAll, 512, 128).mean.pts_within,
            {0, 0, 0, 1, 1});  // 6 px
  ExpectAll(Score(gt, gt.Shifted(3, 0), PointSubset::kAll, 128, 128).mean.pts_within,
            {0, 0, 0, 1, 1});
  ExpectAll(Score(gt, gt.Shifted(3, 0), PointSubset::kAll, 1024, 1024).mean.pts_within,
            {1, 1, 1, 1, 1});  // 0.75 px
}

// 1 video, T = 3, 2 points: point 0 static at (10, 10), visible; point 1 moves 10 px per frame
// from (100, 100) and is occluded at frame 2.
// The prediction: point 0 3 px off at frames 1 and 2 and wrongly occluded at frame 2; point 1
// 0.5 px off at frame 1 and wrongly visible at frame 2.
struct Mixed {
  Tracks gt{1, 3, 2}, pred{1, 3, 2};
  Mixed() {
    for (int t = 0; t < 3; ++t) {
      gt.Set(0, t, 0, 10, 10);
      gt.Set(0, t, 1, 100.0f + 10.0f * t, 100);
    }
    gt.visible[gt.At(0, 2, 1)] = 0;
    pred = gt;
    pred.Set(0, 1, 0, 13, 10);
    pred.Set(0, 2, 0, 13, 10);
    pred.visible[pred.At(0, 2, 0)] = 0;
    pred.Set(0, 1, 1, 110, 100.5f);
    pred.visible[pred.At(0, 2, 1)] = 1;
  }
};

TEST(TrackScore, AMixedCaseWorkedOutByHand) {
  const Mixed c;
  // evaluated entries (t, p): (1,0) (2,0) (1,1) (2,1); visibility right at (1,0) and (1,1)
  const metrics::TapVidMetrics m = Score(c.gt, c.pred, PointSubset::kAll).mean;
  EXPECT_NEAR(m.occlusion_accuracy, 0.5, kEps);
  // truly visible: (1,0) 3 px, (2,0) 3 px, (1,1) 0.5 px
  ExpectAll(m.pts_within, {1.0 / 3, 1.0 / 3, 1, 1, 1});
  EXPECT_NEAR(m.average_pts_within_thresh, 11.0 / 15, kEps);
  // d < 3: TP (1,1), FP (1,0) and (2,1): 1 / (3 + 2); d > 3: TP (1,0) (1,1), FP (2,1): 2 / 4
  ExpectAll(m.jaccard, {0.2, 0.2, 0.5, 0.5, 0.5});
  EXPECT_NEAR(m.average_jaccard, 0.38, kEps);
}

TEST(TrackScore, TheMovingSubsetScoresOnlyThePointsThatMove) {
  const Mixed c;
  // only point 1 moves: (1,1) right and within, (2,1) predicted visible while occluded
  const metrics::TapVidResult r = Score(c.gt, c.pred, PointSubset::kMoving);
  EXPECT_NEAR(r.mean.occlusion_accuracy, 0.5, kEps);
  ExpectAll(r.mean.pts_within, {1, 1, 1, 1, 1});
  ExpectAll(r.mean.jaccard, {0.5, 0.5, 0.5, 0.5, 0.5});

  // a point moves when it is more than 1 px of the 256 x 256 frame from its frame-0 position:
  // 0.75 px on a 256 frame does not, the same on a 128 frame (1.5 px) does
  Tracks gt = StaticGrid();
  gt.Set(0, 2, 0, 40.75f, 40);
  EXPECT_THAT([&] { Score(gt, gt, PointSubset::kMoving); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("no video has a point"), HasSubstr("(subset 'moving')"))));
  EXPECT_EQ(Score(gt, gt, PointSubset::kMoving, 128, 128).scored, std::vector<int>{0});
}

TEST(TrackScore, KeysAreAveragedOverTheVideosAndVideosWithoutMovingPointsLeftOut) {
  // video 0: the mixed case; video 1: static points predicted exactly
  const Mixed c;
  Tracks gt(2, 3, 2), pred(2, 3, 2);
  for (int t = 0; t < 3; ++t) {
    for (int p = 0; p < 2; ++p) {
      gt.Set(0, t, p, c.gt.xy[2 * c.gt.At(0, t, p)], c.gt.xy[2 * c.gt.At(0, t, p) + 1]);
      pred.Set(0, t, p, c.pred.xy[2 * c.pred.At(0, t, p)], c.pred.xy[2 * c.pred.At(0, t, p) + 1]);
      gt.visible[gt.At(0, t, p)] = c.gt.visible[c.gt.At(0, t, p)];
      pred.visible[pred.At(0, t, p)] = c.pred.visible[c.pred.At(0, t, p)];
      gt.Set(1, t, p, 50.0f + 100.0f * p, 70);
      pred.Set(1, t, p, 50.0f + 100.0f * p, 70);
    }
  }
  const metrics::TapVidResult all = Score(gt, pred, PointSubset::kAll);
  EXPECT_EQ(all.scored, (std::vector<int>{0, 1}));
  ASSERT_EQ(all.per_video.size(), 2u);
  EXPECT_NEAR(all.per_video[0].occlusion_accuracy, 0.5, kEps);
  EXPECT_NEAR(all.per_video[1].occlusion_accuracy, 1.0, kEps);
  EXPECT_NEAR(all.mean.occlusion_accuracy, 0.75, kEps);
  ExpectAll(all.mean.pts_within, {2.0 / 3, 2.0 / 3, 1, 1, 1});
  ExpectAll(all.mean.jaccard, {0.6, 0.6, 0.75, 0.75, 0.75});
  EXPECT_NEAR(all.mean.average_jaccard, 0.69, kEps);

  // video 1 has no moving point: the mean is video 0's
  const metrics::TapVidResult moving = Score(gt, pred, PointSubset::kMoving);
  EXPECT_EQ(moving.scored, std::vector<int>{0});
  EXPECT_NEAR(moving.mean.occlusion_accuracy, 0.5, kEps);
  ExpectAll(moving.mean.jaccard, {0.5, 0.5, 0.5, 0.5, 0.5});
}

TEST(TrackScore, ParsesTheSubsetNamingTheFlag) {
  EXPECT_EQ(ParsePointSubset("all", "--subset"), PointSubset::kAll);
  EXPECT_EQ(ParsePointSubset("moving", "--subset"), PointSubset::kMoving);
  EXPECT_STREQ(PointSubsetName(PointSubset::kAll), "all");
  EXPECT_STREQ(PointSubsetName(PointSubset::kMoving), "moving");
  for (const std::string bad : {"", "Moving", "static", "all "}) {
    EXPECT_THAT([&] { ParsePointSubset(bad, "--points"); },
                ThrowsMessage<InputError>(AllOf(HasSubstr("--points: unknown subset '" + bad + "'"),
                                                HasSubstr("expected one of: all, moving"))));
  }
}

TEST(TrackScore, TheJsonHoldsTheThirteenKeysInTapVidsOrderWithNaNAsNull) {
  metrics::TapVidMetrics m;
  m.occlusion_accuracy = 0.5;
  m.pts_within = {0.1, 0.2, 0.3, 0.4, 0.5};
  m.jaccard = {std::numeric_limits<double>::quiet_NaN(), 0.2, 0.3, 0.4, 0.5};
  m.average_jaccard = std::numeric_limits<double>::quiet_NaN();
  m.average_pts_within_thresh = 0.3;
  const OrderedJson j = TapVidJson(m);
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_THAT(
      keys, ElementsAre("occlusion_accuracy", "pts_within_1", "pts_within_2", "pts_within_4",
                        "pts_within_8", "pts_within_16", "jaccard_1", "jaccard_2", "jaccard_4",
                        "jaccard_8", "jaccard_16", "average_jaccard", "average_pts_within_thresh"));
  EXPECT_EQ(j["occlusion_accuracy"].get<double>(), 0.5);
  EXPECT_EQ(j["pts_within_4"].get<double>(), 0.3);
  EXPECT_TRUE(j["jaccard_1"].is_null());
  EXPECT_TRUE(j["average_jaccard"].is_null());
  EXPECT_EQ(j["jaccard_2"].get<double>(), 0.2);
}

// RunTrackScore on .npy files of the mixed case (grid 1 x 2) in a temporary folder.
class RunTrackScoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const Mixed c;
    WriteNpy(dir_ / "gt.npy", {1, 3, 1, 2, 2}, c.gt.xy);
    WriteNpy(dir_ / "gv.npy", {1, 3, 1, 2}, c.gt.visible);
    WriteNpy(dir_ / "p.npy", {1, 3, 1, 2, 2}, c.pred.xy);
    WriteNpy(dir_ / "pv.npy", {1, 3, 1, 2}, c.pred.visible);
    config_.gt_tracks = dir_ / "gt.npy";
    config_.gt_visible = dir_ / "gv.npy";
    config_.pred_tracks = dir_ / "p.npy";
    config_.pred_visible = dir_ / "pv.npy";
    config_.json = dir_ / "out.json";
  }

  fs::path dir_ = test_support::FreshTempDir("ft_track_score");
  TrackScoreConfig config_;
};

TEST_F(RunTrackScoreTest, WritesTheKeysPerVideoAndConfig) {
  const metrics::TapVidMetrics m = RunTrackScore(config_);
  EXPECT_NEAR(m.occlusion_accuracy, 0.5, kEps);
  ExpectAll(m.jaccard, {0.2, 0.2, 0.5, 0.5, 0.5});
  const Json report = ReadJsonFile(config_.json);
  EXPECT_NEAR(report["average_jaccard"].get<double>(), 0.38, kEps);
  EXPECT_NEAR(report["pts_within_1"].get<double>(), 1.0 / 3, kEps);
  ASSERT_EQ(report["per_video"].size(), 1u);
  EXPECT_EQ(report["per_video"][0]["video"], 0);
  EXPECT_NEAR(report["per_video"][0]["occlusion_accuracy"].get<double>(), 0.5, kEps);
  const Json& config = report["config"];
  EXPECT_EQ(config["size"], Json::array({256, 256}));
  EXPECT_EQ(config["scale"], Json::array({1.0, 1.0}));
  EXPECT_EQ(config["subset"], "all");
  EXPECT_EQ(config["grid"], Json::array({1, 2}));
  EXPECT_EQ(config["videos"], 1);
  EXPECT_EQ(config["frames"], 3);
}

TEST_F(RunTrackScoreTest, ScalesBySizeAndScoresTheSubset) {
  // on a 1024 x 1024 frame the 3 px misses are 0.75 px
  config_.size = "1024,1024";
  ExpectAll(RunTrackScore(config_).pts_within, {1, 1, 1, 1, 1});
  EXPECT_EQ(ReadJsonFile(config_.json)["config"]["scale"], Json::array({0.25, 0.25}));
  config_.size = "";
  config_.subset = "moving";
  ExpectAll(RunTrackScore(config_).jaccard, {0.5, 0.5, 0.5, 0.5, 0.5});
  EXPECT_EQ(ReadJsonFile(config_.json)["config"]["subset"], "moving");
}

TEST_F(RunTrackScoreTest, RefusesBadSizesNamingTheFlag) {
  for (const std::string bad :
       {"256", "256x256", "256,", ",256", "256,256,", "0,256", "256,0", "-1,256", "65537,256",
        "256,65537", "a,b", "256,b", "99999999999,256", "256.5,256"}) {
    config_.size = bad;
    EXPECT_THAT([&] { RunTrackScore(config_); },
                ThrowsMessage<InputError>(
                    AllOf(HasSubstr("--size: expected W,H"), HasSubstr("got '" + bad + "'"))))
        << bad;
  }
  // the bounds themselves are accepted
  config_.size = "65536,1";
  EXPECT_NO_THROW(RunTrackScore(config_));
  EXPECT_EQ(ReadJsonFile(config_.json)["config"]["size"], Json::array({65536, 1}));
}

TEST_F(RunTrackScoreTest, RefusesAMissingJsonAndAnUnknownSubset) {
  TrackScoreConfig c = config_;
  c.json.clear();
  EXPECT_THAT([&] { RunTrackScore(c); },
              ThrowsMessage<InputError>(HasSubstr("--json: an output path is required")));
  c = config_;
  c.subset = "some";
  EXPECT_THAT([&] { RunTrackScore(c); },
              ThrowsMessage<InputError>(HasSubstr("--subset: unknown subset 'some'")));
  EXPECT_FALSE(fs::exists(config_.json));
}

TEST_F(RunTrackScoreTest, RefusesBadArraysNamingTheFileAndFlag) {
  const auto refused = [&](const std::string& what) {
    EXPECT_THAT([&] { RunTrackScore(config_); }, ThrowsMessage<InputError>(HasSubstr(what)));
  };
  // a prediction of another grid
  WriteNpy(dir_ / "p2.npy", {1, 3, 2, 1, 2}, Mixed().pred.xy);
  config_.pred_tracks = dir_ / "p2.npy";
  refused("'" + (dir_ / "p2.npy").string() + "' (--pred-tracks): expected a float32 array");
  refused("with [V, T, Gy, Gx] = [1, 3, 1, 2] (as --gt-tracks), got float32 [1, 3, 2, 1, 2]");
  config_.pred_tracks = dir_ / "p.npy";

  // a visibility of 2
  std::vector<std::uint8_t> vis = Mixed().pred.visible;
  vis[3] = 2;
  WriteNpy(dir_ / "pv.npy", {1, 3, 1, 2}, vis);
  refused("(--pred-visible): value 2 at flat index 3, expected 1 (visible) or 0 (occluded)");
  WriteNpy(dir_ / "pv.npy", {1, 3, 1, 2}, Mixed().pred.visible);

  // a NaN among the true tracks
  std::vector<float> xy = Mixed().gt.xy;
  xy[7] = std::numeric_limits<float>::quiet_NaN();
  WriteNpy(dir_ / "gt.npy", {1, 3, 1, 2, 2}, xy);
  refused("(--gt-tracks): non-finite value nan at flat index 7");

  // a single frame, and tracks given as the visibility's dtype
  WriteNpy(dir_ / "gt.npy", {1, 1, 1, 2, 2}, std::vector<float>(4, 1.0f));
  refused("(--gt-tracks): expected V >= 1 videos of T >= 2 frames");
  config_.gt_tracks = dir_ / "gv.npy";
  refused("(--gt-tracks): expected a float32 array [V, T, Gy, Gx, 2], got uint8 [1, 3, 1, 2]");
  EXPECT_FALSE(fs::exists(config_.json));
}

}  // namespace
}  // namespace ft::benchmarks
