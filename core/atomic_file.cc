#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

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

namespace {
std::atomic<WriteFaultHook> g_write_fault_hook{nullptr};
}  // namespace

void SetWriteFaultHook(WriteFaultHook hook) { g_write_fault_hook.store(hook); }

void WriteFileAtomic(const fs::path& path, const void* data, std::size_t size) {
  WriteFileAtomic(path, {std::string_view(static_cast<const char*>(data), size)});
}

void WriteFileAtomic(const fs::path& path, std::initializer_list<std::string_view> parts) {
  const WriteFaultHook hook = g_write_fault_hook.load();
  const int injected = hook != nullptr ? hook(path) : 0;
  const fs::path tmp = TemporarySibling(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    throw IoError("cannot create '" + path.string() + "': " + std::strerror(errno));
  }
  int err = 0;
  for (const std::string_view part : parts) {
    if (injected != 0) {
      std::fwrite(part.data(), 1, part.size() / 2, f);  // a write that fails partway
      err = injected;
      break;
    }
    if (std::fwrite(part.data(), 1, part.size(), f) != part.size()) {
      err = errno;
      break;
    }
  }
  if (std::fclose(f) != 0 && err == 0) err = errno;
  if (err != 0) {
    std::remove(tmp.c_str());
    throw IoError("cannot write '" + path.string() + "': " + std::strerror(err));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int rename_err = errno;
    std::remove(tmp.c_str());
    throw IoError("cannot rename into '" + path.string() + "': " + std::strerror(rename_err));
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
  if (fs::exists(final_path, ec)) {
    // move the old one aside first so the final name never holds a mix of the two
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
