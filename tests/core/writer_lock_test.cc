// One writer per output part: a second writer of the same part, of the whole folder or of a
// shard of another count is refused naming the holder; shards of one count go side by side; a
// killed holder's lock goes with it; released locks leave no file and no empty folder behind.
#include "core/writer_lock.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string ThisHolder() {
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  return "pid " + std::to_string(::getpid()) + " on host " + host;
}

TEST(WriterLockTest, ASecondWriterOfTheWholeFolderIsRefusedNamingTheHolder) {
  ft::test_support::TempDir tmp("writer_lock_whole");
  const fs::path dir = tmp.path() / "out";
  const ft::WriterLock first(dir);
  EXPECT_TRUE(fs::is_regular_file(ft::WholeFolderLockPath(dir)));
  EXPECT_THAT(ft::ReadFile(ft::WholeFolderLockPath(dir)),
              AllOf(HasSubstr(ThisHolder()), HasSubstr("the whole folder, since ")));
  EXPECT_THAT([&] { ft::WriterLock second(dir); },
              ThrowsMessage<ft::IoError>(
                  AllOf(HasSubstr("'" + dir.string() + "' is being written by another process"),
                        HasSubstr(ThisHolder()), HasSubstr("refusing to write the whole folder"))));
  EXPECT_THAT(
      [&] {
        ft::WriterLock shard(dir, {1, 2});
      },
      ThrowsMessage<ft::IoError>(
          AllOf(HasSubstr(ThisHolder()), HasSubstr("refusing to write shard 1/2"))));
}

TEST(WriterLockTest, AReleasedLockLeavesNoFileAndNoEmptyFolderItMade) {
  ft::test_support::TempDir tmp("writer_lock_release");
  const fs::path made = tmp.path() / "made";
  { const ft::WriterLock lock(made); }
  EXPECT_FALSE(fs::exists(made));  // made by the lock, nothing written: removed again
  const fs::path used = tmp.path() / "used";
  {
    const ft::WriterLock lock(used);
    ft::WriteFileAtomic(used / "result.txt", "done");
  }
  EXPECT_TRUE(fs::is_regular_file(used / "result.txt"));
  EXPECT_FALSE(fs::exists(ft::WholeFolderLockPath(used)));
  const ft::WriterLock again(used);  // the next writer takes it
}

TEST(WriterLockTest, ShardsOfOneCountGoSideBySideAndExcludeTheirOwnPart) {
  ft::test_support::TempDir tmp("writer_lock_shards");
  const fs::path dir = tmp.path();
  auto zero = std::make_unique<ft::WriterLock>(dir, ft::Shard{0, 2});
  auto one = std::make_unique<ft::WriterLock>(dir, ft::Shard{1, 2});
  EXPECT_THAT(ft::ReadFile(ft::ShardLockPath(dir, {1, 2})),
              AllOf(HasSubstr(ThisHolder()), HasSubstr("shard 1/2")));
  EXPECT_THAT(
      [&] {
        ft::WriterLock again(dir, {0, 2});
      },
      ThrowsMessage<ft::IoError>(
          AllOf(HasSubstr("shard 0/2, since"), HasSubstr("refusing to write shard 0/2"))));
  // the whole folder while shards are written: both holders named
  EXPECT_THAT(
      [&] { ft::WriterLock whole(dir); },
      ThrowsMessage<ft::IoError>(AllOf(HasSubstr("shard 0/2, since"), HasSubstr("shard 1/2, since"),
                                       HasSubstr("refusing to write the whole folder"))));
  // a shard of another count overlaps them
  EXPECT_THAT(
      [&] {
        ft::WriterLock other(dir, {1, 3});
      },
      ThrowsMessage<ft::IoError>(
          AllOf(HasSubstr("shard 0/2, since"), HasSubstr("refusing to write shard 1/3"))));
  one.reset();
  EXPECT_FALSE(fs::exists(ft::ShardLockPath(dir, {1, 2})));
  EXPECT_TRUE(fs::exists(ft::WholeFolderLockPath(dir)));  // still shared by shard 0/2
  zero.reset();
  EXPECT_FALSE(fs::exists(ft::WholeFolderLockPath(dir)));  // the last shard writer removes it
  const ft::WriterLock whole(dir);
}

TEST(WriterLockTest, AKilledHoldersLockGoesWithIt) {
  ft::test_support::TempDir tmp("writer_lock_killed");
  const fs::path dir = tmp.path();
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      const ft::WriterLock lock(dir);
      const char byte = 1;
      if (::write(ready[1], &byte, 1) != 1) ::_exit(3);
      for (;;) ::pause();
    } catch (...) {
      ::_exit(4);
    }
  }
  // the parent keeps no write end, so a child that ends before holding the lock gives EOF;
  // the child is killed and reaped whatever happens next
  ::close(ready[1]);
  char byte = 0;
  if (::read(ready[0], &byte, 1) != 1) {
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    ::close(ready[0]);
    FAIL() << "the child did not take the lock";
  }
  EXPECT_THAT([&] { ft::WriterLock second(dir); },
              ThrowsMessage<ft::IoError>(HasSubstr("pid " + std::to_string(child) + " on host")));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_TRUE(fs::exists(ft::WholeFolderLockPath(dir)));  // left by the killed holder
  { const ft::WriterLock taken_over(dir); }
  EXPECT_FALSE(fs::exists(ft::WholeFolderLockPath(dir)));
  ::close(ready[0]);
}

TEST(WriterLockTest, TheWholeFolderWriterRemovesShardLocksKilledWritersLeft) {
  ft::test_support::TempDir tmp("writer_lock_stale");
  const fs::path dir = tmp.path();
  ft::WriteFileAtomic(ft::ShardLockPath(dir, {3, 4}), "generate-dataset, pid 1 on host gone\n");
  ft::WriteFileAtomic(ft::WholeFolderLockPath(dir), "generate-dataset, pid 2 on host gone\n");
  { const ft::WriterLock lock(dir); }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WriterLockTest, LockFileNames) {
  EXPECT_EQ(ft::ShardLockPath("d", {2, 16}), fs::path("d/.lock.shard-2-of-16"));
  EXPECT_EQ(ft::WholeFolderLockPath("d"), fs::path("d/.lock"));
  EXPECT_TRUE(ft::IsShardLockName(".lock.shard-2-of-16"));
  EXPECT_FALSE(ft::IsShardLockName(".lock"));
  EXPECT_FALSE(ft::IsShardLockName(".lock.shard-2-of-16.tmp"));
}

TEST(WriterLockTest, OffInTheEnvironmentTakesNoLock) {
  ft::test_support::TempDir tmp("writer_lock_off");
  ::setenv("FT_WRITER_LOCK", "off", 1);
  {
    const ft::WriterLock first(tmp.path());
    const ft::WriterLock second(tmp.path());
    EXPECT_FALSE(fs::exists(ft::WholeFolderLockPath(tmp.path())));
  }
  ::unsetenv("FT_WRITER_LOCK");
}

}  // namespace
