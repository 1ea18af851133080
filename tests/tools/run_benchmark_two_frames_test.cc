// forecaster-2f through run-benchmark, as a user runs it: a tiny 2-frame checkpoint trained with
// train-forecaster, scored on a split kept with --frames all from frames 0 and 1 of future 0;
// on a split kept with --frames first it is listed as not run in the markdown, JSON and HTML
// while the other methods' rows are those of a run without it; sharded runs agree; a run in
// which no method can run, and a split missing a frame 1 it claims to keep, are bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "core/png.h"
#include "core/rng.h"
#include "model/track_model.h"
#include "tests/benchmarks/tiny_checkpoint.h"

namespace {

namespace fs = std::filesystem;
using ::ft::benchmarks::testing::RunTool;
using ::ft::benchmarks::testing::ToolResult;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr int kSamples = 2;
const char* const kNotRun =
    "forecaster-2f: needs frame 1 of the true futures (frames/f000/rgb_00001.png); split "
    "'eval-first' was kept with --frames first (generate it with --frames all)";

// The JSON without what differs between identical runs: timings.
ft::Json WithoutTimings(ft::Json j) {
  if (j.is_object()) {
    for (const char* k : {"timings", "predict_seconds", "seconds"}) j.erase(k);
    for (auto& [key, value] : j.items()) value = WithoutTimings(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = WithoutTimings(value);
  }
  return j;
}

const ft::Json& Split(const ft::Json& board, const std::string& name) {
  for (const ft::Json& s : board.at("splits")) {
    if (s.at("name") == name) return s;
  }
  static const ft::Json none;
  ADD_FAILURE() << "no split " << name;
  return none;
}

std::vector<std::string> MethodNames(const ft::Json& split) {
  std::vector<std::string> names;
  for (const ft::Json& m : split.at("methods")) names.push_back(m.at("method"));
  return names;
}

// The CSV without the lines of `method`.
std::string WithoutRowsOf(const std::string& csv, const std::string& method) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.find("," + method + ",") == std::string::npos) out += line + "\n";
  }
  return out;
}

// Splits eval-id (frames all) and eval-first (frames first), 2 scenes x 2 futures each, and
// the 2-frame checkpoint <root>/checkpoints/forecaster-2f trained on a train split.
class RunBenchmarkTwoFrames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    namespace t = ft::benchmarks::testing;
    root_ = new fs::path(t::FreshTempDir("ft_two_frames"));
    const fs::path data = *root_ / "data";
    error_ = new std::string(t::MakeTinySplit(data, "train", "all", 4, 1));
    if (error_->empty()) *error_ = t::MakeTinySplit(data, "eval-id", "all", 2, 2);
    if (error_->empty()) *error_ = t::MakeTinySplit(data, "eval-first", "first", 2, 2);
    if (error_->empty()) *error_ = t::TrainTinyForecaster(data, "train", 2, *root_ / "train");
    if (!error_->empty()) return;
    fs::create_directories(*root_ / "checkpoints");
    fs::copy(*root_ / "train/forecaster", *root_ / "checkpoints/forecaster-2f");
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete error_;
  }
  void SetUp() override { ASSERT_EQ(*error_, "") << "making the data failed"; }

  static ToolResult Run(const std::string& methods, const fs::path& out,
                        const std::string& extra = "", const fs::path& data = {}) {
    return RunTool("run-benchmark",
                   "--data '" + (data.empty() ? *root_ / "data" : data).string() + "' --methods " +
                       methods + " --samples " + std::to_string(kSamples) + " --checkpoints '" +
                       (*root_ / "checkpoints").string() + "' --threads 2 --pictures 1 --out '" +
                       out.string() + "' " + extra);
  }

  static fs::path* root_;
  static std::string* error_;
};
fs::path* RunBenchmarkTwoFrames::root_ = nullptr;
std::string* RunBenchmarkTwoFrames::error_ = nullptr;

TEST_F(RunBenchmarkTwoFrames, ScoredWhereFrameOneIsKeptListedAsNotRunElsewhere) {
  const fs::path with = *root_ / "with", without = *root_ / "without";
  const ToolResult r = Run("static,forecaster-2f", with);
  ASSERT_EQ(r.code, 0) << r.output;
  const ToolResult plain = Run("static", without);
  ASSERT_EQ(plain.code, 0) << plain.output;

  // eval-id: a row of finite scores, sampled from the data's frames 0 and 1 of future 0
  const ft::Json board = ft::ReadJsonFile(with / "leaderboard.json");
  const ft::Json& id = Split(board, "eval-id");
  EXPECT_EQ(MethodNames(id), (std::vector<std::string>{"static", "forecaster-2f"}));
  EXPECT_FALSE(id.contains("methods_not_run"));
  const ft::Json& scores = id.at("methods").at(1).at("metrics");
  for (const char* key :
       {"fvmd", "fvmd_s", "best_of_k", "mse_min", "mse_mean", "energy_distance", "kappa"}) {
    ASSERT_TRUE(scores.at(key).is_number()) << key;
    EXPECT_TRUE(std::isfinite(scores.at(key).get<double>())) << key;
  }
  EXPECT_GT(scores.at("kappa").get<double>(), 0.0);  // its samples differ
  const fs::path scene = *root_ / "data/eval-id/00000";
  const ft::Image8 frame0 = ft::ReadPng(scene / "image.png");
  const ft::Image8 frame1 = ft::ReadPng(scene / "frames/f000/rgb_00001.png");
  const ft::model::TrackModel model =
      ft::model::TrackModel::Load(*root_ / "checkpoints/forecaster-2f");
  const std::uint64_t seed = ft::DeriveSeed(ft::DeriveSeed(0, ft::HashString("eval-id")), 0);
  const std::vector<float> expected = model.Sample({frame0, frame1}, kSamples, seed);
  const std::vector<float> frame0_twice = model.Sample({frame0, frame0}, kSamples, seed);
  const ft::NpyArray cached = ft::ReadNpy(with / "cache/eval-id/00000/forecaster-2f.npy");
  // the same build and thread count give the same bits (docs/forecaster.md)
  const float* data = cached.Data<float>();
  EXPECT_EQ(std::vector<float>(data, data + cached.NumElements()), expected);
  ASSERT_NE(frame0_twice, expected) << "frame 1 does not change the samples";

  // eval-first: no row, listed as not run in the markdown, the JSON and the HTML
  const ft::Json& first = Split(board, "eval-first");
  EXPECT_EQ(MethodNames(first), (std::vector<std::string>{"static"}));
  EXPECT_EQ(first.at("methods_not_run"), ft::Json::array({kNotRun}));
  const std::string md = ft::ReadFile(with / "leaderboard.md");
  EXPECT_THAT(md, HasSubstr("\nNot run on this split:\n- " + std::string(kNotRun) + "\n"));
  EXPECT_EQ(md.find("| forecaster-2f |"), md.rfind("| forecaster-2f |")) << "one row: eval-id's";
  EXPECT_THAT(ft::ReadFile(with / "leaderboard.html"),
              HasSubstr("<p class=\"note not-run\">Not run on this split: forecaster-2f: needs "
                        "frame 1 of the true futures"));

  // the other rows are those of the run without it
  const std::string csv = ft::ReadFile(with / "leaderboard.csv");
  EXPECT_THAT(csv, HasSubstr("\neval-id,forecaster-2f,"));
  EXPECT_THAT(csv, Not(HasSubstr("eval-first,forecaster-2f")));
  EXPECT_EQ(WithoutRowsOf(csv, "forecaster-2f"), ft::ReadFile(without / "leaderboard.csv"));
  ft::Json first_with = WithoutTimings(first);
  first_with.erase("methods_not_run");
  const ft::Json plain_board = ft::ReadJsonFile(without / "leaderboard.json");
  EXPECT_EQ(first_with, WithoutTimings(Split(plain_board, "eval-first")));
  EXPECT_EQ(WithoutTimings(id.at("methods").at(0)).at("metrics"),
            WithoutTimings(Split(plain_board, "eval-id").at("methods").at(0)).at("metrics"));
  EXPECT_THAT(ft::ReadFile(without / "leaderboard.md"),
              Not(HasSubstr("Not run on this split:\n- forecaster")));
}

TEST_F(RunBenchmarkTwoFrames, ShardsMakeThePredictionsTheFinalRunScores) {
  const fs::path whole = *root_ / "whole", sharded = *root_ / "sharded";
  ASSERT_EQ(Run("static,forecaster-2f", whole).code, 0);
  for (const char* shard : {"0/2", "1/2"}) {
    const ToolResult r = Run("static,forecaster-2f", sharded, std::string("--shard ") + shard);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const ToolResult r = Run("static,forecaster-2f", sharded);
  ASSERT_EQ(r.code, 0) << r.output;
  // 2 methods x 2 scenes on eval-id, static's 2 on eval-first
  EXPECT_THAT(r.output, HasSubstr("(0 predictions computed, 6 reused)"));
  EXPECT_EQ(ft::ReadFile(sharded / "leaderboard.csv"), ft::ReadFile(whole / "leaderboard.csv"));
  EXPECT_EQ(
      Split(ft::ReadJsonFile(sharded / "leaderboard.json"), "eval-first").at("methods_not_run"),
      ft::Json::array({kNotRun}));
}

// Bad input: no method can run on the splits asked; a split kept with every frame that lacks a
// scene's frame 1. Either is exit 2 with the reason, before any work, and no leaderboard.
TEST_F(RunBenchmarkTwoFrames, NothingToRunOrAMissingFrameOneIsBadInput) {
  const fs::path none = *root_ / "none";
  const ToolResult r = Run("forecaster-2f", none, "--splits eval-first");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--methods: no method can run on the splits asked: " +
                                  std::string(kNotRun)));
  EXPECT_FALSE(fs::exists(none / "leaderboard.md"));

  const fs::path data = *root_ / "broken";
  fs::copy(*root_ / "data", data, fs::copy_options::recursive);
  const fs::path gone = data / "eval-id/00001/frames/f000/rgb_00001.png";
  fs::remove(gone);
  const fs::path out = *root_ / "broken-out";
  const ToolResult b = Run("static,forecaster-2f", out, "--splits eval-id", data);
  EXPECT_EQ(b.code, 2) << b.output;
  EXPECT_THAT(b.output, HasSubstr(gone.string()));
  EXPECT_FALSE(fs::exists(out / "leaderboard.md"));
  EXPECT_FALSE(fs::exists(out / "cache")) << "predictions were made";
}

}  // namespace
