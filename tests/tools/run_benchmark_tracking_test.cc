// The point-tracking side of run-benchmark, as a user runs it (docs/tapvid.md): a tiny dataset
// kept with --frames all, the built-in trackers, an external tracker fed the true tracks (as
// they are, and through a video.json of another resolution) scoring exactly 1 with a
// tracked-gt row of best-of-K 0, a split without frames, and bad tracker folders.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "benchmarks/external/video_mapping.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "tests/benchmarks/benchmark_test_data.h"

namespace {

namespace fs = std::filesystem;
using ::ft::benchmarks::testing::FreshTempDir;
using ::ft::benchmarks::testing::RunTool;
using ::ft::benchmarks::testing::ToolResult;
using ::ft::test_support::TempDir;
using ::testing::HasSubstr;

constexpr int kFutures = 3;
const char* const kScenes[] = {"00000", "00001"};

class TrackingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new TempDir("tracking");
    const std::string common =
        " --engine bullet --seed 5 --resolution 128 --grid 16 "
        "--frames-per-future 16 --scenes 2 --threads 2 --futures " +
        std::to_string(kFutures) + " --out " + (root_->path() / "data").string();
    made_ = new ToolResult(RunTool("generate-dataset", "--split eval-id --frames all" + common));
    if (made_->code == 0) {
      *made_ = RunTool("generate-dataset", "--split eval-first --frames first" + common);
    }
  }
  static void TearDownTestSuite() {
    delete root_;
    delete made_;
  }
  void SetUp() override { ASSERT_EQ(made_->code, 0) << made_->output; }

  // The true tracks of every video into <dir>/eval-id/<scene>/f<NNN>/, mapped to a 720 x 480
  // video (the frame upsampled to 480 x 480, padded by 120 px left and right) when `padded`.
  static void WriteTruth(const fs::path& dir, bool padded) {
    const ft::benchmarks::VideoMapping mapping(128, 128, 720, 480, {120, 0, 480, 480});
    for (const char* id : kScenes) {
      const ft::NpyArray tracks = ft::ReadNpy(root_->path() / "data/eval-id" / id / "tracks.npy");
      const ft::NpyArray visible = ft::ReadNpy(root_->path() / "data/eval-id" / id / "visible.npy");
      const std::int64_t entries = 16 * 16 * 16;
      for (int f = 0; f < kFutures; ++f) {
        const fs::path d = dir / "eval-id" / id / ("f00" + std::to_string(f));
        fs::create_directories(d);
        const float* xy = tracks.Data<float>() + f * entries * 2;
        std::vector<float> t(xy, xy + entries * 2);
        if (padded) mapping.ToVideo(&t);
        ft::WriteNpy(d / "tracks.npy", {16, 16, 16, 2}, t);
        const std::uint8_t* v = visible.Data<std::uint8_t>() + f * entries;
        ft::WriteNpy(d / "visible.npy", {16, 16, 16}, std::vector<std::uint8_t>(v, v + entries));
      }
    }
    if (padded) {
      std::ofstream(dir / "video.json")
          << R"({"video_size": [720, 480], "content": [120, 0, 480, 480]})";
    }
  }

  static ToolResult Run(const std::string& methods, const fs::path& out,
                        const std::string& extra = "", int samples = kFutures) {
    return RunTool("run-benchmark", "--data " + (root_->path() / "data").string() + " --methods " +
                                        methods + " --samples " + std::to_string(samples) +
                                        " --threads 2 --pictures 0 --out " + out.string() + " " +
                                        extra);
  }

  static TempDir* root_;
  static ToolResult* made_;
};
TempDir* TrackingTest::root_ = nullptr;
ToolResult* TrackingTest::made_ = nullptr;

const ft::Json& Tracker(const ft::Json& split, const std::string& name) {
  for (const auto& t : split.at("point_tracking").at("trackers")) {
    if (t.at("tracker") == name) return t;
  }
  static const ft::Json none;
  ADD_FAILURE() << "no tracker " << name;
  return none;
}

double BestOfK(const ft::Json& split, const std::string& method) {
  for (const auto& m : split.at("methods")) {
    if (m.at("method") == method) return m.at("metrics").at("best_of_k").get<double>();
  }
  ADD_FAILURE() << "no method " << method;
  return -1;
}

TEST_F(TrackingTest, TrueTracksScoreOneAndTheirTrackedGtRowBestOfKZero) {
  const fs::path dir = FreshTempDir("ft_tracking_truth");
  WriteTruth(dir / "truth", false);
  WriteTruth(dir / "padded", true);
  const ToolResult r = Run("static,external-tracker:truth=" + (dir / "truth").string() +
                               ",external-tracker:padded=" + (dir / "padded").string(),
                           dir / "report", "--splits eval-id");
  ASSERT_EQ(r.code, 0) << r.output;
  const ft::Json split = ft::ReadJsonFile(dir / "report/leaderboard.json").at("splits").at(0);
  for (const char* name : {"external-tracker:truth", "external-tracker:padded"}) {
    const ft::Json& t = Tracker(split, name);
    EXPECT_EQ(t.at("videos"), 2 * kFutures);
    for (const char* subset : {"all", "moving"}) {
      for (const char* key :
           {"occlusion_accuracy", "average_jaccard", "average_pts_within_thresh"}) {
        EXPECT_EQ(t.at(subset).at(key).get<double>(), 1.0) << name << " " << subset << " " << key;
      }
    }
  }
  EXPECT_EQ(BestOfK(split, "tracked-gt:truth"), 0.0);
  EXPECT_LT(BestOfK(split, "tracked-gt:padded"), 1e-6);  // float32 rounding of the mapping
  // the built-in references are there, and worse
  EXPECT_LT(Tracker(split, "static").at("moving").at("average_jaccard").get<double>(), 0.5);
  EXPECT_LT(Tracker(split, "dis-flow").at("all").at("average_jaccard").get<double>(), 1.0);
  std::ifstream md(dir / "report/leaderboard.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("### eval-id: point tracking"));
  EXPECT_THAT(text, HasSubstr("| external-tracker:truth | 1.000 | 1.000 | 1.000 | 1.000 |"));
  EXPECT_THAT(text, HasSubstr("| tracked-gt:truth |"));
  fs::remove_all(dir);
}

TEST_F(TrackingTest, ASplitWithoutFramesListsTheFlowTrackerAsNotRun) {
  const fs::path dir = FreshTempDir("ft_tracking_first");
  const ToolResult r = Run("static", dir / "report", "--splits eval-first");
  ASSERT_EQ(r.code, 0) << r.output;
  const ft::Json split = ft::ReadJsonFile(dir / "report/leaderboard.json").at("splits").at(0);
  EXPECT_EQ(split.at("point_tracking").at("trackers").size(), 1u);
  EXPECT_THAT(split.at("point_tracking").at("not_run").at(0).get<std::string>(),
              HasSubstr("dis-flow: needs every frame"));
  // --trackers none: no table
  ASSERT_EQ(Run("static", dir / "none", "--splits eval-first --trackers none").code, 0);
  std::ifstream md(dir / "none/leaderboard.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, ::testing::Not(HasSubstr("point tracking")));
  fs::remove_all(dir);
}

TEST_F(TrackingTest, BadTrackerFoldersExitWith2NamingTheFile) {
  const fs::path dir = FreshTempDir("ft_tracking_bad");
  WriteTruth(dir / "t", false);
  const std::string spec = "external-tracker:t=" + (dir / "t").string();
  const auto expect_bad = [&](const std::string& what, int samples = kFutures) {
    const ToolResult r = Run(spec, dir / "report", "--splits eval-id", samples);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(what));
    EXPECT_FALSE(fs::exists(dir / "report/leaderboard.md"));
  };
  // a visibility that is not 0/1
  const fs::path vis = dir / "t/eval-id/00001/f002/visible.npy";
  ft::WriteNpy(vis, {16, 16, 16}, std::vector<std::uint8_t>(16 * 16 * 16, 3));
  expect_bad("f002/visible.npy' (scene eval-id/00001, future 2): value 3");
  // a missing file
  fs::remove(vis);
  expect_bad("f002/visible.npy' (scene eval-id/00001, future 2): missing; expected uint8");
  // more samples than true futures
  expect_bad("--samples K = 4 but split 'eval-id' has 3 true futures", 4);
  // a malformed video.json
  std::ofstream(dir / "t/video.json") << R"({"video_size": [0, 480], "content": [0, 0, 1, 1]})";
  expect_bad("video.json': video_size");
  fs::remove_all(dir);
}

}  // namespace
