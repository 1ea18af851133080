#include "core/checksum.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <fstream>
#include <string>
#include <thread>

#include "core/atomic_file.h"
#include "core/error.h"
#include "tests/support/temp_tree.h"

namespace ft {
namespace {

using test_support::TempDir;

TEST(ChecksumTest, Sha256MatchesFips180Vectors) {
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  // FIPS 180-2's two-block message, fed in uneven pieces
  Sha256 h;
  const std::string m = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  h.Update(m.data(), 5);
  h.Update(m.data() + 5, m.size() - 5);
  EXPECT_EQ(h.HexDigest(), "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

void Overwrite(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(ChecksumTest, WritesRecordTheChecksumOfWhatTheyWroteOnTheRecordingThreadOnly) {
  TempDir dir("checksums");
  const auto a = dir.path() / "a.bin", b = dir.path() / "sub" / ".." / "b.bin";
  const auto c = dir.path() / "c.bin";
  std::string sparse(3 * 4096 + 7, '\0');  // zero blocks are left as holes; the sum is the bytes'
  sparse[5000] = 'x';
  FileChecksums sums;
  {
    const RecordChecksumsOfWrites recording(&sums);
    WriteFileAtomic(a, sparse);
    WriteFileAtomic(dir.path() / "b.bin", {"part one, ", "part two"});
    std::thread other([&] { WriteFileAtomic(c, std::string("other thread")); });
    other.join();
  }
  WriteFileAtomic(dir.path() / "d.bin", std::string("after the scope"));
  EXPECT_EQ(sums.recorded(), 2u);
  EXPECT_EQ(sums.Of(a), Sha256Hex(sparse));
  EXPECT_EQ(sums.Of(a), Sha256File(a));
  EXPECT_EQ(sums.Of(b), Sha256Hex("part one, part two"));  // the same path, lexically
  // the recorded sums are what was written: a later change on disk is not read
  Overwrite(a, "changed");
  EXPECT_EQ(sums.Of(a), Sha256Hex(sparse));
  // what was not recorded is read from disk
  EXPECT_EQ(sums.Of(c), Sha256Hex("other thread"));
  EXPECT_EQ(sums.Of(dir.path() / "d.bin"), Sha256Hex("after the scope"));
}

TEST(ChecksumTest, NestedRecordingsRecordIntoTheInnermostAndRestoreTheOuter) {
  TempDir dir("checksums_nested");
  FileChecksums outer, inner;
  const RecordChecksumsOfWrites record_outer(&outer);
  {
    const RecordChecksumsOfWrites record_inner(&inner);
    WriteFileAtomic(dir.path() / "x", std::string("x"));
  }
  WriteFileAtomic(dir.path() / "y", std::string("y"));
  EXPECT_EQ(inner.recorded(), 1u);
  EXPECT_EQ(outer.recorded(), 1u);
  EXPECT_EQ(outer.Of(dir.path() / "y"), Sha256Hex("y"));
}

int FailEveryWrite(const std::filesystem::path&) { return EIO; }

TEST(ChecksumTest, AFailedWriteRecordsNothing) {
  TempDir dir("checksums_failed");
  FileChecksums sums;
  const RecordChecksumsOfWrites recording(&sums);
  SetWriteFaultHook(&FailEveryWrite);
  EXPECT_THROW(WriteFileAtomic(dir.path() / "f", std::string("lost")), IoError);
  SetWriteFaultHook(nullptr);
  EXPECT_EQ(sums.recorded(), 0u);
}

}  // namespace
}  // namespace ft
