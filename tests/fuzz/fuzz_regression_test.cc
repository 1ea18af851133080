// Runs every seed input (tests/fuzz/corpus/<harness>/) and every input a fuzzer once crashed or
// stalled on (tests/fuzz/regressions/<harness>/) through the harness entry functions, built
// without libFuzzer: each must come back (refused or read) within a second.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <vector>

#include "tests/fuzz/fuzz_target.h"

namespace ft::fuzz {
namespace {
namespace fs = std::filesystem;

const char* const kHarnesses[] = {"npy",      "png",  "config_json",     "scene_json",
                                  "manifest", "mesh", "external_folder", "score_arrays"};

std::vector<fs::path> FilesUnder(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

void RunAll(FuzzFunction function, const std::vector<fs::path>& files) {
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto start = std::chrono::steady_clock::now();
    function(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 1.0);
  }
}

class FuzzRegression : public ::testing::TestWithParam<const char*> {};

TEST_P(FuzzRegression, CorpusAndRegressionInputsAreReadOrRefused) {
  const std::string name = GetParam();
  ASSERT_EQ(FuzzTargets().count(name), 1u) << "harness " << name << " is not linked in";
  const fs::path root = fs::path(FT_SOURCE_DIR) / "tests" / "fuzz";
  const std::vector<fs::path> corpus = FilesUnder(root / "corpus" / name);
  EXPECT_GE(corpus.size(), 3u) << "the seed corpus of " << name << " is (nearly) empty";
  RunAll(FuzzTargets()[name], corpus);
  RunAll(FuzzTargets()[name], FilesUnder(root / "regressions" / name));
}

INSTANTIATE_TEST_SUITE_P(Harnesses, FuzzRegression, ::testing::ValuesIn(kHarnesses),
                         [](const auto& info) { return std::string(info.param); });

TEST(FuzzRegression, EveryLinkedHarnessIsListed) {
  for (const auto& [name, function] : FuzzTargets()) {
    EXPECT_NE(std::find(std::begin(kHarnesses), std::end(kHarnesses), name), std::end(kHarnesses))
        << name;
  }
}

}  // namespace
}  // namespace ft::fuzz
