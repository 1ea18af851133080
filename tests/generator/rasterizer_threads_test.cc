// llvmpipe's rasteriser thread count (LP_NUM_THREADS) is fixed once per process, so the
// generator's outputs for one worker, for two (each with its own copy of OSMesa) and for one
// worker rasterising on four llvmpipe threads are compared across separate runs of the tool.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

using ft::test_support::ReadTree;
using ft::test_support::TempDir;
using ft::test_support::TreeDifferences;

std::string Generate(const TempDir& out, int threads) {
  return "--out " + out.path().string() +
         " --split eval-id --scenes 3 --futures 2 --frames all --frames-per-future 6 --seed 5"
         " --threads " +
         std::to_string(threads);
}

TEST(RasterizerThreadsTest, OutputsAreByteIdenticalForAnyRasteriserThreadCount) {
  TempDir one("rast_1"), two("rast_2"), forced("rast_forced");
  const auto r1 = ft::testing::RunBuiltTool("generate-dataset", Generate(one, 1));
  ASSERT_EQ(r1.code, 0) << r1.output;
  const auto r2 = ft::testing::RunBuiltTool("generate-dataset", Generate(two, 2));
  ASSERT_EQ(r2.code, 0) << r2.output;
  // one worker, but rasterised on four llvmpipe threads (the environment wins)
  ASSERT_EQ(setenv("LP_NUM_THREADS", "4", 1), 0);
  const auto r3 = ft::testing::RunBuiltTool("generate-dataset", Generate(forced, 1));
  unsetenv("LP_NUM_THREADS");
  ASSERT_EQ(r3.code, 0) << r3.output;
  const auto a = ReadTree(one.path()), b = ReadTree(two.path()), c = ReadTree(forced.path());
  // manifest + per scene 7 files and the RGB and mask PNGs of 2 futures x 6 frames
  EXPECT_EQ(a.size(), 1u + 3u * (7u + 2u * 6u * 2u));
  EXPECT_EQ(TreeDifferences(a, b), "") << "one worker against two";
  EXPECT_EQ(TreeDifferences(a, c), "") << "one worker against four rasteriser threads";
}

}  // namespace
