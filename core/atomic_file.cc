#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace ft {
namespace fs = std::filesystem;

fs::path TemporarySibling(const fs::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::ostringstream name;
  name << path.filename().string() << ".tmp." << ::getpid() << "." << counter++;
  return path.parent_path() / name.str();
}

void WriteFileAtomic(const fs::path& path, const void* data, std::size_t size) {
  WriteFileAtomic(path, {std::string_view(static_cast<const char*>(data), size)});
}

void WriteFileAtomic(const fs::path& path, std::initializer_list<std::string_view> parts) {
  const fs::path tmp = TemporarySibling(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    throw IoError("ft::WriteFileAtomic(): cannot create '" + path.string() +
                  "': " + std::strerror(errno));
  }
  bool ok = true;
  for (const std::string_view part : parts) {
    ok = ok && std::fwrite(part.data(), 1, part.size(), f) == part.size();
  }
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw IoError("ft::WriteFileAtomic(): cannot write '" + path.string() + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw IoError("ft::WriteFileAtomic(): cannot rename into '" + path.string() +
                  "': " + std::strerror(err));
  }
}

void WriteFileAtomic(const fs::path& path, std::string_view contents) {
  WriteFileAtomic(path, contents.data(), contents.size());
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("ft::ReadFile(): cannot open '" + path.string() + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError("ft::ReadFile(): cannot read '" + path.string() + "'");
  return ss.str();
}

void CommitDirectory(const fs::path& staged, const fs::path& final_path) {
  std::error_code ec;
  if (fs::exists(final_path, ec)) {
    // move the old one aside first so the final name never holds a mix of the two
    const fs::path old = TemporarySibling(final_path);
    fs::rename(final_path, old, ec);
    if (ec) {
      throw IoError("ft::CommitDirectory(): cannot replace '" + final_path.string() +
                    "': " + ec.message());
    }
    fs::rename(staged, final_path, ec);
    fs::remove_all(old);
  } else {
    fs::rename(staged, final_path, ec);
  }
  if (ec) {
    throw IoError("ft::CommitDirectory(): cannot rename '" + staged.string() + "' to '" +
                  final_path.string() + "': " + ec.message());
  }
}

}  // namespace ft
