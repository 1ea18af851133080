// Write faults inside generate-dataset's pipeline: the N-th file write fails with ENOSPC or EIO
// (core's write-fault hook), for every N of a run. Each time the error names the file and the
// system's reason, no file under its final name is half written, and a rerun without the fault
// keeps the scenes finished before it and ends byte-identical to an uninterrupted run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "generator/generator.h"
#include "tests/support/temp_tree.h"

namespace ft::generator {
namespace {

namespace fs = std::filesystem;
using test_support::ReadTree;
using test_support::TempDir;
using test_support::TreeDifferences;
using ::testing::HasSubstr;

std::atomic<int> g_writes{0};
std::atomic<int> g_fail_at{0};  // 1-based; 0 = never
std::atomic<int> g_errno{0};

int CountingHook(const fs::path&) {
  const int n = ++g_writes;
  return n == g_fail_at.load() ? g_errno.load() : 0;
}

// Installs the hook for one scope.
class WriteFaults {
 public:
  WriteFaults(int fail_at, int err) {
    g_writes = 0;
    g_fail_at = fail_at;
    g_errno = err;
    SetWriteFaultHook(&CountingHook);
  }
  ~WriteFaults() { SetWriteFaultHook(nullptr); }
  int writes() const { return g_writes.load(); }
};

GenerateConfig Config(const fs::path& out) {
  GenerateConfig c;
  c.out = out;
  c.split = "eval-id";
  c.scenes = 3;
  c.futures = 2;
  c.seed = 23;
  c.frames = dataset::FramesKept::kFirst;
  c.threads = 2;
  return c;
}

TEST(WriteFaultsTest, EveryFailedWriteIsReportedAndARerunEndsIdentical) {
  TempDir dir("write_faults");
  const fs::path reference = dir.path() / "reference";
  int total = 0;
  {
    WriteFaults count(0, 0);
    GenerateDataset(Config(reference));
    total = count.writes();
  }
  const auto expected = ReadTree(reference);
  ASSERT_GT(total, 3 * 7);  // seven files per scene, records, the manifest
  std::printf("a run makes %d writes; each fails once, then the run is repeated\n", total);

  for (int n = 1; n <= total; ++n) {
    const int err = n % 2 == 0 ? ENOSPC : EIO;
    const fs::path out = dir.path() / ("fault_" + std::to_string(n));
    {
      WriteFaults fault(n, err);
      try {
        GenerateDataset(Config(out));
        ADD_FAILURE() << "write " << n << " of " << total << " failed silently";
      } catch (const IoError& e) {
        EXPECT_THAT(e.what(), HasSubstr(std::strerror(err))) << "write " << n;
        EXPECT_THAT(e.what(), HasSubstr(out.string())) << "write " << n;
      }
    }
    // nothing half written under a final name, no temporary left behind (and no root at all
    // when no scene was finished)
    for (const auto& [name, bytes] : fs::exists(out) ? ReadTree(out) : decltype(expected){}) {
      EXPECT_EQ(name.find(".tmp."), std::string::npos) << name << " after write " << n;
      const auto it = expected.find(name);
      if (it != expected.end()) EXPECT_TRUE(it->second == bytes) << name << " after write " << n;
    }
    const GenerateSummary rerun = GenerateDataset(Config(out));
    EXPECT_EQ(TreeDifferences(expected, ReadTree(out)), "") << "rerun after a fault at write " << n;
    if (n == total) EXPECT_EQ(rerun.scenes_kept, 3);  // only the manifest was missing
    fs::remove_all(out);
  }
}

// A run that fails before it finishes a scene leaves no folder behind: neither the split folder
// nor the root and the parent it made.
TEST(WriteFaultsTest, ARunFailingAtItsFirstWriteLeavesNoEmptyFolder) {
  TempDir dir("write_faults_first");
  const fs::path out = dir.path() / "new" / "root";
  GenerateConfig c = Config(out);
  c.threads = 1;
  {
    WriteFaults fault(1, ENOSPC);
    EXPECT_THROW(GenerateDataset(c), IoError);
  }
  EXPECT_FALSE(fs::exists(dir.path() / "new"));  // the root's parent, made for it, too
}

}  // namespace
}  // namespace ft::generator
