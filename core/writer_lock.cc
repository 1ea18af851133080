#include "core/writer_lock.h"

#include <errno.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <thread>
#include <vector>

#include "core/error.h"

extern char* program_invocation_short_name;  // glibc: the program's name without its folder

namespace ft {
namespace fs = std::filesystem;

fs::path WholeFolderLockPath(const fs::path& dir) { return dir / ".lock"; }

fs::path ShardLockPath(const fs::path& dir, const Shard& shard) {
  return dir /
         (".lock.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count));
}

namespace {

// The shard count N of a shard lock file's name (0 when it is not one).
int ShardCountOf(const std::string& name) {
  int i = 0, n = 0;
  char tail = 0;
  return std::sscanf(name.c_str(), ".lock.shard-%d-of-%d%c", &i, &n, &tail) == 2 && n > 0 ? n : 0;
}

}  // namespace

bool IsShardLockName(const std::string& name) { return ShardCountOf(name) > 0; }

namespace {

struct flock Range(short type, off_t start, off_t length) {
  struct flock fl {};
  fl.l_type = type;
  fl.l_whence = SEEK_SET;
  fl.l_start = start;
  fl.l_len = length;  // 0: to the end of the file and beyond
  return fl;
}

// Takes a lock of `type` on [start, start + length) of `path`'s open file description. Returns
// the open descriptor, or -1 when another one holds a conflicting lock for longer than a moment
// (a holder releasing its lock holds the whole file for an instant, to remove it). A file that
// its releasing holder removed between the open and the lock is opened again.
int OpenAndLock(const fs::path& path, short type, off_t start, off_t length) {
  for (int busy = 0;;) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int err = errno;
      std::error_code ec;
      // the folder, removed by a releasing writer that had made it: made again
      if (err == ENOENT && ++busy < 10 && (fs::create_directories(path.parent_path(), ec), !ec)) {
        continue;
      }
      throw IoError("cannot open the lock file '" + path.string() + "': " + std::strerror(err));
    }
    struct flock fl = Range(type, start, length);
    if (::fcntl(fd, F_OFD_SETLK, &fl) != 0) {
      const int err = errno;
      ::close(fd);
      if (err == EAGAIN || err == EACCES) {
        if (++busy >= 5) return -1;  // held: refused after 50 ms
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
      throw IoError("cannot lock '" + path.string() + "': " + std::strerror(err) +
                    " (the file system gives no working file locks; on NFS mount with locking, "
                    "or set FT_WRITER_LOCK=off and make sure one writer runs at a time)");
    }
    struct stat opened {};
    struct stat named {};
    if (::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 &&
        opened.st_dev == named.st_dev && opened.st_ino == named.st_ino) {
      return fd;
    }
    ::close(fd);  // removed (and perhaps made again) by a releasing holder: take the new one
  }
}

// The type of a lock another open file description holds on [start, start + length) of `fd`'s
// file (F_RDLCK or F_WRLCK), or F_UNLCK when there is none.
short ConflictingLock(int fd, off_t start, off_t length) {
  struct flock fl = Range(F_WRLCK, start, length);
  if (::fcntl(fd, F_OFD_GETLK, &fl) != 0) return F_UNLCK;
  return fl.l_type;
}

// The holder line a lock file holds; its writer may have locked it a moment ago and not yet
// written the line, so an empty or partial line is read again for a while.
std::string HolderOf(const fs::path& path) {
  std::string line;
  for (int attempt = 0; attempt < 50; ++attempt) {
    line.clear();
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
      char buf[512];
      while (const std::size_t n = std::fread(buf, 1, sizeof buf, f)) line.append(buf, n);
      std::fclose(f);
    }
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      return line;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "a process that has not recorded itself in '" + path.string() + "'";
}

// The holders of the shard locks of `dir` held now, of counts for which `counted(N)` is true.
template <typename Counted>
std::vector<std::string> ShardHolders(const fs::path& dir, Counted counted) {
  std::vector<std::string> holders;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!IsShardLockName(name) || !counted(ShardCountOf(name))) continue;
    const int fd = ::open(e.path().c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    const bool held = ConflictingLock(fd, 0, 0) != F_UNLCK;
    ::close(fd);
    if (held) holders.push_back(HolderOf(e.path()));
  }
  return holders;
}

[[noreturn]] void ThrowBusy(const fs::path& dir, const std::string& part,
                            const std::vector<std::string>& holders) {
  std::string who;
  for (const std::string& h : holders) who += (who.empty() ? "" : "; ") + h;
  if (who.empty()) who = "a process that has just ended";
  throw IoError("'" + dir.string() + "' is being written by another process (" + who +
                "): refusing to write " + part +
                " beside it; run again once it has ended (its lock goes with it)");
}

std::string PartName(const Shard& shard) {
  return shard.count == 1
             ? "the whole folder"
             : "shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

// Records this process as the holder of `fd`'s lock file.
void WriteHolder(int fd, const Shard& shard) {
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  char since[32];
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  std::strftime(since, sizeof since, "%Y-%m-%dT%H:%M:%SZ", &utc);
  const std::string line = std::string(program_invocation_short_name) + ", pid " +
                           std::to_string(::getpid()) + " on host " + host + ", " +
                           PartName(shard) + ", since " + since + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, line.data(), line.size(), 0) < 0) {
    // the lock holds without the line; a refused writer then says the holder is unrecorded
  }
}

void ReleaseFile(int fd, const fs::path& path) {
  if (fd < 0) return;
  std::error_code ec;
  fs::remove(path, ec);  // while still locked, so no one takes the removed file for a lock
  ::close(fd);
}

}  // namespace

WriterLock::WriterLock(const fs::path& dir, const Shard& shard, const std::string& flag)
    : dir_(dir), shard_(shard) {
  const char* setting = std::getenv("FT_WRITER_LOCK");
  if (setting != nullptr && std::string(setting) == "off") {
    std::fprintf(stderr, "%s: FT_WRITER_LOCK=off: '%s' is written without a lock\n",
                 program_invocation_short_name, dir.c_str());
    return;
  }
  // the highest folder of `dir` that is missing: the lock makes it and those below it
  std::error_code ec;
  for (fs::path p = fs::absolute(dir, ec).lexically_normal(); !ec && !fs::exists(p, ec);
       p = p.parent_path()) {
    made_from_ = p;
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError((flag.empty() ? "" : flag + ": ") + "cannot create output directory '" +
                  dir.string() + "': " + (ec ? ec.message() : "not a directory"));
  }
  try {
    if (shard.count == 1) {
      LockWholeFolder();
    } else {
      LockShard();
    }
  } catch (...) {
    Release();
    throw;
  }
}

void WriterLock::LockWholeFolder() {
  const fs::path path = WholeFolderLockPath(dir_);
  whole_fd_ = OpenAndLock(path, F_WRLCK, 0, 0);
  if (whole_fd_ < 0) {
    // held whole by one writer (its line is in the file), or shared by shard writers
    const int probe = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    const short type = probe < 0 ? F_UNLCK : ConflictingLock(probe, 0, 1);
    if (probe >= 0) ::close(probe);
    ThrowBusy(dir_, PartName(shard_),
              type == F_WRLCK ? std::vector<std::string>{HolderOf(path)}
                              : ShardHolders(dir_, [](int) { return true; }));
  }
  WriteHolder(whole_fd_, shard_);
  // no shard writer can hold its lock now: any shard lock file is a killed writer's
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    if (IsShardLockName(e.path().filename().string())) fs::remove(e.path(), ec);
  }
}

void WriterLock::LockShard() {
  // byte 0 of DIR/.lock shared by every shard writer; byte N by those of count N, and any
  // other byte held means a writer of another count is at work
  const fs::path whole = WholeFolderLockPath(dir_);
  whole_fd_ = OpenAndLock(whole, F_RDLCK, 0, 1);
  if (whole_fd_ < 0) ThrowBusy(dir_, PartName(shard_), {HolderOf(whole)});
  struct flock count = Range(F_RDLCK, shard_.count, 1);
  if (::fcntl(whole_fd_, F_OFD_SETLK, &count) != 0 ||
      ConflictingLock(whole_fd_, 1, shard_.count - 1) != F_UNLCK ||
      ConflictingLock(whole_fd_, shard_.count + 1, 0) != F_UNLCK) {
    const int n = shard_.count;
    ThrowBusy(dir_, PartName(shard_), ShardHolders(dir_, [n](int c) { return c != n; }));
  }
  const fs::path path = ShardLockPath(dir_, shard_);
  shard_fd_ = OpenAndLock(path, F_WRLCK, 0, 0);
  if (shard_fd_ < 0) ThrowBusy(dir_, PartName(shard_), {HolderOf(path)});
  WriteHolder(shard_fd_, shard_);
}

WriterLock::~WriterLock() { Release(); }

void WriterLock::Release() {
  ReleaseFile(shard_fd_, ShardLockPath(dir_, shard_));
  shard_fd_ = -1;
  if (whole_fd_ >= 0) {
    // a shard writer removes DIR/.lock only when it is the last one (the lock becomes its own)
    struct flock all = Range(F_WRLCK, 0, 0);
    if (shard_.count == 1 || ::fcntl(whole_fd_, F_OFD_SETLK, &all) == 0) {
      ReleaseFile(whole_fd_, WholeFolderLockPath(dir_));
    } else {
      ::close(whole_fd_);
    }
    whole_fd_ = -1;
  }
  // the folders the lock made, from `dir` up, as long as nothing was written into them
  std::error_code ec;
  for (fs::path p = fs::absolute(dir_, ec).lexically_normal(); !made_from_.empty() && !ec;
       p = p.parent_path()) {
    if (!fs::remove(p, ec) || p == made_from_) break;
  }
  made_from_.clear();
}

}  // namespace ft
