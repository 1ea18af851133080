// generate-dataset as a user runs it: exit codes (core/tool_main.h), one-line errors, files on
// disk.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "core/malloc_policy.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using Result = ft::testing::ToolResult;

Result RunTool(const std::string& args) {
  return ft::testing::RunBuiltTool("generate-dataset", args);
}

class CliTest : public ::testing::Test {
 protected:
  const ft::test_support::TempDir tmp_{"cli"};
  const fs::path dir_ = tmp_.path();
};

TEST_F(CliTest, GeneratesAndReportsWhereTheDataIs) {
  const Result r = RunTool("--out " + (dir_ / "d").string() + " --split train --scenes 2 --seed 4");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("wrote 2 scene(s)"));
  EXPECT_TRUE(fs::exists(dir_ / "d" / "train" / "00001" / "poses.npy"));
  EXPECT_TRUE(fs::exists(dir_ / "d" / "dataset.json"));
}

TEST_F(CliTest, HelpListsTheExitCodes) {
  const Result r = RunTool("--help");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("Exit codes: 0 success; 2 bad input"));
}

// A folder of the user's that cannot be written, and a dataset that fails verification, are
// bad input (2), not internal errors.
TEST_F(CliTest, UnwritableOutputAndFailedVerifyExitTwo) {
  ft::WriteFileAtomic(dir_ / "file", "x");
  Result r = RunTool("--out " + (dir_ / "file" / "d").string() + " --split train --scenes 1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("cannot create output directory"));
  EXPECT_THAT(r.output, HasSubstr((dir_ / "file" / "d").string()));

  ASSERT_EQ(RunTool("--out " + (dir_ / "d").string() + " --split train --scenes 1").code, 0);
  ft::WriteFileAtomic(dir_ / "d" / "train" / "00000" / "poses.npy", "not an array");
  r = RunTool("verify " + (dir_ / "d").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("poses.npy: sha256 differs from the manifest"));
}

// view: a page for a split, exit 0; a damaged dataset (as verify finds it), a split the dataset
// lacks and an --out inside the data are refused with exit 2 on one line naming the file, the
// split or the flag, and no viewer folder is left behind.
TEST_F(CliTest, ViewWritesAPageAndRefusesADamagedDataset) {
  const fs::path data = dir_ / "d";
  ASSERT_EQ(
      RunTool("--out " + data.string() + " --split train --scenes 2 --resolution 32 --grid 4").code,
      0);
  Result r = RunTool("view " + data.string() + " --split train");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("wrote the viewer of 2 scene(s), 2 future(s)"));
  EXPECT_TRUE(fs::is_regular_file(data / "train.view" / "index.html"));
  EXPECT_TRUE(fs::is_regular_file(data / "train.view" / "data" / "scenes" / "00001.js"));
  r = RunTool("verify " + data.string());  // the viewer is no part of the data
  EXPECT_EQ(r.code, 0) << r.output;

  for (const auto& [args, message] :
       {std::pair<std::string, std::string>{"view " + data.string() + " --split eval-id",
                                            "no split 'eval-id' (the dataset has: train)"},
        {"view " + data.string() + " --split train --out " + (data / "train" / "v").string(),
         "lies in the folder of split 'train'"},
        {"view " + data.string() + " --split train --out " + data.string(),
         "is the dataset root"}}) {
    r = RunTool(args);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(message)) << args;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_FALSE(fs::exists(data / "train" / "v"));

  ft::WriteFileAtomic(data / "train" / "00001" / "visible.npy", "not an array");
  r = RunTool("view " + data.string() + " --split train --out " + (dir_ / "v").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr((data / "train" / "00001" / "visible.npy").string() +
                                  ": sha256 differs from the manifest"));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "v"));
}

// --dry-run prints the sizes and writes nothing; a run too big for the memory it may use is
// refused before any work, naming the flags, and leaves no folder behind (with --max-memory and
// with the address-space limit ulimit -v sets).
TEST_F(CliTest, SizesAreCheckedBeforeWork) {
  const fs::path out = dir_ / "d";
  Result r = RunTool("--out " + out.string() + " --split eval-id --scenes 2 --futures 4 --dry-run");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("memory per worker: "));
  EXPECT_THAT(r.output, HasSubstr("disk: at most "));
  EXPECT_THAT(r.output, HasSubstr("the run fits: nothing written (--dry-run)"));
  EXPECT_FALSE(fs::exists(out));

  const std::string big = "--out " + out.string() +
                          " --scenes 1 --futures 64 --resolution 2048 --grid 2048 --frames none";
  r = RunTool(big + " --max-memory 6G");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("generate-dataset: --futures 64 --frames-per-future 24 --grid "
                                  "2048 --resolution 2048: one scene needs 59.2 GB"));
  EXPECT_THAT(r.output, HasSubstr("allowed by --max-memory"));
  EXPECT_FALSE(fs::exists(out));

  if (!ft::MallocIsGlibcs()) return;  // a sanitizer's shadow memory needs terabytes of addresses
  const Result limited = ft::testing::RunShell("ulimit -v 6000000 && " + std::string(FT_BIN_DIR) +
                                               "/generate-dataset " + big + " 2>&1");
  EXPECT_EQ(limited.code, 2) << limited.output;
  EXPECT_THAT(limited.output, HasSubstr("allowed by its address-space limit (ulimit -v)"));
  EXPECT_FALSE(fs::exists(out));
}

struct BadArgs {
  const char* id;
  const char* args;
  const char* message;
};

class CliBadInputTest : public CliTest, public ::testing::WithParamInterface<BadArgs> {};

TEST_P(CliBadInputTest, OneLineErrorAndNonZeroExit) {
  const fs::path out = dir_ / "d";
  fs::create_directories(dir_ / "cfg");
  ft::WriteFileAtomic(dir_ / "cfg" / "bad.json", "{\"no_such_field\": 1}");
  std::string args = std::string("--out ") + out.string() + " " + GetParam().args;
  const std::string cfg = (dir_ / "cfg" / "bad.json").string();
  const auto pos = args.find("CFG");
  if (pos != std::string::npos) args.replace(pos, 3, cfg);
  const Result r = RunTool(args);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(GetParam().message));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(out / "train" / "00000"));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInputTest,
    ::testing::Values(
        BadArgs{"unknown_engine", "--engine physx", "unknown engine 'physx'"},
        BadArgs{"unknown_preset", "--preset clevr", "unknown preset 'clevr'"},
        BadArgs{"negative_scenes", "--scenes -2", "--scenes: expected a count >= 1, got -2"},
        BadArgs{"negative_futures", "--futures -5", "--futures: expected a count >= 1"},
        BadArgs{"bad_frames", "--frames some", "--frames: expected all, first or none"},
        BadArgs{"bad_shard", "--shard 3", "--shard: expected i/N"},
        BadArgs{"unknown_config_key", "--config CFG", "no_such_field: unknown key"},
        BadArgs{"bad_max_memory", "--max-memory 8X", "--max-memory: expected a size such as"},
        BadArgs{"unknown_flag", "--scene 3", "--scene"}),
    [](const ::testing::TestParamInfo<BadArgs>& info) { return std::string(info.param.id); });

}  // namespace
