#include "core/regular_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"
#include "tests/support/temp_tree.h"

namespace ft {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(RegularFileTest, ReadsARegularFile) {
  test_support::TempDir dir("regular_file");
  WriteFileAtomic(dir.path() / "a.bin", std::string(200000, 'z'));
  EXPECT_EQ(ReadFile(dir.path() / "a.bin"), std::string(200000, 'z'));
  EXPECT_EQ(RegularFile(dir.path() / "a.bin").size(), 200000u);
  EXPECT_EQ(Sha256File(dir.path() / "a.bin"), Sha256Hex(std::string(200000, 'z')));
  WriteFileAtomic(dir.path() / "empty", "");
  EXPECT_EQ(ReadFile(dir.path() / "empty"), "");
}

// A FIFO nobody writes to would block a plain read forever: it is refused at once.
TEST(RegularFileTest, AFifoADeviceAndAFolderAreRefusedWithoutBlocking) {
  test_support::TempDir dir("regular_file_fifo");
  const fs::path fifo = dir.path() / "tracks.npy";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT([&] { ReadFile(fifo); },
              ThrowsMessage<InputError>(HasSubstr("'" + fifo.string() + "' is a FIFO")));
  EXPECT_THAT([&] { Sha256File(fifo); }, ThrowsMessage<InputError>(HasSubstr("is a FIFO")));
  EXPECT_THAT([&] { ReadFile("/dev/null"); },
              ThrowsMessage<InputError>(HasSubstr("is a character device")));
  EXPECT_THAT([&] { ReadFile(dir.path()); }, ThrowsMessage<InputError>(HasSubstr("is a folder")));
}

TEST(RegularFileTest, AMissingFileGivesTheSystemsReason) {
  EXPECT_THAT([&] { ReadFile("/nonexistent/x.npy"); },
              ThrowsMessage<IoError>(HasSubstr("'/nonexistent/x.npy': No such file or directory")));
}

}  // namespace
}  // namespace ft
