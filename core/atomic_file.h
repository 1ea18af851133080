#pragma once
// Atomic file output: everything is written under a temporary name in the destination's
// folder and renamed into place only when complete, so a killed run never leaves a
// half-written file under its final name.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace ft {

// Writes `size` bytes to `path` atomically (temporary "<path>.tmp.<pid>.<n>" then rename).
// Whole 4096-byte blocks of zeros are left as holes of a sparse file (they read back as
// zeros). Throws ft::IoError naming the file on failure; the temporary is removed.
void WriteFileAtomic(const std::filesystem::path& path, const void* data, std::size_t size);
void WriteFileAtomic(const std::filesystem::path& path, std::string_view contents);
// The same for the concatenation of `parts`, written one after the other without a copy.
void WriteFileAtomic(const std::filesystem::path& path,
                     std::initializer_list<std::string_view> parts);

// Reads a whole file. Throws ft::IoError naming the file if it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

// A unique temporary sibling name for `path` (same folder, so rename() is atomic).
std::filesystem::path TemporarySibling(const std::filesystem::path& path);

// Removes the temporary siblings of `path` (TemporarySibling's names, from any process) that a
// writer killed before its rename left behind. Only for files written by one process at a time
// (a scene's record, a manifest): their next writer calls it, so that a rerun leaves the folder
// as an uninterrupted run does.
void RemoveTemporarySiblings(const std::filesystem::path& path);

// A seam for fault-injection tests: when a hook is set, WriteFileAtomic calls it before each
// write with the final path; a non-zero return is an errno value (ENOSPC, EIO, ...) with which
// that write then fails halfway, as the system would fail it. Only tests set a hook; nullptr
// removes it. Thread-safe.
using WriteFaultHook = int (*)(const std::filesystem::path& path);
void SetWriteFaultHook(WriteFaultHook hook);

class FileChecksums;

// While an instance lives, every file WriteFileAtomic writes on this thread (the thread that
// made the instance) has the SHA-256 of its bytes recorded in `into` under its final path,
// once it is in place. Instances nest: the innermost records.
class RecordChecksumsOfWrites {
 public:
  explicit RecordChecksumsOfWrites(FileChecksums* into);
  ~RecordChecksumsOfWrites();
  RecordChecksumsOfWrites(const RecordChecksumsOfWrites&) = delete;
  RecordChecksumsOfWrites& operator=(const RecordChecksumsOfWrites&) = delete;

 private:
  FileChecksums* previous_;
};

// Moves a fully written directory `staged` to `final_path`, replacing an existing one.
// Throws ft::IoError on failure.
void CommitDirectory(const std::filesystem::path& staged, const std::filesystem::path& final_path);

}  // namespace ft
