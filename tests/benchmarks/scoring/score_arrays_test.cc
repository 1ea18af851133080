#include "benchmarks/scoring/score_arrays.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "tests/metrics/test_tracks.h"
#include "tests/support/temp_tree.h"

namespace ft::benchmarks {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

NpyArray TrackArray(std::vector<std::int64_t> shape, DType dtype = DType::kFloat32) {
  NpyArray a;
  a.dtype = dtype;
  a.shape = std::move(shape);
  a.bytes.assign(static_cast<std::size_t>(a.NumElements()) * DTypeSize(dtype), 0);
  return a;
}

// ---- ValidateTrackArray: one row per way a track array can be wrong

struct BadArray {
  const char* id;
  std::vector<std::int64_t> shape;
  DType dtype;
  float poison;  // written at element 5 when not 0
  const char* message;
};

void PrintTo(const BadArray& c, std::ostream* os) { *os << c.id; }

class ValidateTrackArrayTest : public ::testing::TestWithParam<BadArray> {};

TEST_P(ValidateTrackArrayTest, ThrowsInputErrorNamingFileAndFlag) {
  const BadArray& c = GetParam();
  NpyArray a = TrackArray(c.shape, c.dtype);
  if (c.poison != 0.0f) a.MutableData<float>()[5] = c.poison;
  EXPECT_THAT(
      [&] { ValidateTrackArray(a, "dir/x.npy", "--pred"); },
      ThrowsMessage<InputError>(AllOf(HasSubstr("'dir/x.npy' (--pred): "), HasSubstr(c.message))));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ValidateTrackArrayTest,
    ::testing::Values(
        BadArray{"float64", {1, 2, 16, 4, 4, 2}, DType::kFloat64, 0.0f, "got float64"},
        BadArray{"int32", {1, 2, 16, 4, 4, 2}, DType::kInt32, 0.0f, "got int32"},
        BadArray{"rank5",
                 {1, 2, 16, 16, 2},
                 DType::kFloat32,
                 0.0f,
                 "expected a float32 array [S, K, T, Gy, Gx, 2]"},
        BadArray{"coords", {1, 2, 16, 4, 4, 1}, DType::kFloat32, 0.0f, "[1, 2, 16, 4, 4, 1]"},
        BadArray{"no_scenes",
                 {0, 2, 16, 4, 4, 2},
                 DType::kFloat32,
                 0.0f,
                 "at least one scene and one sample"},
        BadArray{"short", {1, 2, 12, 4, 4, 2}, DType::kFloat32, 0.0f, "T = 12 frames"},
        BadArray{"narrow", {1, 2, 16, 4, 2, 2}, DType::kFloat32, 0.0f, "a 4 x 2 grid"},
        BadArray{"one_clip", {1, 1, 16, 4, 4, 2}, DType::kFloat32, 0.0f, "one FVMD clip"},
        BadArray{"nan",
                 {1, 2, 16, 4, 4, 2},
                 DType::kFloat32,
                 std::numeric_limits<float>::quiet_NaN(),
                 "non-finite value nan at [0, 0, 0, 0, 2, 1]"},
        BadArray{"inf",
                 {1, 2, 16, 4, 4, 2},
                 DType::kFloat32,
                 std::numeric_limits<float>::infinity(),
                 "non-finite value inf"}),
    [](const ::testing::TestParamInfo<BadArray>& info) { return std::string(info.param.id); });

TEST(ValidateTrackArrayTest, AcceptsTheSmallestValidSplit) {
  EXPECT_NO_THROW(ValidateTrackArray(TrackArray({1, 2, 16, 4, 4, 2}), "x.npy", "--gt"));
  EXPECT_NO_THROW(ValidateTrackArray(TrackArray({1, 1, 17, 4, 4, 2}), "x.npy", "--gt"));
}

// ---- loading, scoring and the report, on files

class ScoreArraysTest : public ::testing::Test {
 protected:
  void SetUp() override {
    gt_ = metrics::testing::RandomWalkTracks(2 * 3, 17, 8, 8, 1);
    pred_ = metrics::testing::RandomWalkTracks(2 * 5, 17, 8, 8, 2, 1.5);
    WriteNpy(dir_ / "gt.npy", {2, 3, 17, 8, 8, 2}, gt_.Data());
    WriteNpy(dir_ / "pred.npy", {2, 5, 17, 8, 8, 2}, pred_.Data());
    std::vector<std::int64_t> ids(2 * 64);
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = (i % 8) / 3;  // ids 0, 1, 2
    WriteNpy(dir_ / "obj.npy", DType::kInt64, {2, 8, 8}, ids.data());
    config_.gt = dir_ / "gt.npy";
    config_.pred = dir_ / "pred.npy";
    config_.json = dir_ / "out.json";
  }

  const test_support::TempDir tmp_{"score_arrays"};
  const fs::path dir_ = tmp_.path();
  metrics::testing::Tracks gt_{1, 1, 1, 1}, pred_{1, 1, 1, 1};
  ScoreConfig config_;
};

TEST_F(ScoreArraysTest, ScoresLikeTheLibraryOnTheSameArrays) {
  config_.objects = dir_ / "obj.npy";
  const metrics::MetricSuiteResult r = ScoreArrays(config_);
  std::vector<metrics::SceneTracks> scenes;
  std::vector<std::int32_t> ids(2 * 64);
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::int32_t>((i % 8) / 3);
  for (int s = 0; s < 2; ++s) {
    metrics::TrackSetView p = pred_.View(), g = gt_.View();
    p.num_samples = 5;
    p.data += s * p.NumFloats();
    g.num_samples = 3;
    g.data += s * g.NumFloats();
    scenes.push_back({p, g, ids.data() + s * 64});
  }
  const metrics::MetricSuiteResult direct = metrics::ComputeMetricSuite(scenes);
  EXPECT_EQ(r.fvmd, direct.fvmd);
  EXPECT_EQ(r.fvmd_s, direct.fvmd_s);
  EXPECT_EQ(r.best_of_k, direct.best_of_k);
  EXPECT_EQ(r.mse_meant, direct.mse_meant);
  EXPECT_EQ(r.lrtl, direct.lrtl);
  EXPECT_EQ(r.kappa_gt, direct.kappa_gt);
  EXPECT_EQ(r.lrtl_count, 2 * 5 * 2);
}

TEST_F(ScoreArraysTest, ReportHoldsTheMetricKeysThenTheConfig) {
  config_.fvmd_accel = "second-difference";
  const metrics::MetricSuiteResult r = RunScore(config_);
  const OrderedJson report = OrderedJson::parse(ReadFile(config_.json));
  std::vector<std::string> keys;
  for (const auto& item : report.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"fvmd", "fvmd_s", "best_of_k", "mse_min", "mse_mean",
                                            "mse_meant", "kappa", "kappa_gt", "energy_distance",
                                            "config"}));
  EXPECT_EQ(report["fvmd"].get<double>(), r.fvmd);  // full precision round trip
  EXPECT_EQ(report["mse_min"].get<double>(), r.mse_min);
  EXPECT_EQ(report["config"]["fvmd_accel"], "second-difference");
  EXPECT_EQ(report["config"]["grid"], OrderedJson::array({8, 8}));
  EXPECT_TRUE(report["config"]["objects"].is_null());
}

TEST_F(ScoreArraysTest, LrtlWithoutScoredObjectsIsNull) {
  const std::vector<std::uint8_t> ids(2 * 64, 0);  // all floor
  WriteNpy(dir_ / "floor.npy", {2, 8, 8}, ids);
  config_.objects = dir_ / "floor.npy";
  RunScore(config_);
  const Json report = ReadJsonFile(config_.json);
  ASSERT_TRUE(report.contains("lrtl"));
  EXPECT_TRUE(report["lrtl"].is_null());
  EXPECT_EQ(report["config"]["lrtl_count"], 0);
}

TEST_F(ScoreArraysTest, MismatchedShapesNameBothFiles) {
  WriteNpy(dir_ / "pred.npy", {2, 5, 17, 8, 4, 2},
           std::vector<float>(2 * 5 * 17 * 8 * 4 * 2, 1.0f));
  EXPECT_THAT(
      [&] { LoadScoreInputs(config_); },
      ThrowsMessage<InputError>(AllOf(HasSubstr("pred.npy' (--pred): shape [2, 5, 17, 8, 4, 2]"),
                                      HasSubstr("gt.npy' (--gt) shape [2, 3, 17, 8, 8, 2]"))));
}

TEST_F(ScoreArraysTest, MissingFilesAreIoErrors) {
  config_.gt = dir_ / "absent.npy";
  EXPECT_THAT([&] { LoadScoreInputs(config_); }, ThrowsMessage<IoError>(HasSubstr("absent.npy")));
}

}  // namespace
}  // namespace ft::benchmarks
