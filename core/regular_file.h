#pragma once
// Opening a file the user gave us for reading, safely: it must be a regular file. A FIFO, a
// device, a socket or a folder where a file is expected is refused at once (opened without
// blocking, then checked on the open descriptor, so a file swapped between a check and the
// read is still caught), instead of hanging on a read that never ends.
#include <filesystem>
#include <string>

namespace ft {

// An open, read-only file descriptor, closed when the object goes away.
class RegularFile {
 public:
  // Throws ft::IoError naming the file and the system's reason when it cannot be opened, and
  // ft::InputError when it is not a regular file ("a FIFO", "a character device", ...).
  explicit RegularFile(const std::filesystem::path& path);
  ~RegularFile();
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;

  // Reads up to `size` bytes; returns the count, 0 at the end. Throws ft::IoError on failure.
  std::size_t Read(void* buffer, std::size_t size);
  // The size the file had when it was opened.
  std::size_t size() const { return size_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::size_t size_ = 0;
};

}  // namespace ft
