// A learned method whose checkpoint was trained on other data than the split it is scored on
// is marked in every leaderboard file and said so on stderr: a copy of the shipped regression
// checkpoint whose record names data of another generator version, against the shipped one,
// whose record names the data of this generator version, which is not marked.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/json_io.h"
#include "core/version.h"
#include "tests/benchmarks/benchmark_test_data.h"

namespace {

namespace fs = std::filesystem;
using ::ft::benchmarks::testing::FreshTempDir;
using ::ft::benchmarks::testing::RunTool;
using ::ft::benchmarks::testing::ToolResult;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(RunBenchmarkProvenance, RowsOfACheckpointTrainedOnOtherDataAreMarked) {
  const fs::path shipped = fs::path(FT_SOURCE_DIR) / "model/checkpoints/regression";
  const fs::path dir = FreshTempDir("ft_bench_provenance");
  ASSERT_EQ(RunTool("generate-dataset", "--out '" + (dir / "data").string() +
                                            "' --split eval-id --scenes 1 --futures 2 --seed 3")
                .code,
            0);
  // "current": the shipped checkpoint as it is; "stale": its record names another version's data
  fs::create_directories(dir / "stale");
  fs::create_directories(dir / "current");
  fs::copy(shipped, dir / "stale/regression");
  fs::copy(shipped, dir / "current/regression");
  ft::OrderedJson config = ft::OrderedJson::parse(ft::ReadFile(shipped / "config.json"));
  ASSERT_EQ(config["training"]["data"]["generator"]["version"], ft::kVersion)
      << "the shipped checkpoint was trained on another generator version's data";
  config["training"]["data"]["generator"]["version"] = "0.2.0";
  ft::WriteFileAtomic(dir / "stale/regression/config.json", config.dump(2) + "\n");

  const auto run = [&](const std::string& checkpoints) {
    return RunTool("run-benchmark", "--data '" + (dir / "data").string() +
                                        "' --methods static,regression --samples 2 --threads 2 "
                                        "--trackers none --checkpoints '" +
                                        (dir / checkpoints).string() + "' --out '" +
                                        (dir / ("lb-" + checkpoints)).string() + "'");
  };
  const ToolResult stale = run("stale");
  ASSERT_EQ(stale.code, 0) << stale.output;
  const std::string note = "generator 0.2.0, evaluated on " + std::string(ft::kVersion);
  EXPECT_THAT(stale.output, HasSubstr("run-benchmark: warning: regression on eval-id: trained on "
                                      "other data (" +
                                      note + ")"));
  const fs::path lb = dir / "lb-stale";
  EXPECT_THAT(ft::ReadFile(lb / "leaderboard.md"), HasSubstr("| regression ‡ |"));
  EXPECT_THAT(ft::ReadFile(lb / "leaderboard.md"),
              HasSubstr("‡ regression: trained on other data"));
  EXPECT_THAT(ft::ReadFile(lb / "leaderboard.csv"), HasSubstr("," + note + "\n"));
  EXPECT_THAT(ft::ReadFile(lb / "leaderboard.html"), HasSubstr("badge stale"));
  const ft::Json board = ft::ReadJsonFile(lb / "leaderboard.json");
  for (const ft::Json& m : board["splits"][0]["methods"]) {
    if (m["method"] == "regression") {
      EXPECT_EQ(m["data_differences"], ft::Json::array({note}));
      EXPECT_EQ(m["trained_on"]["version"], "0.2.0");
      EXPECT_TRUE(m["trained_on"]["recorded"].get<bool>());
    } else {
      EXPECT_TRUE(m["trained_on"].is_null());
      EXPECT_TRUE(m["data_differences"].empty());
    }
  }

  const ToolResult current = run("current");
  ASSERT_EQ(current.code, 0) << current.output;
  EXPECT_THAT(current.output, Not(HasSubstr("warning")));
  EXPECT_THAT(ft::ReadFile(dir / "lb-current/leaderboard.md"), Not(HasSubstr("‡ regression")));
  fs::remove_all(dir);
}

}  // namespace
