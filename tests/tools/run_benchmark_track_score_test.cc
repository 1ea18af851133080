// run-benchmark track-score as a user runs it: the TAP-Vid keys, exact tracks scoring 1, the
// --size scaling, and bad inputs exiting with code 2 and naming the file (docs/tapvid.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/npy.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class TrackScoreCliTest : public ::testing::Test {
 protected:
  // 2 videos, T = 4, a 2 x 3 grid; point 0 moves 3 px per frame, the others stay
  void SetUp() override {
    tracks_.resize(2 * 4 * 6 * 2);
    for (int v = 0; v < 2; ++v) {
      for (int t = 0; t < 4; ++t) {
        for (int p = 0; p < 6; ++p) {
          const std::size_t i = static_cast<std::size_t>(((v * 4 + t) * 6 + p) * 2);
          tracks_[i] = 20.0f + 40.0f * p + (p == 0 ? 3.0f * t : 0.0f);
          tracks_[i + 1] = 30.0f + 10.0f * v;
        }
      }
    }
    visible_.assign(2 * 4 * 6, 1);
    Write("gt", tracks_, visible_);
  }

  void Write(const std::string& name, const std::vector<float>& xy,
             const std::vector<std::uint8_t>& vis) {
    ft::WriteNpy(dir_ / (name + "_tracks.npy"), {2, 4, 2, 3, 2}, xy);
    ft::WriteNpy(dir_ / (name + "_visible.npy"), {2, 4, 2, 3}, vis);
  }
  ft::testing::ToolResult Run(const std::string& pred, const std::string& extra = "") {
    const auto p = [&](const std::string& f) { return (dir_ / f).string(); };
    return ft::testing::RunBuiltTool(
        "run-benchmark", "track-score --gt-tracks " + p("gt_tracks.npy") + " --gt-visible " +
                             p("gt_visible.npy") + " --pred-tracks " + p(pred + "_tracks.npy") +
                             " --pred-visible " + p(pred + "_visible.npy") + " --json " +
                             p("out.json") + " " + extra);
  }
  ft::Json Report() const { return ft::ReadJsonFile(dir_ / "out.json"); }

  const ft::test_support::TempDir tmp_{"track_score"};
  const fs::path dir_ = tmp_.path();
  std::vector<float> tracks_;
  std::vector<std::uint8_t> visible_;
};

TEST_F(TrackScoreCliTest, ExactTracksScoreOneUnderTapVidKeys) {
  const auto r = Run("gt");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(dir_ / "out.json");
  const ft::OrderedJson j = ft::OrderedJson::parse(in);  // in file order
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"occlusion_accuracy", "pts_within_1", "pts_within_2",
                                            "pts_within_4", "pts_within_8", "pts_within_16",
                                            "jaccard_1", "jaccard_2", "jaccard_4", "jaccard_8",
                                            "jaccard_16", "average_jaccard",
                                            "average_pts_within_thresh", "per_video", "config"}));
  for (const char* k : {"occlusion_accuracy", "average_jaccard", "average_pts_within_thresh"}) {
    EXPECT_EQ(j[k].get<double>(), 1.0) << k;
  }
  EXPECT_EQ(j["config"]["videos_scored"], 2);
}

TEST_F(TrackScoreCliTest, StaticPredictionOnMovingPointsAndSizeScaling) {
  // the prediction keeps every point at frame 0: only point 0 (moving) is wrong, by 3t px
  std::vector<float> still = tracks_;
  for (int v = 0; v < 2; ++v) {
    for (int t = 1; t < 4; ++t) still[static_cast<std::size_t>(((v * 4 + t) * 6) * 2)] = 20.0f;
  }
  Write("still", still, visible_);
  ASSERT_EQ(Run("still", "--subset moving").code, 0);
  ft::Json j = Report();
  // errors 3, 6, 9 px: within 4 -> 1/3, within 8 -> 2/3, within 16 -> 1
  EXPECT_DOUBLE_EQ(j["pts_within_4"].get<double>(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(j["pts_within_8"].get<double>(), 2.0 / 3.0);
  EXPECT_EQ(j["config"]["subset"], "moving");
  // the same pixels in a 512-wide frame are half as far in the 256 x 256 frame: 1.5, 3, 4.5
  ASSERT_EQ(Run("still", "--subset moving --size 512,256").code, 0);
  j = Report();
  EXPECT_DOUBLE_EQ(j["pts_within_2"].get<double>(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(j["pts_within_4"].get<double>(), 2.0 / 3.0);
  // over all points: 15 of 18 entries exact
  ASSERT_EQ(Run("still").code, 0);
  EXPECT_DOUBLE_EQ(Report()["pts_within_1"].get<double>(), 15.0 / 18.0);
}

TEST_F(TrackScoreCliTest, BadInputsExitWith2NamingTheFile) {
  std::vector<std::uint8_t> two = visible_;
  two[5] = 2;
  Write("badvis", tracks_, two);
  auto r = Run("badvis");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("badvis_visible.npy' (--pred-visible): value 2"));

  ft::WriteNpy(dir_ / "short_tracks.npy", {2, 3, 2, 3, 2}, std::vector<float>(2 * 3 * 6 * 2, 1.0f));
  ft::WriteNpy(dir_ / "short_visible.npy", {2, 4, 2, 3}, visible_);
  r = Run("short");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("short_tracks.npy' (--pred-tracks): expected a float32 array"));

  std::vector<float> nan = tracks_;
  nan[7] = std::numeric_limits<float>::quiet_NaN();
  Write("nan", nan, visible_);
  r = Run("nan");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("non-finite value"));

  EXPECT_EQ(Run("gt", "--size 256").code, 2);
  EXPECT_EQ(Run("gt", "--subset some").code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out.json"));
}

}  // namespace
