#include "core/atomic_file.h"

#include <fcntl.h>
#include <stdio.h>  // renameat2
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/checksum.h"
#include "core/error.h"
#include "core/regular_file.h"

namespace ft {
namespace fs = std::filesystem;

fs::path TemporarySibling(const fs::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::ostringstream name;
  name << path.filename().string() << ".tmp." << ::getpid() << "." << counter++;
  return path.parent_path() / name.str();
}

void RemoveTemporarySiblings(const fs::path& path) {
  const std::string prefix = path.filename().string() + ".tmp.";
  std::error_code ec;
  for (fs::directory_iterator it(path.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    // the rest is "<pid>.<counter>"
    const std::string rest = name.substr(prefix.size());
    const std::size_t dot = rest.find('.');
    const auto digits = [](const std::string& t) {
      return !t.empty() && t.find_first_not_of("0123456789") == std::string::npos;
    };
    if (dot == std::string::npos || !digits(rest.substr(0, dot)) || !digits(rest.substr(dot + 1))) {
      continue;
    }
    std::error_code rm;
    if (it->is_regular_file(rm)) fs::remove(it->path(), rm);
  }
}

namespace {
std::atomic<WriteFaultHook> g_write_fault_hook{nullptr};
thread_local FileChecksums* t_checksums = nullptr;  // RecordChecksumsOfWrites
}  // namespace

RecordChecksumsOfWrites::RecordChecksumsOfWrites(FileChecksums* into) : previous_(t_checksums) {
  t_checksums = into;
}

RecordChecksumsOfWrites::~RecordChecksumsOfWrites() { t_checksums = previous_; }

void SetWriteFaultHook(WriteFaultHook hook) { g_write_fault_hook.store(hook); }

void WriteFileAtomic(const fs::path& path, const void* data, std::size_t size) {
  WriteFileAtomic(path, {std::string_view(static_cast<const char*>(data), size)});
}

namespace {

// Blocks of the file (at multiples of kSparseBlock) that hold only zero bytes are not written:
// they are left as holes, which read back as zeros. Dense arrays that are mostly zero (the
// optional flow outputs: zero on the floor and the background) then cost neither the copy
// into the page cache nor the disk space. kSparseBlock is the file system block size of
// ext4, XFS, btrfs and tmpfs on x86-64; on a file system without holes the skipped ranges
// read as zeros all the same.
constexpr std::size_t kSparseBlock = 4096;

bool AllZero(const char* p, std::size_t n) {
  static const char kZeros[kSparseBlock] = {};
  return std::memcmp(p, kZeros, n) == 0;
}

// pwrite() of all `size` bytes at `offset`; false with errno set on failure.
bool WriteAt(int fd, const char* data, std::size_t size, off_t offset) {
  while (size > 0) {
    const ssize_t n = ::pwrite(fd, data, size, offset);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (n == 0) {  // no progress on a regular file: report it rather than retry forever
      errno = EIO;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
    offset += n;
  }
  return true;
}

// Writes `part` at file offset `offset`, skipping its whole zero blocks; false with errno set.
bool WriteSparse(int fd, std::string_view part, off_t offset) {
  const char* p = part.data();
  std::size_t left = part.size();
  // up to the first block boundary: written as it is
  const std::size_t head = std::min(left, (kSparseBlock - offset % kSparseBlock) % kSparseBlock);
  if (head > 0 && !WriteAt(fd, p, head, offset)) return false;
  p += head;
  left -= head;
  offset += static_cast<off_t>(head);
  // whole blocks, runs of non-zero blocks in one write each, then the tail
  while (left > 0) {
    std::size_t run = 0;
    while (run < left) {
      const std::size_t n = std::min(kSparseBlock, left - run);
      if (n == kSparseBlock && AllZero(p + run, n)) break;
      run += n;
    }
    if (run > 0 && !WriteAt(fd, p, run, offset)) return false;
    std::size_t zeros = 0;
    while (run + zeros + kSparseBlock <= left && AllZero(p + run + zeros, kSparseBlock)) {
      zeros += kSparseBlock;
    }
    p += run + zeros;
    left -= run + zeros;
    offset += static_cast<off_t>(run + zeros);
  }
  return true;
}

}  // namespace

void WriteFileAtomic(const fs::path& path, std::initializer_list<std::string_view> parts) {
  const WriteFaultHook hook = g_write_fault_hook.load();
  const int injected = hook != nullptr ? hook(path) : 0;
  const fs::path tmp = TemporarySibling(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw IoError("cannot create '" + path.string() + "': " + std::strerror(errno));
  }
  int err = 0;
  off_t offset = 0;
  for (const std::string_view part : parts) {
    if (injected != 0) {
      WriteAt(fd, part.data(), part.size() / 2, offset);  // a write that fails partway
      err = injected;
      break;
    }
    if (!WriteSparse(fd, part, offset)) {
      err = errno;
      break;
    }
    offset += static_cast<off_t>(part.size());
  }
  // the length, should the file end in skipped zero blocks
  if (err == 0 && ::ftruncate(fd, offset) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    std::remove(tmp.c_str());
    throw IoError("cannot write '" + path.string() + "': " + std::strerror(err));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int rename_err = errno;
    std::remove(tmp.c_str());
    throw IoError("cannot rename into '" + path.string() + "': " + std::strerror(rename_err));
  }
  if (t_checksums != nullptr) {
    Sha256 sha;
    for (const std::string_view part : parts) sha.Update(part.data(), part.size());
    t_checksums->Record(path, sha.HexDigest());
  }
}

void WriteFileAtomic(const fs::path& path, std::string_view contents) {
  WriteFileAtomic(path, contents.data(), contents.size());
}

std::string ReadFile(const fs::path& path) {
  RegularFile file(path);
  std::string bytes(file.size(), '\0');
  std::size_t have = 0;
  // read to the end: the file may have grown since it was opened
  for (;;) {
    if (have == bytes.size()) bytes.resize(bytes.size() + (1 << 16));
    const std::size_t n = file.Read(bytes.data() + have, bytes.size() - have);
    if (n == 0) break;
    have += n;
  }
  bytes.resize(have);
  return bytes;
}

void CommitDirectory(const fs::path& staged, const fs::path& final_path) {
  std::error_code ec;
  // an existing folder is swapped with the staged one in one step where the file system can, so
  // the final name always holds a complete folder (a reader never finds it missing)
  if (::renameat2(AT_FDCWD, staged.c_str(), AT_FDCWD, final_path.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staged, ec);  // now the old one
    return;
  }
  if (fs::exists(final_path, ec)) {
    // elsewhere the old one is moved aside first so the final name never holds a mix of the two
    const fs::path old = TemporarySibling(final_path);
    fs::rename(final_path, old, ec);
    if (ec) {
      throw IoError("cannot replace '" + final_path.string() + "': " + ec.message());
    }
    fs::rename(staged, final_path, ec);
    fs::remove_all(old);
  } else {
    fs::rename(staged, final_path, ec);
  }
  if (ec) {
    throw IoError("cannot rename '" + staged.string() + "' to '" + final_path.string() +
                  "': " + ec.message());
  }
}

}  // namespace ft
