// run-benchmark score as a user runs it: exit codes, one-line errors naming the file, and the
// JSON report (docs/metrics.md, "Scoring your own arrays").
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "tests/metrics/test_tracks.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ::testing::EndsWith;
using ::testing::HasSubstr;

using Result = ft::testing::ToolResult;

Result RunTool(const std::string& args) { return ft::testing::RunBuiltTool("run-benchmark", args); }

// Tracks [S, K, T, Gy, Gx, 2] as one flat float vector (S * K random-walk samples).
std::vector<float> TrackData(std::int64_t s, std::int64_t k, std::int64_t t, std::int64_t gy,
                             std::int64_t gx, std::uint64_t seed) {
  return ft::metrics::testing::RandomWalkTracks(s * k, t, gy, gx, seed).Data();
}

void WriteTracks(const fs::path& path, std::int64_t s, std::int64_t k, std::int64_t t,
                 std::int64_t gy = 8, std::int64_t gx = 8, std::uint64_t seed = 1) {
  ft::WriteNpy(path, {s, k, t, gy, gx, 2}, TrackData(s, k, t, gy, gx, seed));
}

// Object ids [2, 8, 8] of dtype T: left half of the grid is object 1, the rest floor.
template <typename T>
void WriteObjects(const fs::path& path, ft::DType dtype, T first_value = 0) {
  std::vector<T> ids(2 * 8 * 8);
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i % 8 < 4 ? 1 : 0;
  ids[0] = first_value == 0 ? ids[0] : first_value;
  ft::WriteNpy(path, dtype, {2, 8, 8}, ids.data());
}

class ScoreCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // a valid split: 2 scenes, K_gt = 3, K_pred = 4, T = 17, 8 x 8 grid
    WriteTracks(dir_ / "gt.npy", 2, 3, 17, 8, 8, 1);
    WriteTracks(dir_ / "pred.npy", 2, 4, 17, 8, 8, 2);
    WriteObjects<std::uint8_t>(dir_ / "obj.npy", ft::DType::kUInt8);
  }

  std::string P(const char* name) const { return (dir_ / name).string(); }
  std::string Args(const std::string& extra = "") const {
    return "score --gt " + P("gt.npy") + " --pred " + P("pred.npy") + " --json " + P("out.json") +
           " " + extra;
  }
  const ft::test_support::TempDir tmp_{"score"};
  const fs::path dir_ = tmp_.path();
};

TEST_F(ScoreCliTest, WritesTheMetricKeysInOrder) {
  const Result r = RunTool(Args("--threads 2"));
  ASSERT_EQ(r.code, 0) << r.output;
  const ft::Json report = ft::ReadJsonFile(dir_ / "out.json");
  const ft::OrderedJson ordered = ft::OrderedJson::parse(ft::ReadFile(dir_ / "out.json"));
  std::vector<std::string> keys;
  for (const auto& item : ordered.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"fvmd", "fvmd_s", "best_of_k", "mse_min", "mse_mean",
                                            "mse_meant", "kappa", "kappa_gt", "energy_distance",
                                            "config"}));
  for (const char* key :
       {"fvmd", "fvmd_s", "best_of_k", "mse_min", "mse_mean", "mse_meant", "kappa", "kappa_gt"}) {
    EXPECT_TRUE(report[key].is_number()) << key;
  }
  EXPECT_LE(report["best_of_k"].get<double>(), report["mse_min"].get<double>());
  EXPECT_LE(report["mse_meant"].get<double>(), report["mse_mean"].get<double>());
  EXPECT_EQ(report["config"]["fvmd_accel"], "reference");
  EXPECT_EQ(report["config"]["pred_samples"], 4);
  EXPECT_EQ(report["config"]["gt_samples"], 3);
}

TEST_F(ScoreCliTest, ObjectsAddLrtlForEveryIntegerDtype) {
  ASSERT_EQ(RunTool(Args("--objects " + P("obj.npy"))).code, 0);
  const ft::Json u8 = ft::ReadJsonFile(dir_ / "out.json");
  ASSERT_TRUE(u8.contains("lrtl"));
  EXPECT_GT(u8["lrtl"].get<double>(), 0.0);
  EXPECT_EQ(u8["config"]["lrtl_count"], 2 * 4);  // 2 scenes x 4 samples x object 1
  WriteObjects<std::int32_t>(dir_ / "obj32.npy", ft::DType::kInt32);
  WriteObjects<std::int64_t>(dir_ / "obj64.npy", ft::DType::kInt64);
  for (const char* name : {"obj32.npy", "obj64.npy"}) {
    ASSERT_EQ(RunTool(Args("--objects " + P(name))).code, 0) << name;
    EXPECT_EQ(ft::ReadJsonFile(dir_ / "out.json")["lrtl"], u8["lrtl"]) << name;
  }
}

TEST_F(ScoreCliTest, SameNumbersForAnyThreadCountAndAccelVariant) {
  ASSERT_EQ(RunTool(Args("--threads 1")).code, 0);
  ft::Json one = ft::ReadJsonFile(dir_ / "out.json");
  ASSERT_EQ(RunTool(Args("--threads 3")).code, 0);
  ft::Json three = ft::ReadJsonFile(dir_ / "out.json");
  one.erase("config");
  three.erase("config");
  EXPECT_EQ(one, three);
  ASSERT_EQ(RunTool(Args("--fvmd-accel second-difference")).code, 0);
  const ft::Json second = ft::ReadJsonFile(dir_ / "out.json");
  EXPECT_NE(second["fvmd"], one["fvmd"]);
  EXPECT_EQ(second["best_of_k"], one["best_of_k"]);
  EXPECT_EQ(second["config"]["fvmd_accel"], "second-difference");
}

TEST_F(ScoreCliTest, ClipFrameClampsBothSidesAndIsRecorded) {
  ASSERT_EQ(RunTool(Args()).code, 0);
  const ft::Json plain = ft::ReadJsonFile(dir_ / "out.json");
  EXPECT_TRUE(plain["config"]["clip"].is_null());
  // a frame far larger than the tracks' range clamps nothing: the same numbers
  ASSERT_EQ(RunTool(Args("--clip-frame 100000,100000")).code, 0);
  ft::Json wide = ft::ReadJsonFile(dir_ / "out.json");
  EXPECT_EQ(wide["config"]["clip"]["frame"], ft::Json::array({100000, 100000}));
  EXPECT_EQ(wide["config"]["clip"]["margin"], 1.0);
  // a frame of 4 x 4 px with no margin clamps every point into it: far less spread
  ASSERT_EQ(RunTool(Args("--clip-frame 4,4 --clip-margin 0")).code, 0);
  const ft::Json tight = ft::ReadJsonFile(dir_ / "out.json");
  EXPECT_LT(tight["kappa"].get<double>(), plain["kappa"].get<double>());
  EXPECT_LE(tight["kappa"].get<double>(), 4.0 * 4.0 * 2);
  ft::Json p = plain;
  p.erase("config");
  wide.erase("config");
  EXPECT_EQ(p, wide);
}

TEST_F(ScoreCliTest, FailedRunLeavesAnExistingReportUntouched) {
  ft::WriteFileAtomic(dir_ / "out.json", std::string("{\"old\": true}\n"));
  WriteTracks(dir_ / "pred.npy", 2, 4, 18);  // T differs from gt
  const Result r = RunTool(Args());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(ft::ReadFile(dir_ / "out.json"), "{\"old\": true}\n");
}

// Without a subcommand run-benchmark is the runner (tests/tools/run_benchmark_e2e_test.cc); its
// flags need --data, and with no arguments at all it runs the embedded default (not run here:
// it takes about a minute).
TEST(ScoreCliUsageTest, WithoutTheSubcommandItIsTheRunner) {
  const Result r = RunTool("--samples 4");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("run-benchmark: --samples needs --data"));
  const Result help = RunTool("score --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_THAT(help.output, HasSubstr("--fvmd-accel"));
}

// ---- bad inputs: each a one-line error naming the file, exit code 2, no report

struct BadInput {
  const char* id;
  void (*make)(const fs::path& dir);  // overwrites some of the valid inputs
  const char* extra_args;             // appended; "{dir}" is replaced by the folder
  const char* file;                   // the file the message must name ("" for a flag)
  const char* message;
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.id; }

class ScoreBadInputTest : public ScoreCliTest, public ::testing::WithParamInterface<BadInput> {};

TEST_P(ScoreBadInputTest, FailsWithExitCodeTwoAndAClearMessage) {
  const BadInput& c = GetParam();
  c.make(dir_);
  std::string extra = c.extra_args;
  for (std::size_t at; (at = extra.find("{dir}")) != std::string::npos;) {
    extra.replace(at, 5, dir_.string());
  }
  const Result r = RunTool(Args(extra));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("run-benchmark: ", 0), 0u) << r.output;
  EXPECT_THAT(r.output, HasSubstr(c.message));
  if (*c.file != '\0') {
    EXPECT_THAT(r.output, HasSubstr((dir_ / c.file).string()));
  }
  EXPECT_THAT(r.output, EndsWith("\n"));
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line expected: " << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.json"));
}

void Nothing(const fs::path&) {}

void MoreScenes(const fs::path& d) { WriteTracks(d / "pred.npy", 3, 4, 17); }
void OtherGrid(const fs::path& d) { WriteTracks(d / "pred.npy", 2, 4, 17, 8, 6); }
void OtherFrames(const fs::path& d) { WriteTracks(d / "pred.npy", 2, 4, 18); }
void ShortClips(const fs::path& d) {
  WriteTracks(d / "gt.npy", 2, 3, 15);
  WriteTracks(d / "pred.npy", 2, 4, 15);
}
void OneClip(const fs::path& d) {
  WriteTracks(d / "gt.npy", 2, 1, 16);
  WriteTracks(d / "pred.npy", 2, 4, 16);
}
void TinyGrid(const fs::path& d) { WriteTracks(d / "gt.npy", 2, 3, 17, 3, 8); }
void NanInPred(const fs::path& d) {
  std::vector<float> v = TrackData(2, 4, 17, 8, 8, 2);
  // index [1, 2, 3, 4, 5, 0] of [2, 4, 17, 8, 8, 2]
  v[((((1 * 4 + 2) * 17 + 3) * 8 + 4) * 8 + 5) * 2 + 0] = std::numeric_limits<float>::quiet_NaN();
  ft::WriteNpy(d / "pred.npy", {2, 4, 17, 8, 8, 2}, v);
}
void InfInGt(const fs::path& d) {
  std::vector<float> v = TrackData(2, 3, 17, 8, 8, 1);
  v.back() = -std::numeric_limits<float>::infinity();
  ft::WriteNpy(d / "gt.npy", {2, 3, 17, 8, 8, 2}, v);
}
void Float64Gt(const fs::path& d) {
  const std::vector<float> f = TrackData(2, 3, 17, 8, 8, 1);
  const std::vector<double> v(f.begin(), f.end());
  ft::WriteNpy(d / "gt.npy", ft::DType::kFloat64, {2, 3, 17, 8, 8, 2}, v.data());
}
void FlatGrid(const fs::path& d) {
  ft::WriteNpy(d / "gt.npy", {2, 3, 17, 64, 2}, TrackData(2, 3, 17, 8, 8, 1));
}
void ThreeCoordinates(const fs::path& d) {
  std::vector<float> v = TrackData(2, 3, 17, 8, 8, 1);
  v.resize(v.size() / 2 * 3);
  ft::WriteNpy(d / "gt.npy", {2, 3, 17, 8, 8, 3}, v);
}
void TruncatedPred(const fs::path& d) {
  const std::string bytes = ft::ReadFile(d / "pred.npy");
  ft::WriteFileAtomic(d / "pred.npy", bytes.substr(0, bytes.size() - 100));
}
void NotNpy(const fs::path& d) {
  ft::WriteFileAtomic(d / "gt.npy", std::string("this is not a numpy file at all\n"));
}
void BrokenHeader(const fs::path& d) {
  std::string bytes = ft::ReadFile(d / "gt.npy");
  bytes.replace(bytes.find("'shape'"), 7, "'shapf'");
  ft::WriteFileAtomic(d / "gt.npy", bytes);
}
void ObjectsWrongShape(const fs::path& d) {
  const std::vector<std::uint8_t> ids(2 * 8 * 7, 1);
  ft::WriteNpy(d / "obj.npy", {2, 8, 7}, ids);
}
void ObjectsFloat(const fs::path& d) {
  const std::vector<float> ids(2 * 8 * 8, 1.0f);
  ft::WriteNpy(d / "obj.npy", {2, 8, 8}, ids);
}
void ObjectsNegative(const fs::path& d) {
  WriteObjects<std::int32_t>(d / "obj.npy", ft::DType::kInt32, -3);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ScoreBadInputTest,
    ::testing::Values(
        BadInput{"scene_count", MoreScenes, "", "pred.npy",
                 "expected the same S, T, Gy, Gx (K may differ)"},
        BadInput{"grid", OtherGrid, "", "gt.npy", "shape [2, 4, 17, 8, 6, 2] does not match"},
        BadInput{"frames", OtherFrames, "", "pred.npy", "does not match"},
        BadInput{"short_clips", ShortClips, "", "gt.npy", "T = 15 frames, expected T >= 16"},
        BadInput{"one_clip", OneClip, "", "gt.npy", "give one FVMD clip per scene"},
        BadInput{"tiny_grid", TinyGrid, "", "gt.npy", "expected Gy, Gx >= 4"},
        BadInput{"nan", NanInPred, "", "pred.npy", "non-finite value nan at [1, 2, 3, 4, 5, 0]"},
        BadInput{"inf", InfInGt, "", "gt.npy", "non-finite value -inf at [1, 2, 16, 7, 7, 1]"},
        BadInput{"float64", Float64Gt, "", "gt.npy",
                 "expected a float32 array [S, K, T, Gy, Gx, 2], got float64 [2, 3, 17, 8, 8, 2]"},
        BadInput{"rank", FlatGrid, "", "gt.npy", "got float32 [2, 3, 17, 64, 2]"},
        BadInput{"coordinates", ThreeCoordinates, "", "gt.npy", "got float32 [2, 3, 17, 8, 8, 3]"},
        BadInput{"truncated", TruncatedPred, "", "pred.npy", "(truncated or padded file)"},
        BadInput{"not_npy", NotNpy, "", "gt.npy", "not a .npy file (bad magic)"},
        BadInput{"broken_header", BrokenHeader, "", "gt.npy", "unexpected header key 'shapf'"},
        BadInput{"objects_shape", ObjectsWrongShape, "--objects {dir}/obj.npy", "obj.npy",
                 "expected an integer array (uint8, int32 or int64) of shape [2, 8, 8]"},
        BadInput{"objects_float", ObjectsFloat, "--objects {dir}/obj.npy", "obj.npy",
                 "got float32 [2, 8, 8]"},
        BadInput{"objects_negative", ObjectsNegative, "--objects {dir}/obj.npy", "obj.npy",
                 "object id -3 at [0, 0, 0] is out of range"},
        BadInput{"objects_missing", Nothing, "--objects {dir}/none.npy", "none.npy", "cannot open"},
        BadInput{"accel", Nothing, "--fvmd-accel paper", "",
                 "--fvmd-accel: unknown variant 'paper', expected one of: reference, "
                 "second-difference"},
        BadInput{"threads", Nothing, "--threads -1", "", "--threads: expected 0"},
        BadInput{"clip_frame", Nothing, "--clip-frame 256", "",
                 "--clip-frame: expected the frame size W,H in pixels (e.g. 256,256), got '256'"},
        BadInput{"clip_frame_zero", Nothing, "--clip-frame 0,256", "", "--clip-frame: expected"},
        BadInput{"clip_margin", Nothing, "--clip-frame 256,256 --clip-margin -1", "",
                 "--clip-margin: expected a margin >= 0"},
        BadInput{"clip_margin_alone", Nothing, "--clip-margin 1", "",
                 "--clip-margin needs --clip-frame W,H"},
        BadInput{"unknown_flag", Nothing, "--gpu", "", "--gpu"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.id); });

}  // namespace
