#pragma once
// SHA-256 checksums (OpenSSL) for dataset manifests.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>

namespace ft {

// An incremental SHA-256.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void Update(const void* data, std::size_t n);
  // Lower-case hex digest of everything updated so far; the object is spent afterwards.
  std::string HexDigest();

 private:
  struct Context;
  std::unique_ptr<Context> ctx_;
};

// Lower-case hex SHA-256 of `bytes`.
std::string Sha256Hex(std::string_view bytes);
// Lower-case hex SHA-256 of a file's contents (ft::IoError if unreadable).
std::string Sha256File(const std::filesystem::path& path);

// The SHA-256 of files as they were written, so that a folder's checksums need not read back
// what was just written: WriteFileAtomic records into it what it writes while a
// RecordChecksumsOfWrites (core/atomic_file.h) names it on the writing thread. Thread-safe:
// several threads may record into one.
class FileChecksums {
 public:
  void Record(const std::filesystem::path& path, std::string sha256);
  // The SHA-256 recorded for `path` (the same path, lexically), else Sha256File(path).
  std::string Of(const std::filesystem::path& path) const;
  std::size_t recorded() const;

 private:
  mutable std::mutex mutex_;
  std::unordered_map<std::string, std::string> sha256_;  // lexically normal path -> hex
};

}  // namespace ft
