#include "core/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "tests/support/temp_tree.h"

namespace ft {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Each test gets a fresh temporary directory dir_.
class AtomicFileTest : public ::testing::Test {
 protected:
  test_support::TempDir tmp_{"atomic"};
  const fs::path dir_ = tmp_.path();
};

TEST_F(AtomicFileTest, WritesAndReplacesLeavingNoTemporaries) {
  WriteFileAtomic(dir_ / "a.txt", "first");
  WriteFileAtomic(dir_ / "a.txt", "second");
  EXPECT_EQ(ReadFile(dir_ / "a.txt"), "second");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
}

// a writer killed between its write and its rename leaves "<name>.tmp.<pid>.<n>"; the next
// writer of that file removes it, and nothing else
TEST_F(AtomicFileTest, RemoveTemporarySiblingsTakesOnlyAKilledWritersLeftovers) {
  const fs::path path = dir_ / "dataset.json";
  WriteFileAtomic(path, "{}");
  const fs::path left = dir_ / "dataset.json.tmp.4242.7";
  WriteFileAtomic(left, "{\"half\":");
  for (const char* keep : {"dataset.json.tmp.x", "dataset.json.tmp.12", "other.json.tmp.1.2",
                           "dataset.jsonx.tmp.1.2"}) {
    WriteFileAtomic(dir_ / keep, "keep");
  }
  RemoveTemporarySiblings(path);
  EXPECT_FALSE(fs::exists(left));
  EXPECT_EQ(ReadFile(path), "{}");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 5);
  RemoveTemporarySiblings(dir_ / "missing" / "x.json");  // no folder: nothing to do
}

TEST_F(AtomicFileTest, FailureNamesTheFileAndLeavesNothing) {
  EXPECT_THAT([&] { WriteFileAtomic(dir_ / "missing" / "a.txt", "x"); },
              ThrowsMessage<IoError>(HasSubstr("missing/a.txt")));
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

int FailWithNoSpace(const fs::path&) { return ENOSPC; }

TEST_F(AtomicFileTest, AFailedWriteGivesTheSystemsReasonAndKeepsTheOldFile) {
  WriteFileAtomic(dir_ / "a.txt", "old");
  SetWriteFaultHook(&FailWithNoSpace);
  EXPECT_THAT([&] { WriteFileAtomic(dir_ / "a.txt", std::string(100000, 'x')); },
              ThrowsMessage<IoError>(AllOf(HasSubstr("cannot write '" + (dir_ / "a.txt").string()),
                                           HasSubstr(std::strerror(ENOSPC)))));
  SetWriteFaultHook(nullptr);
  EXPECT_EQ(ReadFile(dir_ / "a.txt"), "old");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) entries += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(entries, 1);  // the temporary is gone
  WriteFileAtomic(dir_ / "a.txt", "new");
  EXPECT_EQ(ReadFile(dir_ / "a.txt"), "new");
}

TEST_F(AtomicFileTest, CommitDirectoryReplacesAWholeDirectory) {
  fs::create_directories(dir_ / "stage1");
  WriteFileAtomic(dir_ / "stage1" / "x", "1");
  CommitDirectory(dir_ / "stage1", dir_ / "final");
  fs::create_directories(dir_ / "stage2");
  WriteFileAtomic(dir_ / "stage2" / "y", "2");
  CommitDirectory(dir_ / "stage2", dir_ / "final");
  EXPECT_FALSE(fs::exists(dir_ / "final" / "x"));
  EXPECT_EQ(ReadFile(dir_ / "final" / "y"), "2");
  EXPECT_FALSE(fs::exists(dir_ / "stage1"));
  EXPECT_FALSE(fs::exists(dir_ / "stage2"));
}

}  // namespace
}  // namespace ft
