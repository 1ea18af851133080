#include "core/atomic_file.h"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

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

// Zero blocks of every alignment and length around the 4096-byte boundaries, split over two
// parts at an odd offset (as a .npy header and its payload are): the bytes read back are the
// bytes given, and the whole zero blocks became holes where the file system has them.
TEST_F(AtomicFileTest, ZeroBlocksBecomeHolesAndReadBackAsZeros) {
  const std::size_t kBlock = 4096;
  std::string header(131, 'h');
  std::string payload(40 * kBlock + 77, '\0');
  // data at the start, in the middle (one byte in a block, a block's last byte) and at the end
  for (std::size_t i = 0; i < 3 * kBlock; ++i) payload[i] = static_cast<char>(1 + i % 251);
  payload[10 * kBlock + 5] = 'x';
  payload[20 * kBlock - 1 - header.size()] = 'y';
  payload[payload.size() - 1] = 'z';
  const std::string whole = header + payload;
  WriteFileAtomic(dir_ / "sparse.bin", {header, payload});
  EXPECT_EQ(ReadFile(dir_ / "sparse.bin"), whole);
  // all zeros after the header, ending in zeros: the length is kept
  const std::string zeros(8 * kBlock, '\0');
  WriteFileAtomic(dir_ / "zeros.bin", {header, zeros});
  EXPECT_EQ(ReadFile(dir_ / "zeros.bin"), header + zeros);
  EXPECT_EQ(fs::file_size(dir_ / "zeros.bin"), header.size() + zeros.size());
  // only whole zero blocks are skipped: a file of one zero block less a byte is all data
  WriteFileAtomic(dir_ / "short.bin", std::string(kBlock - 1, '\0'));
  EXPECT_EQ(ReadFile(dir_ / "short.bin"), std::string(kBlock - 1, '\0'));

  const int fd = ::open((dir_ / "sparse.bin").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  const off_t hole = ::lseek(fd, 0, SEEK_HOLE);
  ::close(fd);
  if (hole >= 0 && static_cast<std::size_t>(hole) < whole.size()) {
    // a file system with holes: the first one starts at the first whole zero block
    EXPECT_EQ(hole, static_cast<off_t>(3 * kBlock + header.size() + (kBlock - header.size())));
    struct stat st {};
    ASSERT_EQ(::stat((dir_ / "sparse.bin").c_str(), &st), 0);
    EXPECT_LT(static_cast<std::size_t>(st.st_blocks) * 512, whole.size() / 2);
  } else {
    std::printf("note: %s has no holes; only the bytes were checked\n", dir_.c_str());
  }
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
