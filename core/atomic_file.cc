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
